// RNEA: inverse dynamics, and the Coriolis and gravity vectors as special cases.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

namespace detail {

// The RNEA passes (RBDA table 5.1) with a given base acceleration (-g, or 0 to drop gravity),
// the joint forces into tau (nv). v or a may be null: zero.
template <class Scalar>
const Vector<Scalar>& rnea(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                           const Vector<Scalar>* v, const Vector<Scalar>* a,
                           const Vector<Scalar>* f_ext, const Motion<Scalar>& a_base,
                           Vector<Scalar>& tau) {
  check_size("q", q.size(), model.nq);
  if (v) check_size("v", v->size(), model.nv);
  if (a) check_size("a", a->size(), model.nv);
  if (f_ext) check_size("f_ext", f_ext->size(), 6 * model.nb());
  for (int i = 0; i < model.nb(); ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    // v_i = X^-1 v_parent + S qd
    const Motion<Scalar> v_parent = parent < 0 ? Motion<Scalar>() : X.act_inv(data.v[parent]);
    const Motion<Scalar> vJ =
        v ? joint_motion(joint, data.S[i], v->data() + joint.idx_v) : Motion<Scalar>();
    data.v[i] = v_parent + vJ;
    // a_i = X^-1 a_parent + S qdd + v_i x vJ
    data.a[i] = X.act_inv(parent < 0 ? a_base : data.a[parent]);
    if (a) data.a[i] += joint_motion(joint, data.S[i], a->data() + joint.idx_v);
    if (v) data.a[i] += cross_motion(data.v[i], vJ);
    // f_i = I a_i + v_i x* I v_i - f_ext_i
    data.f[i] = data.I[i] * data.a[i];
    if (v) data.f[i] += cross_force(data.v[i], data.I[i] * data.v[i]);
    if (f_ext) {
      const Scalar* w = f_ext->data() + 6 * i;
      data.f[i] -= Force<Scalar>{{w[0], w[1], w[2]}, {w[3], w[4], w[5]}};
    }
  }
  for (int i = model.nb() - 1; i >= 0; --i) {
    const JointModel& joint = model.bodies[i].joint;
    // tau_i = S^T f_i; f_parent += X f_i
    for (int k = 0; k < joint.nv; ++k) tau[joint.idx_v + k] = dot(data.S[i][k], data.f[i]);
    const int parent = model.bodies[i].parent;
    if (parent >= 0) data.f[parent] += data.X_parent_body[i].act(data.f[i]);
  }
  // + Ia a: the armature's torque, as its M + Ia (crba)
  for (std::size_t k = 0; a && k < data.armature.size(); ++k)
    tau[k] = tau[k] + data.armature[k] * (*a)[k];
  return tau;
}

}  // namespace detail

template <class Scalar>
const Vector<Scalar>& rnea(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                           const Vector<Scalar>& v, const Vector<Scalar>& a,
                           const Vector<Scalar>* f_ext) {
  return detail::rnea(model, data, q, &v, &a, f_ext, data.a_gravity, data.tau);
}

template <class Scalar>
const Vector<Scalar>& coriolis(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                               const Vector<Scalar>& v) {
  return detail::rnea<Scalar>(model, data, q, &v, nullptr, nullptr, Motion<Scalar>(), data.Cv);
}

// g(q) from the subtrees' composite mass and first moment (m, h): RNEA with v = a = 0 has
// body forces f_i = I_i a_i with a_i = X^-1 a_parent purely linear (the rotated -g), so
// f = [m a; h x a] and only m and h need to travel up the tree (data.subtree_mass,
// data.subtree_first_moment). About half of RNEA's work.
template <class Scalar>
const Vector<Scalar>& gravity(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q) {
  detail::check_size("q", q.size(), model.nq);
  const int nb = model.nb();
  for (int i = 0; i < nb; ++i) {
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] =
        data.X_parent_joint[i] * jcalc(model.bodies[i].joint, q);
    // a_i = [R^T a_parent; 0], the base's -g in body i's axes
    const Vec3<Scalar>& a_parent = parent < 0 ? data.a_gravity.lin : data.a[parent].lin;
    data.a[i] = {X.R.transpose_times(a_parent), Vec3<Scalar>()};
    data.subtree_mass[i] = data.I[i].mass;
    data.subtree_first_moment[i] = data.I[i].h;
  }
  for (int i = nb - 1; i >= 0; --i) {
    const JointModel& joint = model.bodies[i].joint;
    const Scalar& m = data.subtree_mass[i];
    const Vec3<Scalar>& h = data.subtree_first_moment[i];
    const Vec3<Scalar>& a = data.a[i].lin;
    // g_i = S^T [m a; h x a]
    for (int k = 0; k < joint.nv; ++k) {
      const Motion<Scalar>& S = data.S[i][k];
      data.g[joint.idx_v + k] = m * dot(S.lin, a) + dot(S.ang, cross(h, a));
    }
    const int parent = model.bodies[i].parent;
    // m_parent += m; h_parent += R h + m p (the rotational inertia is not needed)
    if (parent >= 0) {
      const Transform<Scalar>& X = data.X_parent_body[i];
      data.subtree_mass[parent] = data.subtree_mass[parent] + m;
      data.subtree_first_moment[parent] += X.R * h + m * X.p;
    }
  }
  return data.g;
}

}  // namespace casadyn

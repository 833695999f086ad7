// RNEA: inverse dynamics, and the Coriolis and gravity vectors as special cases.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/jcalc.hxx"

namespace casadyn {

namespace detail {

// The RNEA passes (RBDA table 5.1) with a given base acceleration (-g, or 0 to drop gravity).
// v or a may be null: zero.
template <class Scalar>
const Vector<Scalar>& rnea(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                           const Vector<Scalar>* v, const Vector<Scalar>* a,
                           const Vector<Scalar>* f_ext, const Motion<Scalar>& a_base) {
  check_size("q", q.size(), model.nq);
  if (v) check_size("v", v->size(), model.nv);
  if (a) check_size("a", a->size(), model.nv);
  if (f_ext) check_size("f_ext", f_ext->size(), 6 * model.nb());
  for (int i = 0; i < model.nb(); ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] =
        data.X_parent_joint[i] * jcalc(joint, q);
    // v_i = X^-1 v_parent + S qd
    const Motion<Scalar> v_parent = parent < 0 ? Motion<Scalar>() : X.act_inv(data.v[parent]);
    const Motion<Scalar> vJ = v ? joint_motion(joint, data.S[i], v->data() + joint.idx_v) : Motion<Scalar>();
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
    for (int k = 0; k < joint.nv; ++k) data.tau[joint.idx_v + k] = dot(data.S[i][k], data.f[i]);
    const int parent = model.bodies[i].parent;
    if (parent >= 0) data.f[parent] += data.X_parent_body[i].act(data.f[i]);
  }
  return data.tau;
}

}  // namespace detail

template <class Scalar>
const Vector<Scalar>& rnea(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                           const Vector<Scalar>& v, const Vector<Scalar>& a,
                           const Vector<Scalar>* f_ext) {
  return detail::rnea(model, data, q, &v, &a, f_ext, data.a_gravity);
}

template <class Scalar>
const Vector<Scalar>& coriolis(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                               const Vector<Scalar>& v) {
  return detail::rnea<Scalar>(model, data, q, &v, nullptr, nullptr, Motion<Scalar>());
}

template <class Scalar>
const Vector<Scalar>& gravity(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q) {
  return detail::rnea<Scalar>(model, data, q, nullptr, nullptr, nullptr, data.a_gravity);
}

}  // namespace casadyn

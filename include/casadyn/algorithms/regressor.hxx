// The inertial-parameter regressors: inverse dynamics and the energies are linear in the
// parameters pi (10 per body, Pinocchio's dynamicParameters layout [m, m c, Ixx, Ixy, Iyy, Ixz,
// Iyz, Izz], body frame about its origin, I the rotational inertia about the origin), so
// tau = Y(q, v, a) pi, T = Y_T(q, v) pi, U = Y_U(q) pi (Atkeson, An & Hollerbach 1986).
#pragma once

#include <array>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/algorithms/kinematics.hxx"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

namespace detail {

// E x for the symmetric basis matrix E of rotational-inertia parameter k (0: Ixx, 1: Ixy,
// 2: Iyy, 3: Ixz, 4: Iyz, 5: Izz).
template <class Scalar>
Vec3<Scalar> inertia_basis_times(int k, const Vec3<Scalar>& x) {
  const Scalar zero(0.0);
  switch (k) {
    case 0:
      return {x[0], zero, zero};
    case 1:
      return {x[1], x[0], zero};
    case 2:
      return {zero, x[1], zero};
    case 3:
      return {x[2], zero, x[0]};
    case 4:
      return {zero, x[2], x[1]};
    default:
      return {zero, zero, x[2]};
  }
}

// The body regressor: f = I a + v x* (I v) = sum_k F_k pi_k, one force F_k per parameter.
//   m:  F = [a_lin + w x v_lin; 0]
//   h:  F = [aw x h + (w w^T - |w|^2) h; (-a_lin x h) + (w v_lin^T - v_lin w^T) h] for h = e_i
//   I:  F = [0; E a_ang + w x (E w)]
template <class Scalar>
std::array<Force<Scalar>, 10> body_regressor(const Motion<Scalar>& v, const Motion<Scalar>& a) {
  const Vec3<Scalar>&vl = v.lin, &w = v.ang, &al = a.lin, &aw = a.ang;
  std::array<Force<Scalar>, 10> F;
  F[0] = {al + cross(w, vl), Vec3<Scalar>()};
  const Scalar ww = dot(w, w);
  for (int i = 0; i < 3; ++i) {
    Vec3<Scalar> e;
    e[i] = Scalar(1.0);
    F[1 + i].lin = cross(aw, e) + w[i] * w - ww * e;
    F[1 + i].ang = cross(e, al) + vl[i] * w - w[i] * vl;
  }
  for (int k = 0; k < 6; ++k)
    F[4 + k] = {Vec3<Scalar>(), inertia_basis_times(k, aw) + cross(w, inertia_basis_times(k, w))};
  return F;
}

}  // namespace detail

// Y (nv x 10 nb, column-major): RNEA's forward pass for v_i, a_i (gravity as -g at the base),
// then each body's regressor carried to the root, projected on every ancestor joint's S:
// Y[dofs of k, block i] = S_k^T ^kX_i^* F_i for k on the path from i to the root.
template <class Scalar>
const Vector<Scalar>& joint_torque_regressor(const Model& model, Data<Scalar>& data,
                                             const Vector<Scalar>& q, const Vector<Scalar>& v,
                                             const Vector<Scalar>& a) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("v", v.size(), model.nv);
  detail::check_size("a", a.size(), model.nv);
  const int nv = model.nv, nb = model.nb();
  data.Y.assign(std::size_t(nv) * 10 * std::size_t(nb), Scalar(0.0));
  for (int i = 0; i < nb; ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    const Motion<Scalar> vJ = joint_motion(joint, data.S[i], v.data() + joint.idx_v);
    // v_i = X^-1 v_parent + vJ, a_i = X^-1 a_parent + S qdd + v_i x vJ
    data.v[i] = parent < 0 ? vJ : X.act_inv(data.v[parent]) + vJ;
    data.a[i] = X.act_inv(parent < 0 ? data.a_gravity : data.a[parent]) +
                joint_motion(joint, data.S[i], a.data() + joint.idx_v) +
                cross_motion(data.v[i], vJ);
  }
  for (int i = 0; i < nb; ++i) {
    std::array<Force<Scalar>, 10> F = detail::body_regressor(data.v[i], data.a[i]);
    for (int k = i; k >= 0; k = model.bodies[k].parent) {
      const JointModel& joint = model.bodies[k].joint;
      for (int d = 0; d < joint.nv; ++d)
        for (int c = 0; c < 10; ++c)
          data.Y[std::size_t(joint.idx_v + d) + std::size_t(nv) * std::size_t(10 * i + c)] =
              dot(data.S[k][d], F[c]);
      if (model.bodies[k].parent >= 0)
        for (Force<Scalar>& f : F) f = data.X_parent_body[k].act(f);
    }
  }
  return data.Y;
}

// Y_T (1 x 10 nb): T = sum_i 1/2 m |v_lin|^2 + h . (v_lin x w) + 1/2 w^T I w, body i's
// velocity [v_lin; w] in its frame.
template <class Scalar>
const Vector<Scalar>& kinetic_energy_regressor(const Model& model, Data<Scalar>& data,
                                               const Vector<Scalar>& q, const Vector<Scalar>& v) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("v", v.size(), model.nv);
  data.Y_kinetic.assign(10 * std::size_t(model.nb()), Scalar(0.0));
  const Scalar half(0.5);
  for (int i = 0; i < model.nb(); ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    const Motion<Scalar> vJ = joint_motion(joint, data.S[i], v.data() + joint.idx_v);
    data.v[i] = parent < 0 ? vJ : X.act_inv(data.v[parent]) + vJ;
    const Vec3<Scalar>&vl = data.v[i].lin, &w = data.v[i].ang;
    const Vec3<Scalar> vxw = cross(vl, w);
    Scalar* y = data.Y_kinetic.data() + 10 * i;
    y[0] = half * dot(vl, vl);
    y[1] = vxw[0], y[2] = vxw[1], y[3] = vxw[2];
    y[4] = half * w[0] * w[0], y[5] = w[0] * w[1], y[6] = half * w[1] * w[1];
    y[7] = w[0] * w[2], y[8] = w[1] * w[2], y[9] = half * w[2] * w[2];
  }
  return data.Y_kinetic;
}

// Y_U (1 x 10 nb): U = -g . (m p_i + R_i h) for body i at (R_i, p_i) in the world; the
// rotational inertia does not enter.
template <class Scalar>
const Vector<Scalar>& potential_energy_regressor(const Model& model, Data<Scalar>& data,
                                                 const Vector<Scalar>& q) {
  forward_kinematics(model, data, q);
  data.Y_potential.assign(10 * std::size_t(model.nb()), Scalar(0.0));
  const Vec3<Scalar> g = Scalar(-1.0) * data.a_gravity.lin;  // the model's, or symbolic
  for (int i = 0; i < model.nb(); ++i) {
    const Transform<Scalar>& X = data.X_world_body[i];
    const Vec3<Scalar> g_body = X.R.transpose_times(g);
    Scalar* y = data.Y_potential.data() + 10 * i;
    y[0] = Scalar(-1.0) * dot(g, X.p);
    for (int k = 0; k < 3; ++k) y[1 + k] = Scalar(-1.0) * g_body[k];
  }
  return data.Y_potential;
}

}  // namespace casadyn

// The analytical derivatives of inverse dynamics (Carpentier & Mansard, "Analytical
// Derivatives of Rigid Body Dynamics Algorithms", RSS 2018), in the tangent space: column c of
// dtau/dq is d/de tau(q (+) e e_c). Everything lives in the world frame, where a change of
// q_c moves the bodies of c's subtree by the twist J_c (its world joint axis), so that a body's
// world quantities change by J_c x (.) plus what the unmoved parent's velocity and
// acceleration add; the subtree forces F_i then need no transform on the way back.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

namespace detail {

// The columns of d(v x* I v) + I (. x v) as a map of a motion delta: for a body of world
// inertia I moving at v, delta -> v x* (I delta) - I (v x delta) + delta x* (I v).
// The three linear columns are 0 (the terms cancel for delta = [a; 0]); they are left 0 and
// the angular ones are written out: for delta = [0; b], with I v = [f; n], v = [nu; w] and c
// the first moment, [2 b x f; (S + S^T - c nu^T - nu c^T + 2 (nu . c) E) b + b x n],
// S = [w]x I_rot. The generic form costs about ten times the operations on numbers, and on SX
// its linear columns are expressions that only evaluate to 0 (CasADi does not cancel them).
template <class Scalar>
std::array<Force<Scalar>, 6> inertia_variation(const Inertia<Scalar>& I, const Motion<Scalar>& v) {
  const Force<Scalar> h = I * v;
  std::array<Force<Scalar>, 6> columns;
  const Mat3<Scalar> R = I.I.full();
  Mat3<Scalar> S;  // [w]x I_rot, column by column
  for (int k = 0; k < 3; ++k) {
    const Vec3<Scalar> s = cross(v.ang, Vec3<Scalar>(R(0, k), R(1, k), R(2, k)));
    for (int r = 0; r < 3; ++r) S(r, k) = s[r];
  }
  const Vec3<Scalar>&c = I.h, &nu = v.lin;
  const Scalar two_nu_c = Scalar(2.0) * dot(nu, c);
  for (int k = 0; k < 3; ++k) {
    Vec3<Scalar> b;
    b[k] = Scalar(1.0);
    Force<Scalar>& column = columns[std::size_t(3 + k)];
    column.lin = Scalar(2.0) * cross(b, h.lin);
    column.ang = cross(b, h.ang);
    for (int r = 0; r < 3; ++r)
      column.ang[r] = column.ang[r] + S(r, k) + S(k, r) - c[r] * nu[k] - nu[r] * c[k];
    column.ang[k] = column.ang[k] + two_nu_c;
  }
  return columns;
}

// inertia_variation's map applied to m (its linear columns are 0: left out)
template <class Scalar>
Force<Scalar> apply(const std::array<Force<Scalar>, 6>& columns, const Motion<Scalar>& m) {
  return m.ang[0] * columns[3] + m.ang[1] * columns[4] + m.ang[2] * columns[5];
}

}  // namespace detail

namespace detail {

// With a given base acceleration (-g, or 0 to drop gravity: the Coriolis vector's).
template <class Scalar>
void rnea_derivatives(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                      const Vector<Scalar>& v, const Vector<Scalar>& a, const Vector<Scalar>* f_ext,
                      const Motion<Scalar>& a_base) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("v", v.size(), model.nv);
  detail::check_size("a", a.size(), model.nv);
  if (f_ext) detail::check_size("f_ext", f_ext->size(), 6 * model.nb());
  const int nb = model.nb(), nv = model.nv;
  // Forward: placements, world velocities and accelerations (gravity as the base's), the
  // world joint axes J and what a change of each dof does to its subtree's motion.
  for (int i = 0; i < nb; ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    data.X_world_body[i] =
        parent < 0 ? data.X_parent_body[i] : data.X_world_body[parent] * data.X_parent_body[i];
    const Motion<Scalar> ov_parent = parent < 0 ? Motion<Scalar>() : data.ov[parent];
    const Motion<Scalar>& oa_parent = parent < 0 ? a_base : data.oa[parent];
    Motion<Scalar>& ov = data.ov[i] = ov_parent;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      data.oJ[c] = data.X_world_body[i].act(data.S[i][k]);
      ov += v[c] * data.oJ[c];
    }
    Motion<Scalar>& oa = data.oa[i] = oa_parent;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      const Motion<Scalar> dJ = cross_motion(ov, data.oJ[c]);  // dJ/dt = v x J
      oa += a[c] * data.oJ[c] + v[c] * dJ;
      data.dVdq[c] = cross_motion(ov_parent, data.oJ[c]);
      data.dAdq[c] = cross_motion(oa_parent, data.oJ[c]) + cross_motion(ov_parent, data.dVdq[c]);
      data.dAdv[c] = dJ + data.dVdq[c];
    }
    // body force f = I a + v x* I v - f_ext, all in the world
    const Inertia<Scalar> oI = data.X_world_body[i].act(data.I[i]);
    data.oF[i] = oI * oa + cross_force(ov, oI * ov);
    if (f_ext) {
      const Scalar* w = f_ext->data() + 6 * i;
      data.oF[i] -= data.X_world_body[i].act(Force<Scalar>{{w[0], w[1], w[2]}, {w[3], w[4], w[5]}});
    }
    data.oYcrb[i] = oI;
    data.doYcrb[i] = detail::inertia_variation(oI, ov);
  }
  data.dtau_dq.assign(std::size_t(nv) * nv, Scalar(0.0));  // allocates on the first call only
  data.dtau_dv.assign(std::size_t(nv) * nv, Scalar(0.0));
  auto dq = [&](int r, int c) -> Scalar& { return data.dtau_dq[std::size_t(c) * nv + r]; };
  auto dv = [&](int r, int c) -> Scalar& { return data.dtau_dv[std::size_t(c) * nv + r]; };
  // Backward: subtree forces F, composite inertias Ycrb and their variations dYcrb.
  for (int i = nb - 1; i >= 0; --i) {
    const JointModel& joint = model.bodies[i].joint;
    const Force<Scalar>& F = data.oF[i];
    const Inertia<Scalar>& Y = data.oYcrb[i];
    const std::array<Force<Scalar>, 6>& dY = data.doYcrb[i];
    const int first = joint.idx_v, last = joint.idx_v + joint.nv - 1;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = first + k;
      const Motion<Scalar>& J = data.oJ[c];
      data.tau[c] = dot(J, F);
      // dF/dq_c and dF/dv_c of this subtree (and of every ancestor's: F adds up unchanged)
      const Force<Scalar> dFdq =
          Y * data.dAdq[c] + detail::apply(dY, data.dVdq[c]) + cross_force(J, F);
      const Force<Scalar> dFdv = Y * data.dAdv[c] + detail::apply(dY, J);
      // rows above this body: their axes do not move with q_c
      for (int r = data.parent_dof[first]; r >= 0; r = data.parent_dof[r]) {
        dq(r, c) = dot(data.oJ[r], dFdq);
        dv(r, c) = dot(data.oJ[r], dFdv);
      }
      // this joint's rows against its own and its ancestors' columns: the row's axis moves
      // with the subtree, and J_r . (J_c x* F) cancels (J_c x J_r) . F
      const Force<Scalar> P = Y * J;
      // Q = J_r^T dYcrb: a row, dotted with motions (its linear part is 0)
      Force<Scalar> Q;
      for (int e = 3; e < 6; ++e) Q[e] = dot(J, dY[std::size_t(e)]);
      for (int col = last; col >= 0; col = data.parent_dof[col]) {
        dq(c, col) = dot(data.dAdq[col], P) + dot(data.dVdq[col].ang, Q.ang);
        dv(c, col) = dot(data.dAdv[col], P) + dot(data.oJ[col].ang, Q.ang);
      }
    }
    const int parent = model.bodies[i].parent;
    if (parent >= 0) {
      data.oF[parent] += F;
      data.oYcrb[parent] += Y;
      for (std::size_t e = 3; e < 6; ++e)  // (the linear columns stay 0)
        data.doYcrb[parent][e] += dY[e];
    }
  }
}

}  // namespace detail

template <class Scalar>
void rnea_derivatives(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                      const Vector<Scalar>& v, const Vector<Scalar>& a,
                      const Vector<Scalar>* f_ext) {
  detail::rnea_derivatives(model, data, q, v, a, f_ext, data.a_gravity);
}

}  // namespace casadyn

// The analytical derivatives of inverse dynamics (Carpentier & Mansard, "Analytical
// Derivatives of Rigid Body Dynamics Algorithms", RSS 2018), in the tangent space: column c of
// dtau/dq is d/de tau(q (+) e e_c). Everything lives in one fixed frame "o" (the world, or
// body 0's frame at this q where body 0 is the only root: see below), where a change of q_c
// moves the bodies of c's subtree by the twist J_c (its joint axis in o), so that a body's
// quantities in o change by J_c x (.) plus what the unmoved parent's velocity and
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
// Stored: the angular columns' angular parts in columns 3..5, their linear parts 2 b x f as
// the one vector 2 f in column 0's linear part; every other entry 0.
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
  // the symmetric part S + S^T - c nu^T - nu c^T + 2 (nu . c) E, each entry built once
  Mat3<Scalar> A;
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r <= k; ++r) {
      A(r, k) = S(r, k) + S(k, r) - c[r] * nu[k] - nu[r] * c[k];
      if (r == k) A(r, k) = A(r, k) + two_nu_c;
      A(k, r) = A(r, k);
    }
  // the angular columns' linear parts 2 b x f are kept as the one vector 2 f, in column 0's
  // linear part (they add up over a subtree as f does; apply and the rows take cross products)
  columns[0].lin = Scalar(2.0) * h.lin;
  for (int k = 0; k < 3; ++k) {
    Vec3<Scalar> b;
    b[k] = Scalar(1.0);
    Force<Scalar>& column = columns[std::size_t(3 + k)];
    column.ang = cross(b, h.ang);
    for (int r = 0; r < 3; ++r) column.ang[r] = column.ang[r] + A(r, k);
  }
  return columns;
}

// inertia_variation's map applied to m (its linear columns are 0: left out; the angular
// ones' linear parts are m.ang x (2 f), 2 f in column 0's linear part)
template <class Scalar>
Force<Scalar> apply(const std::array<Force<Scalar>, 6>& columns, const Motion<Scalar>& m) {
  return {cross(m.ang, columns[0].lin),
          m.ang[0] * columns[3].ang + m.ang[1] * columns[4].ang + m.ang[2] * columns[5].ang};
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
  // The frame "o" of the passes: where body 0 is the only root, body 0's own frame at this q
  // (an inertial frame that coincides with it, not one that moves with it), else the world.
  // Every output is a sum of frame-invariant dot products, so the frame changes no value; in
  // body 0's frame its axes are S (unit vectors for a free-flyer or an axis-aligned joint, so
  // that their dot products are component picks on SX), its pose drops out of every other
  // body's and only rotates gravity (the base acceleration) into the frame.
  bool single_root = nb > 0;
  for (int i = 1; i < nb && single_root; ++i) single_root = model.bodies[i].parent >= 0;
  // Forward: placements, velocities and accelerations in o (gravity as the base's), the
  // axes J in o and what a change of each dof does to its subtree's motion (data.X_o_body,
  // ov, oa, oJ, dVdq, dAdq, dAdv).
  Motion<Scalar> a_root = a_base;
  for (int i = 0; i < nb; ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    if (parent < 0 && single_root) {
      data.X_o_body[i] = Transform<Scalar>();
      a_root = data.X_parent_body[i].act_inv(a_base);
    } else {
      data.X_o_body[i] =
          parent < 0 ? data.X_parent_body[i] : data.X_o_body[parent] * data.X_parent_body[i];
    }
    const Motion<Scalar> ov_parent = parent < 0 ? Motion<Scalar>() : data.ov[parent];
    const Motion<Scalar>& oa_parent = parent < 0 ? a_root : data.oa[parent];
    Motion<Scalar>& ov = data.ov[i] = ov_parent;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      data.oJ[c] = data.X_o_body[i].act(data.S[i][k]);
      ov += v[c] * data.oJ[c];
    }
    Motion<Scalar>& oa = data.oa[i] = oa_parent;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      data.dVdq[c] = cross_motion(ov_parent, data.oJ[c]);
      // dJ/dt = v x J; for a one-dof joint v = v_parent + v_c J, and J x J = 0 (on SX the
      // product would be written out again: it does not cancel)
      const Motion<Scalar> dJ = joint.nv == 1 ? data.dVdq[c] : cross_motion(ov, data.oJ[c]);
      oa += a[c] * data.oJ[c] + v[c] * dJ;
      data.dAdq[c] = cross_motion(oa_parent, data.oJ[c]) + cross_motion(ov_parent, data.dVdq[c]);
      data.dAdv[c] = dJ + data.dVdq[c];
    }
    // body force f = I a + v x* I v - f_ext, all in o
    const Inertia<Scalar> oI = data.X_o_body[i].act(data.I[i]);
    data.oF[i] = oI * oa + cross_force(ov, oI * ov);
    if (f_ext) {
      const Scalar* w = f_ext->data() + 6 * i;
      data.oF[i] -= data.X_o_body[i].act(Force<Scalar>{{w[0], w[1], w[2]}, {w[3], w[4], w[5]}});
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
    // whether the rows above read all of dFdq, dFdv: in the world, or below a free-flyer at
    // body 0 (its six unit axes pick every entry). Under a fixed base the axes in body 0's
    // frame are often sparse (parallel axes stay constant there) and the rows read a few
    // entries (UR5, Panda: 2 % more nodes with the diagonal from dFdq, dFdv)
    const bool full_rows_above =
        data.parent_dof[first] >= 0 && (!single_root || model.bodies[0].joint.nv == 6);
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
      // Q = J_r^T dYcrb: a row, dotted with motions (its linear part is 0); the columns'
      // linear parts 2 e x f give J.lin . (e x 2 f) = e . (2 f x J.lin)
      Force<Scalar> Q;
      Q.ang = cross(dY[0].lin, J.lin);
      for (int e = 3; e < 6; ++e) Q[e] = Q[e] + dot(J.ang, dY[std::size_t(e)].ang);
      for (int col = last; col >= 0; col = data.parent_dof[col]) {
        if (col == c && full_rows_above) {
          // the diagonal from dFdq, dFdv, built anyway for the rows above: the same value
          // (J_c . (J_c x* F) = 0), fewer operations
          dq(c, c) = dot(J, dFdq);
          dv(c, c) = dot(J, dFdv);
          continue;
        }
        dq(c, col) = dot(data.dAdq[col], P) + dot(data.dVdq[col].ang, Q.ang);
        dv(c, col) = dot(data.dAdv[col], P) + dot(data.oJ[col].ang, Q.ang);
      }
    }
    const int parent = model.bodies[i].parent;
    if (parent >= 0) {
      data.oF[parent] += F;
      data.oYcrb[parent] += Y;
      data.doYcrb[parent][0].lin += dY[0].lin;
      for (std::size_t e = 3; e < 6; ++e)  // (the linear columns stay 0)
        data.doYcrb[parent][e].ang += dY[e].ang;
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

// The Coriolis matrix, in world coordinates.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

namespace detail {

// C = sum_i J_i^T (I_i dJ_i + B_i J_i) with B(I, v) m = 1/2 (v x* (I m) - I (v x m) + m x* (I v))
// is the matrix of the Christoffel symbols (Echeandia & Wensing 2021): B + B^T = dI/dt and
// B v = v x* I v. Split as B = 1/2 (dI/dt + [m -> m x* h]) with h = I v: dI/dt = X + X^T for
// X = (v x*) I is symmetric and the second part is skew, so a subtree's sum of B is kept as
// its inertia rate, a symmetric 6x6 as six force columns (add_inertia_rate fills both
// triangles), and its momentum.
template <class Scalar>
void add_inertia_rate(const Inertia<Scalar>& I, const Motion<Scalar>& v,
                      std::array<Force<Scalar>, 6>& dI) {
  Force<Scalar> X[6];  // columns of (v x*) I
  for (int k = 0; k < 6; ++k) {
    Motion<Scalar> e;
    e[k] = Scalar(1.0);
    X[k] = cross_force(v, I * e);
  }
  for (int c = 0; c < 6; ++c)
    for (int r = 0; r <= c; ++r) {
      const Scalar sum = dI[std::size_t(c)][r] + X[c][r] + X[r][c];
      dI[std::size_t(c)][r] = sum, dI[std::size_t(r)][c] = sum;
    }
}

// The 6x6 of six force columns S applied to m
template <class Scalar>
Force<Scalar> times(const std::array<Force<Scalar>, 6>& S, const Motion<Scalar>& m) {
  Force<Scalar> f;
  for (int r = 0; r < 6; ++r) {
    Scalar s = S[0][r] * m[0];
    for (int c = 1; c < 6; ++c) s = s + S[std::size_t(c)][r] * m[c];
    f[r] = s;
  }
  return f;
}

}  // namespace detail

// With world-frame joint axes J_r, their rates dJ_r = v_body x J_r, and per subtree the
// composite world inertia IC, inertia rate dIC and momentum hC (data.S_world, dS_world,
// IC_world, dIC_world, hC_world), B J = 1/2 (dIC J + J x* hC),
// B^T J = 1/2 (dIC J - J x* hC); for dof c of body i and r of i or an ancestor:
// C(r, c) = J_r . (IC dJ_c + B J_c), C(c, r) = dJ_r . IC J_c + J_r . B^T J_c.
template <class Scalar>
const Vector<Scalar>& coriolis_matrix(const Model& model, Data<Scalar>& data,
                                      const Vector<Scalar>& q, const Vector<Scalar>& v) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("v", v.size(), model.nv);
  const int nb = model.nb(), nv = model.nv;
  for (int i = 0; i < nb; ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    data.X_world_body[i] = parent < 0 ? X : data.X_world_body[parent] * X;
    const Transform<Scalar>& X_world = data.X_world_body[i];
    const Motion<Scalar> vJ = joint_motion(joint, data.S[i], v.data() + joint.idx_v);
    data.v[i] = parent < 0 ? vJ : X.act_inv(data.v[parent]) + vJ;
    const Motion<Scalar> v_world = X_world.act(data.v[i]);
    for (int k = 0; k < joint.nv; ++k) {
      data.S_world[joint.idx_v + k] = X_world.act(data.S[i][k]);
      data.dS_world[joint.idx_v + k] = cross_motion(v_world, data.S_world[joint.idx_v + k]);
    }
    data.IC_world[i] = X_world.act(data.I[i]);
    data.hC_world[i] = data.IC_world[i] * v_world;
    data.dIC_world[i].fill(Force<Scalar>());
    detail::add_inertia_rate(data.IC_world[i], v_world, data.dIC_world[i]);
  }
  data.C.assign(std::size_t(nv) * nv, Scalar(0.0));  // allocates on the first call only
  auto C = [&](int r, int c) -> Scalar& { return data.C[std::size_t(c) * nv + r]; };
  for (int i = nb - 1; i >= 0; --i) {
    const JointModel& joint = model.bodies[i].joint;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      const Force<Scalar> dI_J = detail::times(data.dIC_world[i], data.S_world[c]);
      const Force<Scalar> J_h = cross_force(data.S_world[c], data.hC_world[i]);
      const Force<Scalar> F = data.IC_world[i] * data.dS_world[c] + Scalar(0.5) * (dI_J + J_h);
      const Force<Scalar> G = data.IC_world[i] * data.S_world[c];
      const Force<Scalar> H = Scalar(0.5) * (dI_J - J_h);
      for (int l = 0; l < joint.nv; ++l)
        C(joint.idx_v + l, c) = dot(data.S_world[joint.idx_v + l], F);
      for (int j = model.bodies[i].parent; j >= 0; j = model.bodies[j].parent) {
        const JointModel& up = model.bodies[j].joint;
        for (int l = 0; l < up.nv; ++l) {
          const int r = up.idx_v + l;
          C(r, c) = dot(data.S_world[r], F);
          C(c, r) = dot(data.dS_world[r], G) + dot(data.S_world[r], H);
        }
      }
    }
    const int parent = model.bodies[i].parent;
    if (parent >= 0) {
      data.IC_world[parent] += data.IC_world[i];
      data.hC_world[parent] += data.hC_world[i];
      for (std::size_t e = 0; e < 6; ++e)
        for (int r = 0; r < 6; ++r)
          data.dIC_world[parent][e][r] = data.dIC_world[parent][e][r] + data.dIC_world[i][e][r];
    }
  }
  return data.C;
}

}  // namespace casadyn

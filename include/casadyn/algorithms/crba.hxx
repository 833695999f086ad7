// CRBA: the joint-space inertia matrix from composite rigid-body inertias.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/algorithms/rnea.hxx"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

// RBDA table 6.2: IC_i = I_i + sum of the children's IC; F = IC_i S_i; M_ii = S_i^T F, and
// walking up the ancestors j with F in their frame, M_ji = S_j^T F.
template <class Scalar>
const Vector<Scalar>& crba(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q) {
  detail::check_size("q", q.size(), model.nq);
  const int nv = model.nv;
  for (int i = 0; i < model.nb(); ++i) {
    data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(model.bodies[i].joint, q);
    data.IC[i] = data.I[i];
  }
  data.M.assign(std::size_t(nv) * nv, Scalar(0.0));  // allocates on the first call only
  for (int i = model.nb() - 1; i >= 0; --i) {
    const JointModel& joint = model.bodies[i].joint;
    for (int k = 0; k < joint.nv; ++k) {
      const int col = joint.idx_v + k;
      Force<Scalar> F = data.IC[i] * data.S[i][k];
      for (int l = 0; l <= k; ++l) {
        Scalar m = dot(data.S[i][l], F);
        if (l == k && !data.armature.empty()) m = m + data.armature[std::size_t(col)];  // M + Ia
        data.M[std::size_t(col) * nv + joint.idx_v + l] = m;
        data.M[std::size_t(joint.idx_v + l) * nv + col] = m;
      }
      for (int j = i; model.bodies[j].parent >= 0;) {
        F = data.X_parent_body[j].act(F);
        j = model.bodies[j].parent;
        const JointModel& up = model.bodies[j].joint;
        for (int l = 0; l < up.nv; ++l) {
          const Scalar m = dot(data.S[j][l], F);
          data.M[std::size_t(col) * nv + up.idx_v + l] = m;
          data.M[std::size_t(up.idx_v + l) * nv + col] = m;
        }
      }
    }
    const int parent = model.bodies[i].parent;
    if (parent >= 0) data.IC[parent] += data.X_parent_body[i].act(data.IC[i]);
  }
  return data.M;
}

// RBDA table 6.3: M = L^T D L with L following the tree (no fill-in). Factorises data.M
// into data.ltdl: D on the diagonal, L below it on the tree's paths (other entries unused).
template <class Scalar>
void ltdl_factor(const Model& model, Data<Scalar>& data) {
  const int n = model.nv;
  const std::vector<int>& lambda = data.parent_dof;
  if (data.M.size() != std::size_t(n) * n)
    throw std::invalid_argument("ltdl_factor: data.M is not the mass matrix (run crba first)");
  data.ltdl = data.M;
  auto h = [&](int r, int c) -> Scalar& { return data.ltdl[std::size_t(c) * n + r]; };
  for (int k = n - 1; k >= 0; --k) {
    ScalarTraits<Scalar>::check_positive(h(k, k), [k] {
      return "mass matrix is not positive definite at dof " + std::to_string(k);
    });
    const Scalar inv_d = Scalar(1.0) / h(k, k);
    for (int i = lambda[k]; i >= 0; i = lambda[i]) {
      const Scalar l = h(k, i) * inv_d;
      for (int j = i; j >= 0; j = lambda[j]) h(i, j) = h(i, j) - l * h(k, j);
      h(k, i) = l;
    }
  }
}

// x <- M^-1 x = L^-1 D^-1 L^-T x, with the factor of ltdl_factor.
template <class Scalar>
void ltdl_solve(const Model& model, const Data<Scalar>& data, Scalar* x) {
  const int n = model.nv;
  const std::vector<int>& lambda = data.parent_dof;
  auto h = [&](int r, int c) -> const Scalar& { return data.ltdl[std::size_t(c) * n + r]; };
  for (int i = n - 1; i >= 0; --i)  // L^-T
    for (int j = lambda[i]; j >= 0; j = lambda[j]) x[j] = x[j] - h(i, j) * x[i];
  for (int i = 0; i < n; ++i) x[i] = x[i] / h(i, i);  // D^-1
  for (int i = 0; i < n; ++i)                         // L^-1
    for (int j = lambda[i]; j >= 0; j = lambda[j]) x[i] = x[i] - h(i, j) * x[j];
}

// a = M^-1 (tau - C v - g), by CRBA and the L^T D L factorisation.
template <class Scalar>
const Vector<Scalar>& forward_dynamics_crba(const Model& model, Data<Scalar>& data,
                                            const Vector<Scalar>& q, const Vector<Scalar>& v,
                                            const Vector<Scalar>& tau) {
  detail::check_size("tau", tau.size(), model.nv);
  detail::rnea<Scalar>(model, data, q, &v, nullptr, nullptr, data.a_gravity, data.bias);
  crba(model, data, q);
  ltdl_factor(model, data);
  for (int i = 0; i < model.nv; ++i) data.ddq[i] = tau[i] - data.bias[i];
  ltdl_solve(model, data, data.ddq.data());
  return data.ddq;
}

}  // namespace casadyn

// The catalogue's analytical derivatives, templated on the scalar like evaluate: inverse
// dynamics by the RNEA derivatives (algorithms/rnea_derivatives.hxx), the Coriolis and gravity
// vectors as its special cases, forward dynamics as -M^-1 dID at a = FD (Carpentier & Mansard
// 2018) with M^-1 applied through the tree-sparse L^T D L factor. The outputs are those of
// outputs(model, f) for the tangent form, each column-major.
#pragma once

#include "casadyn/algorithms/algorithms_impl.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/catalogue/catalogue.hpp"

namespace casadyn {

namespace detail {

// dtau/df_ext (nv x 6 nb, nb the interface's bodies): column 6 j + k is -J^T of the unit
// wrench e_k on body j (body frame), the axes of j's ancestors against that wrench in
// rnea_derivatives' frame o (zero for a public body welded to the world).
template <class Scalar>
void torque_by_wrench(const Model& model, const Data<Scalar>& data, Vector<Scalar>& out) {
  const int nv = model.nv, nb = model.n_public_bodies();
  out.assign(std::size_t(nv) * 6 * nb, Scalar(0.0));
  for (int b = 0; b < nb; ++b) {
    const bool own = model.public_bodies.empty();
    const int j = own ? b : model.public_bodies[std::size_t(b)].body;
    if (j < 0) continue;
    const JointModel& joint = model.bodies[j].joint;
    for (int k = 0; k < 6; ++k) {
      Force<Scalar> e;
      e[k] = Scalar(-1.0);
      if (!own)
        e = Transform<Scalar>::cast(model.public_bodies[std::size_t(b)].X_body_public).act(e);
      const Force<Scalar> f = data.X_o_body[j].act(e);
      Scalar* column = out.data() + std::size_t(6 * b + k) * nv;
      for (int r = joint.idx_v + joint.nv - 1; r >= 0; r = data.parent_dof[r])
        column[r] = dot(data.oJ[r], f);
    }
  }
}

// dtau/da = M from the composite inertias that rnea_derivatives leaves in data.oYcrb (its
// frame o), into data.M: M_rc = J_r . (Ycrb_i J_c) for c a dof of body i and r = c or a dof
// before it on its path (Pinocchio's dFda). On numbers in place of crba, which walks the tree
// again (its joint transforms, and each column carried up to the root).
template <class Scalar>
const Vector<Scalar>& mass_matrix_of_composites(const Model& model, Data<Scalar>& data) {
  const std::size_t nv = std::size_t(model.nv);
  data.M.assign(nv * nv, Scalar(0.0));  // allocates on the first call only
  for (int i = 0; i < model.nb(); ++i) {
    const JointModel& joint = model.bodies[i].joint;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      const Force<Scalar> P = data.oYcrb[i] * data.oJ[c];
      for (int r = c; r >= 0; r = data.parent_dof[r])
        data.M[std::size_t(c) * nv + r] = data.M[std::size_t(r) * nv + c] = dot(data.oJ[r], P);
      if (!data.armature.empty())  // M + Ia, as crba
        data.M[std::size_t(c) * (nv + 1)] += data.armature[std::size_t(c)];
    }
  }
  return data.M;
}

// y <- y - a x over n entries (x and y distinct rows)
template <class Scalar>
void subtract_scaled(Scalar* y, const Scalar* x, const Scalar& a, int n) {
  for (int k = 0; k < n; ++k) y[k] = y[k] - a * x[k];
}

// X <- M^-1 X for the right-hand sides -dID/dq, -dID/dv, I (nv columns each) and -dID/df (nf),
// ltdl_solve's three sweeps with the factor of ltdl_factor on all of them at once: row r of
// `rows` (nv x m, row-major) holds row r of the right-hand sides, the first three interleaved
// (entry 3 c + b: column c of block b) and then dID/df's, so that every step of a sweep is a
// contiguous update of part of a row. Tree-sparse: before the L^-1 sweep, row i of the first
// three blocks is 0 outside columns [path_first(i), subtree_end(i)) (the dofs on i's path and
// in its subtree), so L^-T updates only those. Each entry gets ltdl_solve's operations in its
// order (the skipped ones subtract l * 0).
template <class Scalar>
void ltdl_solve_derivative_rows(const Model& model, const Data<Scalar>& data, Scalar* rows,
                                int nf) {
  const int n = model.nv, m = 3 * n + nf;
  const std::vector<int>& lambda = data.parent_dof;
  auto h = [&](int r, int c) { return data.ltdl[std::size_t(c) * std::size_t(n) + r]; };
  auto row = [&](int i) { return rows + std::size_t(i) * std::size_t(m); };
  for (int i = n - 1; i >= 0; --i) {  // L^-T
    const int first = 3 * data.path_first[std::size_t(i)];
    const int width = 3 * data.subtree_end[std::size_t(i)] - first;
    const Scalar* xi = row(i);
    for (int j = lambda[i]; j >= 0; j = lambda[j]) {
      const Scalar l = h(i, j);
      Scalar* xj = row(j);
      subtract_scaled(xj + first, xi + first, l, width);
      if (nf > 0) subtract_scaled(xj + 3 * n, xi + 3 * n, l, nf);
    }
  }
  for (int i = 0; i < n; ++i) {  // D^-1
    const Scalar d = h(i, i);
    Scalar* xi = row(i);
    for (int k = 0; k < m; ++k) xi[k] = xi[k] / d;
  }
  for (int i = 0; i < n; ++i)  // L^-1
    for (int j = lambda[i]; j >= 0; j = lambda[j]) subtract_scaled(row(i), row(j), h(i, j), m);
}

// The forward-dynamics derivatives on numbers: the same values as the generic path
// (forward_dynamics_derivative_columns, then -M^-1 of each column), with a = FD solved in
// data.ddq and M^-1 applied to all 3 nv (+ 6 nb) columns at once by
// ltdl_solve_derivative_rows on their transposes (data.solve_rows); nothing allocated after
// the first call.
template <class Scalar>
void forward_dynamics_derivatives_numeric(const Model& model, Data<Scalar>& data,
                                          const FunctionName& f,
                                          const std::vector<Vector<Scalar>>& in,
                                          std::vector<Vector<Scalar>>& out) {
  using K = FunctionKind;
  check_size("inputs", in.size(), int(f.spec().inputs.size()));
  model.require_forward_dynamics();
  const Vector<Scalar>* f_ext = f.kind == K::forward_dynamics_fext
                                    ? body_wrenches_of_public_wrenches(model, data, in[3])
                                    : nullptr;
  const Vector<Scalar>&q = in[0], &v = in[1], &tau = in[2];
  const std::size_t nv = std::size_t(model.nv);
  crba(model, data, q);
  ltdl_factor(model, data);
  Vector<Scalar>& acc = data.ddq;
  detail::rnea<Scalar>(model, data, q, &v, nullptr, f_ext, data.a_gravity, acc);
  for (std::size_t i = 0; i < nv; ++i) acc[i] = tau[i] - acc[i];
  ltdl_solve(model, data, acc.data());
  detail::rnea_derivatives(model, data, q, v, acc, f_ext, data.a_gravity);
  out.resize(f_ext ? 4 : 3);
  if (f_ext) torque_by_wrench(model, data, out[3]);
  // the right-hand sides' rows: -dID/dq, -dID/dv and I interleaved, then -dID/df_ext
  const std::size_t nf = f_ext ? out[3].size() / nv : 0, m = 3 * nv + nf;
  data.solve_rows.resize(nv * m);  // allocates on the first call only
  Scalar* rows = data.solve_rows.data();
  for (std::size_t r = 0; r < nv; ++r) {
    Scalar* x = rows + r * m;
    for (std::size_t c = 0; c < nv; ++c) {
      x[3 * c] = -data.dtau_dq[c * nv + r];
      x[3 * c + 1] = -data.dtau_dv[c * nv + r];
      x[3 * c + 2] = Scalar(r == c ? 1.0 : 0.0);
    }
    for (std::size_t c = 0; c < nf; ++c) x[3 * nv + c] = -out[3][c * nv + r];
  }
  ltdl_solve_derivative_rows(model, data, rows, int(nf));
  for (std::size_t b = 0; b < out.size(); ++b) out[b].resize(nv * (b < 3 ? nv : nf));
  for (std::size_t r = 0; r < nv; ++r) {
    const Scalar* x = rows + r * m;
    for (std::size_t c = 0; c < nv; ++c) {
      out[0][c * nv + r] = x[3 * c];
      out[1][c * nv + r] = x[3 * c + 1];
      out[2][c * nv + r] = x[3 * c + 2];
    }
    for (std::size_t c = 0; c < nf; ++c) out[3][c * nv + r] = x[3 * nv + c];
  }
}

}  // namespace detail

// Forward dynamics' derivatives before M^-1 (Carpentier & Mansard 2018): the inverse-dynamics
// derivatives at a = FD(q, v, tau), dID/dq, dID/dv (and dID/df_ext), each column-major with nv
// rows, into `columns`; -M^-1 of each column is the derivative of a. M's L^T D L factor is left
// in data.ltdl (ltdl_solve applies M^-1).
template <class Scalar>
void forward_dynamics_derivative_columns(const Model& model, Data<Scalar>& data,
                                         const FunctionName& f,
                                         const std::vector<Vector<Scalar>>& in,
                                         std::vector<Vector<Scalar>>& columns) {
  using K = FunctionKind;
  detail::check_size("inputs", in.size(), int(f.spec().inputs.size()));
  model.require_forward_dynamics();
  const Vector<Scalar>* f_ext = f.kind == K::forward_dynamics_fext
                                    ? body_wrenches_of_public_wrenches(model, data, in[3])
                                    : nullptr;
  const Vector<Scalar>&q = in[0], &v = in[1], &tau = in[2];
  // M and its factor (for M^-1), then a = M^-1 (tau - ID(q, v, 0)) with them, for every form
  // (the same function): fewer operations than ABA's articulated inertias beside them
  crba(model, data, q);
  ltdl_factor(model, data);
  Vector<Scalar> acc(std::size_t(model.nv), Scalar(0.0));
  detail::rnea<Scalar>(model, data, q, &v, nullptr, f_ext, data.a_gravity, acc);
  for (int i = 0; i < model.nv; ++i)
    acc[std::size_t(i)] = tau[std::size_t(i)] - acc[std::size_t(i)];
  ltdl_solve(model, data, acc.data());
  detail::rnea_derivatives(model, data, q, v, acc, f_ext, data.a_gravity);
  columns = {data.dtau_dq, data.dtau_dv};
  if (f_ext) detail::torque_by_wrench(model, data, columns.emplace_back());
}

// The tangent-space derivatives of f (has_analytical_derivatives(f.kind)); `in` as evaluate's.
template <class Scalar>
void evaluate_derivatives(const Model& model, Data<Scalar>& data, const FunctionName& f,
                          const std::vector<Vector<Scalar>>& in, std::vector<Vector<Scalar>>& out) {
  using K = FunctionKind;
  const FunctionSpec& s = f.spec();
  detail::check_size("inputs", in.size(), int(s.inputs.size()));
  if (s.needs_forward_dynamics) model.require_forward_dynamics();
  const Vector<Scalar>* f_ext =
      in.size() > 3 ? body_wrenches_of_public_wrenches(model, data, in[3]) : nullptr;
  const Vector<Scalar>* none = nullptr;
  auto zero = [&model] { return Vector<Scalar>(std::size_t(model.nv), Scalar(0.0)); };
  constexpr bool numeric = ScalarTraits<Scalar>::is_numeric;
  if (!numeric) out.clear();  // on numbers each case below reuses out's vectors
  switch (f.kind) {
    case K::inverse_dynamics:
    case K::inverse_dynamics_fext:
      // M from the same pass's composite inertias (on SX its products Ycrb J are the pass's
      // own, and in body 0's frame body 0's axes make its rows component picks)
      detail::rnea_derivatives(model, data, in[0], in[1], in[2], f_ext, data.a_gravity);
      out.resize(f_ext ? 4 : 3);  // on numbers copied into out's vectors
      out[0] = data.dtau_dq, out[1] = data.dtau_dv;
      out[2] = detail::mass_matrix_of_composites(model, data);
      if (f_ext) detail::torque_by_wrench(model, data, out[3]);
      return;
    case K::coriolis:
      detail::rnea_derivatives(model, data, in[0], in[1], zero(), none, Motion<Scalar>());
      out = {data.dtau_dq, data.dtau_dv};
      return;
    case K::gravity:
      detail::rnea_derivatives(model, data, in[0], zero(), zero(), none, data.a_gravity);
      out = {data.dtau_dq};
      return;
    case K::forward_dynamics:
    case K::forward_dynamics_fext:
    case K::forward_dynamics_crba: {  // the same function as forward_dynamics
      if constexpr (numeric) {
        detail::forward_dynamics_derivatives_numeric(model, data, f, in, out);
        return;
      }
      std::vector<Vector<Scalar>> columns;
      forward_dynamics_derivative_columns(model, data, f, in, columns);
      const int nv = model.nv;
      // -M^-1 B (B = dID/dx, column-major with nv rows), column by column
      auto solve = [&](Vector<Scalar> B, double sign) {
        for (std::size_t c = 0; c * nv < B.size(); ++c) {
          Scalar* x = B.data() + c * nv;
          for (int r = 0; r < nv; ++r) x[r] = Scalar(sign) * x[r];
          ltdl_solve(model, data, x);
        }
        return B;
      };
      Vector<Scalar> identity(std::size_t(nv) * nv, Scalar(0.0));
      for (int k = 0; k < nv; ++k) identity[std::size_t(k) * nv + k] = Scalar(1.0);
      out = {solve(columns[0], -1.0), solve(columns[1], -1.0), solve(identity, 1.0)};
      if (columns.size() > 2) out.push_back(solve(columns[2], -1.0));
      return;
    }
    default:
      throw std::invalid_argument(std::string(s.name) + " has no analytical derivatives");
  }
}

}  // namespace casadyn

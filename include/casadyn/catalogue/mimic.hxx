// The catalogue's evaluation under --mimic (docs/reduced_models.md): each function of
// the model with mimic joints resolved, composed from the full model's (every mimic joint an
// independent joint; Model::mimic) at q_full = G q + o, v_full = G v, a_full = G a:
//   tau = G^T tau_full, M = G^T M_full G, C = G^T C_full G, Y = G^T Y_full; J = J_full G (every
//   output with nv columns); forward dynamics a = M^-1 (tau - G^T b_full(q, v, f)), M = G^T
//   M_full G by a dense L D L^T (the mimic couplings fill the tree structure); integrate and
//   difference on the independent entries. Included by evaluate.hxx.
#pragma once

#include "casadyn/catalogue/catalogue.hpp"

namespace casadyn::detail {

// x_full[i] = multiplier[i] x[source[i]] + offset[i]; the independent entries copied.
template <class Scalar>
Vector<Scalar> expand(const Vector<Scalar>& x, const std::vector<int>& source,
                      const std::vector<double>& multiplier, const std::vector<double>* offset) {
  Vector<Scalar> out(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Scalar& xi = x.at(std::size_t(source[i]));
    const double o = offset ? (*offset)[i] : 0.0;
    out[i] = multiplier[i] == 1.0 && o == 0.0 ? xi : multiplier[i] * xi + o;
  }
  return out;
}

// G^T Y for Y with rows full nv (cols columns, column-major).
template <class Scalar>
Vector<Scalar> rows_back(const MimicMap& m, int nv, const Vector<Scalar>& Y, int cols) {
  const std::size_t full_nv = m.v_source.size();
  Vector<Scalar> out(std::size_t(nv) * std::size_t(cols), Scalar(0.0));
  for (int c = 0; c < cols; ++c)
    for (std::size_t i = 0; i < full_nv; ++i)
      out[std::size_t(m.v_source[i] + nv * c)] +=
          m.v_multiplier[i] == 1.0 ? Y[i + full_nv * std::size_t(c)]
                                   : m.v_multiplier[i] * Y[i + full_nv * std::size_t(c)];
  return out;
}

// Y G for Y with columns full nv (rows rows, column-major).
template <class Scalar>
Vector<Scalar> cols_back(const MimicMap& m, int nv, const Vector<Scalar>& Y, int rows) {
  Vector<Scalar> out(std::size_t(rows) * std::size_t(nv), Scalar(0.0));
  for (std::size_t j = 0; j < m.v_source.size(); ++j)
    for (int r = 0; r < rows; ++r)
      out[std::size_t(r + rows * m.v_source[j])] +=
          m.v_multiplier[j] == 1.0 ? Y[std::size_t(r) + std::size_t(rows) * j]
                                   : m.v_multiplier[j] * Y[std::size_t(r) + std::size_t(rows) * j];
  return out;
}

template <class Scalar>
Vector<Scalar> entries_of(const Vector<Scalar>& x, const std::vector<int>& entries) {
  Vector<Scalar> out;
  for (int i : entries) out.push_back(x.at(std::size_t(i)));
  return out;
}

// x = A^-1 b, A symmetric positive definite (n x n, column-major), by L D L^T.
template <class Scalar>
Vector<Scalar> solve_spd(Vector<Scalar> A, Vector<Scalar> b, int n) {
  auto at = [&A, n](int i, int j) -> Scalar& { return A[std::size_t(i + n * j)]; };
  for (int j = 0; j < n; ++j) {  // A's lower triangle becomes L (unit diagonal), its diagonal D
    for (int k = 0; k < j; ++k) at(j, j) -= at(j, k) * at(j, k) * at(k, k);
    ScalarTraits<Scalar>::check_positive(at(j, j), [j] {
      return "forward dynamics (--mimic): M is not positive definite at " + std::to_string(j);
    });
    for (int i = j + 1; i < n; ++i) {
      for (int k = 0; k < j; ++k) at(i, j) -= at(i, k) * at(j, k) * at(k, k);
      at(i, j) /= at(j, j);
    }
  }
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < i; ++k) b[std::size_t(i)] -= at(i, k) * b[std::size_t(k)];
  for (int i = 0; i < n; ++i) b[std::size_t(i)] /= at(i, i);
  for (int i = n - 1; i >= 0; --i)
    for (int k = i + 1; k < n; ++k) b[std::size_t(i)] -= at(k, i) * b[std::size_t(k)];
  return b;
}

template <class Scalar>
void evaluate_mimic(const Model& model, Data<Scalar>& data, const FunctionName& f,
                    const std::vector<Vector<Scalar>>& in, std::vector<Vector<Scalar>>& out,
                    const FunctionOptions& options) {
  const MimicMap& m = *model.mimic;
  const Model& full = *m.full;
  const FunctionSpec& s = f.spec();
  Data<Scalar> fd(full);
  fd.I = data.I;                  // the inertias as given (symbolic parameters)
  fd.a_gravity = data.a_gravity;  // and gravity (symbolic gravity)
  std::vector<Vector<Scalar>> in_full(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    const ArgumentSpec& a = s.inputs[k];
    if (a.rows.of == Dim::nq) in_full[k] = expand(in[k], m.q_source, m.q_multiplier, &m.q_offset);
    else if (a.rows.of == Dim::nv) in_full[k] = expand(in[k], m.v_source, m.v_multiplier, nullptr);
    else in_full[k] = in[k];
  }
  using K = FunctionKind;
  out.resize(s.outputs.size());
  switch (f.kind) {
    case K::forward_dynamics:
    case K::forward_dynamics_fext:
    case K::forward_dynamics_crba:
    case K::forward_dynamics_fext_frames: {
      const Vector<Scalar> zero(std::size_t(full.nv), Scalar(0.0));
      const Vector<Scalar>* f_ext = f.kind == K::forward_dynamics_fext ? &in[3] : nullptr;
      if (f.kind == K::forward_dynamics_fext_frames)
        f_ext = &body_wrenches_of_frame_wrenches(full, fd, in_full[0], options.fext_frames, in[3]);
      const Vector<Scalar> b =
          rows_back(m, model.nv, rnea(full, fd, in_full[0], in_full[1], zero, f_ext), 1);
      const Vector<Scalar> M = cols_back(
          m, model.nv, rows_back(m, model.nv, crba(full, fd, in_full[0]), full.nv), model.nv);
      Vector<Scalar> rhs = in[2];
      for (std::size_t i = 0; i < rhs.size(); ++i) rhs[i] -= b[i];
      out[0] = solve_spd(M, rhs, model.nv);
      return;
    }
    case K::integrate:
      out[0] = entries_of(integrate(full, fd, in_full[0], in_full[1]), m.q_free);
      return;
    case K::difference:
      out[0] = entries_of(difference(full, fd, in_full[0], in_full[1]), m.v_free);
      return;
    case K::forward_dynamics_contact:
    case K::impulse_dynamics:
    case K::base_regressor:  // refused by FunctionNames::parse (available_with_mimic)
      throw ModelError(std::string(s.name) + " is not available with --mimic");
    default:
      break;
  }
  evaluate(full, fd, f, in_full, out, options);
  const std::vector<Argument> shapes = outputs(full, f.base(), options);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const ArgumentSpec& a = s.outputs[k];
    if (a.rows.of == Dim::nv) out[k] = rows_back(m, model.nv, out[k], shapes[k].cols);
    if (a.cols.of == Dim::nv)
      out[k] = cols_back(m, model.nv, out[k], a.rows.of == Dim::nv ? model.nv : shapes[k].rows);
  }
}

}  // namespace casadyn::detail

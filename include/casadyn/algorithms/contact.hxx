// Contact-constrained forward dynamics and impulse dynamics (Pinocchio's
// forwardDynamics(q, v, tau, J, gamma) and impulseDynamics(q, v, J, r_coeff = 0)). Contact rows:
// a 3d contact the frame origin's linear motion, a 6d one the whole frame, world axes
// (LOCAL_WORLD_ALIGNED). The KKT system [M J^T; J 0] [a; -lambda] = [tau - b; -gamma] is solved
// with the tree-sparse L^T D L factor of M and the operational-space inverse G = J M^-1 J^T
// (m x m, its own L D L^T): lambda = -G^-1 (J a0 + gamma), a = a0 + M^-1 J^T lambda with
// a0 = M^-1 (tau - b). No dense (nv + m) x (nv + m) matrix.
#pragma once

#include "casadyn/algorithms/crba.hxx"
#include "casadyn/algorithms/frame_kinematics.hxx"

namespace casadyn {

namespace detail {

// The contact rows data.Jc (m x nv, column-major) at q, and with v their drift
// data.gamma = J-dot v (the classical acceleration at a = 0).
template <class Scalar>
void contact_rows(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                  const Vector<Scalar>* v, const std::vector<Contact>& contacts) {
  int m = 0;
  for (const Contact& c : contacts) m += c.dim;
  const int nv = model.nv;
  data.Jc.assign(std::size_t(m) * nv, Scalar(0.0));
  data.gamma.assign(std::size_t(m), Scalar(0.0));
  if (v) {
    const Vector<Scalar> zero(std::size_t(nv), Scalar(0.0));
    forward_kinematics(model, data, q, *v, zero);
    int row = 0;
    for (const Contact& c : contacts) {
      const Motion<Scalar> drift =
          frame_classical_acceleration(model, data, c.frame, JacobianFrame::world);
      for (int r = 0; r < c.dim; ++r) data.gamma[std::size_t(row + r)] = drift[r];
      row += c.dim;
    }
  }
  int row = 0;
  for (const Contact& c : contacts) {
    const Vector<Scalar>& J = frame_jacobian(model, data, q, c.frame, JacobianFrame::world);
    for (int col = 0; col < nv; ++col)
      for (int r = 0; r < c.dim; ++r)
        data.Jc[std::size_t(col) * m + row + r] = J[std::size_t(6 * col + r)];
    row += c.dim;
  }
}

// Y = M^-1 J^T (nv x m) with the factor of ltdl_factor, G = J Y (m x m) and its L D L^T
// factor in place (data.Gc: D on the diagonal, L below). On double a pivot that is not
// positive throws NumericError: the contact rows are dependent at this configuration.
template <class Scalar>
void operational_space_inverse(const Model& model, Data<Scalar>& data) {
  const int nv = model.nv, m = int(data.gamma.size());
  data.Yc.assign(std::size_t(nv) * m, Scalar(0.0));
  for (int r = 0; r < m; ++r) {
    Scalar* y = data.Yc.data() + std::size_t(r) * nv;
    for (int col = 0; col < nv; ++col) y[col] = data.Jc[std::size_t(col) * m + r];
    ltdl_solve(model, data, y);
  }
  data.Gc.assign(std::size_t(m) * m, Scalar(0.0));
  auto G = [&](int i, int j) -> Scalar& { return data.Gc[std::size_t(j) * m + i]; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j <= i; ++j) {
      Scalar g(0.0);
      for (int col = 0; col < nv; ++col)
        g = g + data.Jc[std::size_t(col) * m + i] * data.Yc[std::size_t(j) * nv + col];
      G(i, j) = g;
    }
  for (int j = 0; j < m; ++j) {  // G = L D L^T, column by column
    for (int k = 0; k < j; ++k) G(j, j) = G(j, j) - G(j, k) * G(j, k) * G(k, k);
    ScalarTraits<Scalar>::check_positive(G(j, j), [j] {
      return "the contact rows are dependent (row " + std::to_string(j) +
             "): J M^-1 J^T is singular";
    });
    for (int i = j + 1; i < m; ++i) {
      Scalar s = G(i, j);
      for (int k = 0; k < j; ++k) s = s - G(i, k) * G(j, k) * G(k, k);
      G(i, j) = s / G(j, j);
    }
  }
}

// x <- G^-1 x with the factor of operational_space_inverse.
template <class Scalar>
void operational_space_solve(const Data<Scalar>& data, Vector<Scalar>& x) {
  const int m = int(x.size());
  auto G = [&](int i, int j) -> const Scalar& { return data.Gc[std::size_t(j) * m + i]; };
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < i; ++k) x[i] = x[i] - G(i, k) * x[k];
  for (int i = 0; i < m; ++i) x[i] = x[i] / G(i, i);
  for (int i = m - 1; i >= 0; --i)
    for (int k = i + 1; k < m; ++k) x[i] = x[i] - G(k, i) * x[k];
}

// x <- x + Y lambda (nv)
template <class Scalar>
void add_contact_motion(const Data<Scalar>& data, const Vector<Scalar>& lambda, Vector<Scalar>& x) {
  const std::size_t nv = x.size();
  for (std::size_t r = 0; r < lambda.size(); ++r)
    for (std::size_t col = 0; col < nv; ++col) x[col] = x[col] + data.Yc[r * nv + col] * lambda[r];
}

// J x (m)
template <class Scalar>
Vector<Scalar> contact_times(const Data<Scalar>& data, const Vector<Scalar>& x) {
  const std::size_t m = data.gamma.size();
  Vector<Scalar> y(m, Scalar(0.0));
  for (std::size_t col = 0; col < x.size(); ++col)
    for (std::size_t r = 0; r < m; ++r) y[r] = y[r] + data.Jc[col * m + r] * x[col];
  return y;
}

}  // namespace detail

template <class Scalar>
const Vector<Scalar>& forward_dynamics_contact(const Model& model, Data<Scalar>& data,
                                               const Vector<Scalar>& q, const Vector<Scalar>& v,
                                               const Vector<Scalar>& tau,
                                               const std::vector<Contact>& contacts) {
  detail::check_size("tau", tau.size(), model.nv);
  detail::contact_rows(model, data, q, &v, contacts);
  // a0 = M^-1 (tau - b)
  detail::rnea<Scalar>(model, data, q, &v, nullptr, nullptr, data.a_gravity, data.bias);
  crba(model, data, q);
  ltdl_factor(model, data);
  for (int i = 0; i < model.nv; ++i) data.ddq_contact[i] = tau[i] - data.bias[i];
  ltdl_solve(model, data, data.ddq_contact.data());
  detail::operational_space_inverse(model, data);
  // lambda = -G^-1 (J a0 + gamma); a = a0 + M^-1 J^T lambda
  data.lambda_c = detail::contact_times(data, data.ddq_contact);
  for (std::size_t r = 0; r < data.lambda_c.size(); ++r)
    data.lambda_c[r] = Scalar(-1.0) * (data.lambda_c[r] + data.gamma[r]);
  detail::operational_space_solve(data, data.lambda_c);
  detail::add_contact_motion(data, data.lambda_c, data.ddq_contact);
  return data.ddq_contact;
}

template <class Scalar>
const Vector<Scalar>& impulse_dynamics(const Model& model, Data<Scalar>& data,
                                       const Vector<Scalar>& q, const Vector<Scalar>& v,
                                       const std::vector<Contact>& contacts) {
  detail::check_size("v", v.size(), model.nv);
  detail::contact_rows(model, data, q, static_cast<const Vector<Scalar>*>(nullptr), contacts);
  crba(model, data, q);
  ltdl_factor(model, data);
  detail::operational_space_inverse(model, data);
  // J v_plus = 0 with M (v_plus - v) = J^T impulse: impulse = -G^-1 J v
  data.lambda_c = detail::contact_times(data, v);
  for (Scalar& x : data.lambda_c) x = Scalar(-1.0) * x;
  detail::operational_space_solve(data, data.lambda_c);
  data.v_plus = v;
  detail::add_contact_motion(data, data.lambda_c, data.v_plus);
  return data.v_plus;
}

}  // namespace casadyn

// Inertial parameters as a vector, their physical consistency and a smooth parameterisation
// of the consistent ones: the layout is Pinocchio's dynamicParameters, per body
// pi = [m, hx, hy, hz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz], h = m c, I about the body origin.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/spatial/scalar.hpp"

namespace casadyn {

// One body's inertia as its 10 parameters.
template <class Scalar>
void parameters_of_inertia(const Inertia<Scalar>& Y, Scalar* pi) {
  pi[0] = Y.mass, pi[1] = Y.h[0], pi[2] = Y.h[1], pi[3] = Y.h[2];
  pi[4] = Y.I.xx, pi[5] = Y.I.xy, pi[6] = Y.I.yy, pi[7] = Y.I.xz, pi[8] = Y.I.yz, pi[9] = Y.I.zz;
}

// The body inertia of 10 parameters (any values: no division).
template <class Scalar>
Inertia<Scalar> inertia_of_parameters(const Scalar* pi) {
  return {pi[0], {pi[1], pi[2], pi[3]}, Sym3<Scalar>(pi[4], pi[6], pi[9], pi[5], pi[7], pi[8])};
}

// The pseudo-inertia J = [[Sigma, h], [h^T, m]], Sigma = 1/2 tr(I) 1 - I = int x x^T dm
// (Wensing, Kim & Slotine 2017): positive definite iff the parameters are those of a body
// with a density (physically consistent, triangle inequalities included). J column-major 4x4.
template <class Scalar>
void pseudo_inertia(const Scalar* pi, Scalar* J) {
  const Inertia<Scalar> Y = inertia_of_parameters(pi);
  const Scalar half_trace = Scalar(0.5) * (Y.I.xx + Y.I.yy + Y.I.zz);
  const Mat3<Scalar> I = Y.I.full();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      J[4 * c + r] = r == c ? half_trace - I(r, c) : Scalar(-1.0) * I(r, c);
    J[12 + r] = J[4 * r + 3] = Y.h[r];
  }
  J[15] = Y.mass;
}

// The parameters of log-Cholesky coordinates theta = [alpha, d1, d2, d3, s12, s23, s13, t1,
// t2, t3] (Rucker & Wensing 2022, Pinocchio's LogCholeskyParameters order): J = U U^T with
// U = e^alpha [[e^d1, s12, s13, t1], [0, e^d2, s23, t2], [0, 0, e^d3, t3], [0, 0, 0, 1]].
// Every theta gives physically consistent parameters (J positive definite), and back.
template <class Scalar>
void parameters_of_log_cholesky(const Scalar* theta, Scalar* pi) {
  using T = ScalarTraits<Scalar>;
  const Scalar &d1 = theta[1], &d2 = theta[2], &d3 = theta[3], &s12 = theta[4], &s23 = theta[5],
               &s13 = theta[6], &t1 = theta[7], &t2 = theta[8], &t3 = theta[9];
  const Scalar e1 = T::exp(d1), e2 = T::exp(d2), e3 = T::exp(d3);
  const Scalar scale = T::exp(Scalar(2.0) * theta[0]);
  const Scalar raw[10] = {
      Scalar(1.0),
      t1,
      t2,
      t3,
      s23 * s23 + t2 * t2 + t3 * t3 + e2 * e2 + e3 * e3,
      Scalar(-1.0) * (s12 * e2 + s13 * s23 + t1 * t2),
      s12 * s12 + s13 * s13 + t1 * t1 + t3 * t3 + e1 * e1 + e3 * e3,
      Scalar(-1.0) * (s13 * e3 + t1 * t3),
      Scalar(-1.0) * (s23 * e3 + t2 * t3),
      s12 * s12 + s13 * s13 + s23 * s23 + t1 * t1 + t2 * t2 + e1 * e1 + e2 * e2,
  };
  for (int k = 0; k < 10; ++k) pi[k] = scale * raw[k];
}

}  // namespace casadyn

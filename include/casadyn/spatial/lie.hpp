// The exponential and logarithm of SO(3) (unit quaternions) and SE(3), and of SE(2), for
// integrate and difference (docs/conventions.md). Near the identity every
// coefficient switches to its Taylor series through ScalarTraits::if_less, so that neither the
// value nor its derivative (AD on symbols) is NaN at zero rotation (Pinocchio #1655, #2662).
#pragma once

#include "casadyn/spatial/scalar.hpp"
#include "casadyn/spatial/vec3.hpp"

namespace casadyn {

// x y z w, Hamilton product, as in URDF and Pinocchio
template <class Scalar>
struct Quaternion {
  Vec3<Scalar> xyz;
  Scalar w;

  friend Quaternion operator*(const Quaternion& a, const Quaternion& b) {
    return {a.w * b.xyz + b.w * a.xyz + cross(a.xyz, b.xyz), a.w * b.w - dot(a.xyz, b.xyz)};
  }
  Quaternion conjugate() const { return {Scalar(-1.0) * xyz, w}; }
};

namespace lie {

template <class Scalar>
using T = ScalarTraits<Scalar>;

// f(theta^2) by its series below `small` (in theta^2) and by `exact(theta)` above.
template <class Scalar, class Exact, class Series>
Scalar guarded(const Scalar& theta2, double small, Exact&& exact, Series&& series) {
  const Scalar safe = T<Scalar>::if_less(theta2, Scalar(small), Scalar(1.0), theta2);
  return T<Scalar>::if_less(theta2, Scalar(small), series(theta2), exact(T<Scalar>::sqrt(safe)));
}

// 1 - cos(t) as 2 sin^2(t / 2), without the cancellation near 0.
template <class Scalar>
Scalar one_minus_cos(const Scalar& t) {
  const Scalar s = T<Scalar>::sin(Scalar(0.5) * t);
  return Scalar(2.0) * s * s;
}

// exp(omega) as a unit quaternion, +-[sin(theta/2) omega/theta, cos(theta/2)], theta = |omega|.
template <class Scalar>
Quaternion<Scalar> exp3(const Vec3<Scalar>& omega) {
  const Scalar t2 = dot(omega, omega);
  const Scalar s = guarded(
      t2, 1e-8, [](const Scalar& t) { return T<Scalar>::sin(Scalar(0.5) * t) / t; },
      [](const Scalar& x) { return Scalar(0.5) - x / Scalar(48.0); });
  const Scalar c = guarded(
      t2, 1e-8, [](const Scalar& t) { return T<Scalar>::cos(Scalar(0.5) * t); },
      [](const Scalar& x) { return Scalar(1.0) - x / Scalar(8.0); });
  // of q and -q, the one with w >= 0: q exp3(omega) then stays on the side of q (q . result =
  // |q|^2 w), as Pinocchio's integrate picks it
  const Scalar sign = T<Scalar>::if_less(c, Scalar(0.0), Scalar(-1.0), Scalar(1.0));
  return {(sign * s) * omega, sign * c};
}

// log(q) of a unit quaternion: omega with |omega| <= pi (q and -q are one rotation).
template <class Scalar>
Vec3<Scalar> log3(const Quaternion<Scalar>& q) {
  const Scalar sign = T<Scalar>::if_less(q.w, Scalar(0.0), Scalar(-1.0), Scalar(1.0));
  const Vec3<Scalar> v = sign * q.xyz;
  const Scalar w = sign * q.w;
  const Scalar n2 = dot(v, v);
  // theta / n = 2 atan2(n, w) / n, and 2 / w (1 - n^2 / (3 w^2)) near n = 0
  const Scalar k = guarded(
      n2, 1e-8, [&w](const Scalar& n) { return Scalar(2.0) * T<Scalar>::atan2(n, w) / n; },
      [&w](const Scalar& x) {
        return Scalar(2.0) / w * (Scalar(1.0) - x / (Scalar(3.0) * w * w));
      });
  return k * v;
}

// V(omega) u = u + A omega x u + B omega x (omega x u), A = (1 - cos theta) / theta^2,
// B = (theta - sin theta) / theta^3: the translation of exp6([u; omega]).
template <class Scalar>
Vec3<Scalar> exp_translation(const Vec3<Scalar>& omega, const Vec3<Scalar>& u) {
  const Scalar t2 = dot(omega, omega);
  const Scalar A = guarded(
      t2, 1e-6, [](const Scalar& t) { return one_minus_cos(t) / (t * t); },
      [](const Scalar& x) { return Scalar(0.5) - x / Scalar(24.0) + x * x / Scalar(720.0); });
  const Scalar B = guarded(
      t2, 1e-6, [](const Scalar& t) { return (t - T<Scalar>::sin(t)) / (t * t * t); },
      [](const Scalar& x) {
        return Scalar(1.0 / 6.0) - x / Scalar(120.0) + x * x / Scalar(5040.0);
      });
  const Vec3<Scalar> wu = cross(omega, u);
  return u + A * wu + B * cross(omega, wu);
}

// V(omega)^-1 p = p - 1/2 omega x p + C omega x (omega x p),
// C = (1 - theta sin theta / (2 (1 - cos theta))) / theta^2.
template <class Scalar>
Vec3<Scalar> log_translation(const Vec3<Scalar>& omega, const Vec3<Scalar>& p) {
  const Scalar t2 = dot(omega, omega);
  const Scalar C = guarded(
      t2, 1e-6,
      [](const Scalar& t) {
        // theta sin(theta) / (2 (1 - cos theta)) = (theta / 2) cot(theta / 2)
        const Scalar half = Scalar(0.5) * t;
        return (Scalar(1.0) - half * T<Scalar>::cos(half) / T<Scalar>::sin(half)) / (t * t);
      },
      [](const Scalar& x) {
        return Scalar(1.0 / 12.0) + x / Scalar(720.0) + x * x / Scalar(30240.0);
      });
  const Vec3<Scalar> wp = cross(omega, p);
  return p - Scalar(0.5) * wp + C * cross(omega, wp);
}

// SE(2): the translation of exp([u; omega]) in the plane, [a -b; b a] u with
// a = sin(omega) / omega, b = (1 - cos(omega)) / omega; and its inverse.
template <class Scalar>
void se2_coefficients(const Scalar& omega, Scalar& a, Scalar& b) {
  const Scalar t2 = omega * omega;
  a = guarded(
      t2, 1e-6, [](const Scalar& t) { return T<Scalar>::sin(t) / t; },
      [](const Scalar& x) { return Scalar(1.0) - x / Scalar(6.0) + x * x / Scalar(120.0); });
  // b / omega is even in omega: b = omega (1/2 - omega^2 / 24 + ...)
  b = omega *
      guarded(
          t2, 1e-6, [](const Scalar& t) { return one_minus_cos(t) / (t * t); },
          [](const Scalar& x) { return Scalar(0.5) - x / Scalar(24.0) + x * x / Scalar(720.0); });
}

}  // namespace lie

}  // namespace casadyn

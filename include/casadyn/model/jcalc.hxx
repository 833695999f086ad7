// Layer 3: the joint transform X_J(q) of each joint kind (RBDA table 4.1); with
// model/joint.cpp (nq, nv, S) the only place that dispatches on the joint kind. S is constant
// in the child frame for every kind here, so the bias c_J = 0 and the algorithms have a single
// code path.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "casadyn/model/joint.hpp"
#include "casadyn/spatial/scalar.hpp"
#include "casadyn/spatial/spatial.hpp"

namespace casadyn {

namespace detail {

// Rotation by angle (c = cos, s = sin) about a unit axis: c E + s [a]x + (1 - c) a a^T.
// Axis-aligned axes are written out so that their structural zeros and ones stay exact.
template <class Scalar>
Mat3<Scalar> rotation_about(const Vec3<double>& a, const Scalar& c, const Scalar& s) {
  Mat3<Scalar> R;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(a[k]) == 1.0) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      const Scalar ss = a[k] > 0 ? s : Scalar(-1.0) * s;
      R(k, k) = Scalar(1.0);
      R(i, i) = c, R(j, j) = c;
      R(i, j) = Scalar(-1.0) * ss, R(j, i) = ss;
      return R;
    }
  }
  const Scalar t = Scalar(1.0) - c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = t * Scalar(a[i] * a[j]);
  for (int i = 0; i < 3; ++i) R(i, i) = R(i, i) + c;
  const Mat3<Scalar> K = Mat3<Scalar>::skew(Vec3<Scalar>::cast(a));
  return R + s * K;
}

// The rotation of quaternion (x, y, z, w), used as given (no normalisation).
template <class Scalar>
Mat3<Scalar> rotation_of_quaternion(const Scalar& x, const Scalar& y, const Scalar& z,
                                    const Scalar& w) {
  const Scalar two(2.0), one(1.0);
  Mat3<Scalar> R;
  R(0, 0) = one - two * (y * y + z * z), R(0, 1) = two * (x * y - z * w), R(0, 2) = two * (x * z + y * w);
  R(1, 0) = two * (x * y + z * w), R(1, 1) = one - two * (x * x + z * z), R(1, 2) = two * (y * z - x * w);
  R(2, 0) = two * (x * z - y * w), R(2, 1) = two * (y * z + x * w), R(2, 2) = one - two * (x * x + y * y);
  return R;
}

}  // namespace detail

// X_J: the child frame in the joint frame at joint position q.
template <class Scalar>
Transform<Scalar> jcalc(const JointModel& joint, const std::vector<Scalar>& q) {
  const Scalar* qj = q.data() + joint.idx_q;
  Transform<Scalar> X;
  switch (joint.kind) {
    case JointKind::revolute:
      X.R = detail::rotation_about(joint.axis, ScalarTraits<Scalar>::cos(qj[0]),
                                   ScalarTraits<Scalar>::sin(qj[0]));
      break;
    case JointKind::prismatic:
      X.p = qj[0] * Vec3<Scalar>::cast(joint.axis);
      break;
    case JointKind::floating:
      X.p = {qj[0], qj[1], qj[2]};
      X.R = detail::rotation_of_quaternion(qj[3], qj[4], qj[5], qj[6]);
      break;
    case JointKind::planar:
      X.p = qj[0] * Vec3<Scalar>::cast(joint.e1) + qj[1] * Vec3<Scalar>::cast(joint.e2);
      X.R = detail::rotation_about(joint.axis, ScalarTraits<Scalar>::cos(qj[2]),
                                   ScalarTraits<Scalar>::sin(qj[2]));
      break;
  }
  return X;
}

// d integrate(q, dv) / d dv at dv = 0 for one joint: its nq x nv block, column-major into
// `block` (docs/design.md "Configuration space"): the identity for additive joints; for a
// floating joint dp/dv_lin = R(quat) and dquat/domega = 1/2 (w E + [xyz]x; -xyz^T) (quat (x) [omega/2; 1]
// to first order); for a planar joint d[x y]/d[vx vy] = R2(theta).
template <class Scalar>
void tangent_map(const JointModel& joint, const std::vector<Scalar>& q, Scalar* block) {
  const int nq = joint.nq;
  for (int k = 0; k < joint.nq * joint.nv; ++k) block[k] = Scalar(0.0);
  auto at = [&](int r, int c) -> Scalar& { return block[c * nq + r]; };
  const Scalar* qj = q.data() + joint.idx_q;
  switch (joint.kind) {
    case JointKind::revolute:
    case JointKind::prismatic:
      at(0, 0) = Scalar(1.0);
      break;
    case JointKind::floating: {
      const Mat3<Scalar> R = detail::rotation_of_quaternion(qj[3], qj[4], qj[5], qj[6]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) at(r, c) = R(r, c);
      const Scalar half(0.5), x = qj[3], y = qj[4], z = qj[5], w = qj[6];
      const Scalar xyz[3] = {x, y, z};
      for (int c = 0; c < 3; ++c) {
        // d xyz / d omega_c = 1/2 (w e_c + xyz x e_c); d w / d omega_c = -1/2 xyz_c
        at(3 + c, 3 + c) = half * w;
        at(6, 3 + c) = Scalar(-1.0) * half * xyz[c];
      }
      at(3, 4) = Scalar(-1.0) * half * z, at(3, 5) = half * y;  // xyz x e_y, xyz x e_z: x rows
      at(4, 3) = half * z, at(4, 5) = Scalar(-1.0) * half * x;
      at(5, 3) = Scalar(-1.0) * half * y, at(5, 4) = half * x;
      break;
    }
    case JointKind::planar: {
      const Scalar c = ScalarTraits<Scalar>::cos(qj[2]), s = ScalarTraits<Scalar>::sin(qj[2]);
      at(0, 0) = c, at(0, 1) = Scalar(-1.0) * s, at(1, 0) = s, at(1, 1) = c, at(2, 2) = Scalar(1.0);
      break;
    }
  }
}

// S qd: the joint's velocity (or S qdd, its acceleration) in the child frame.
template <class Scalar>
Motion<Scalar> joint_motion(const JointModel& joint, const std::array<Motion<Scalar>, 6>& S,
                            const Scalar* x) {
  Motion<Scalar> m = x[0] * S[0];
  for (int k = 1; k < joint.nv; ++k) m += x[k] * S[k];
  return m;
}

}  // namespace casadyn

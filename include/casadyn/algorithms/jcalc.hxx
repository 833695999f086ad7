// Joint dispatch, in one place: the joint transform X_J(q) of each joint kind (RBDA table 4.1).
// The motion subspace S is constant in the child frame for every kind here (Data::S), so the
// bias c_J = 0 and the algorithms have a single code path.
#pragma once

#include <stdexcept>
#include <string>

#include "casadyn/algorithms/data.hpp"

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

inline void check_size(const char* what, std::size_t size, int expected) {
  if (size != static_cast<std::size_t>(expected))
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(size) +
                                " entries, expected " + std::to_string(expected));
}

}  // namespace detail

// X_J: the child frame in the joint frame at joint position q.
template <class Scalar>
Transform<Scalar> jcalc(const JointModel& joint, const Vector<Scalar>& q) {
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

// S qd: the joint's velocity (or S qdd, its acceleration) in the child frame.
template <class Scalar>
Motion<Scalar> joint_motion(const JointModel& joint, const std::array<Motion<Scalar>, 6>& S,
                            const Scalar* x) {
  Motion<Scalar> m = x[0] * S[0];
  for (int k = 1; k < joint.nv; ++k) m += x[k] * S[k];
  return m;
}

}  // namespace casadyn

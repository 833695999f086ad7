// Layer 3: the joint transform X_J(q) of each joint kind (RBDA table 4.1); with
// model/joint.cpp (nq, nv, S) the only place that dispatches on the joint kind. S is constant
// in the child frame for every kind here, so the bias c_J = 0 and the algorithms have a single
// code path.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "casadyn/model/joint.hpp"
#include "casadyn/spatial/lie.hpp"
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
  R(0, 0) = one - two * (y * y + z * z), R(0, 1) = two * (x * y - z * w),
       R(0, 2) = two * (x * z + y * w);
  R(1, 0) = two * (x * y + z * w), R(1, 1) = one - two * (x * x + z * z),
       R(1, 2) = two * (y * z - x * w);
  R(2, 0) = two * (x * z - y * w), R(2, 1) = two * (y * z + x * w),
       R(2, 2) = one - two * (x * x + y * y);
  return R;
}

// The translation of X_J = T(anchor) R T(-anchor): anchor - R anchor (zero where the anchor is).
template <class Scalar>
Vec3<Scalar> anchor_offset(const Vec3<double>& anchor, const Mat3<Scalar>& R) {
  if (anchor[0] == 0.0 && anchor[1] == 0.0 && anchor[2] == 0.0) return {};
  const Vec3<Scalar> a = Vec3<Scalar>::cast(anchor);
  return a - R * a;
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
      X.p = detail::anchor_offset(joint.anchor, X.R);
      break;
    case JointKind::prismatic:
      X.p = qj[0] * Vec3<Scalar>::cast(joint.axis);
      break;
    case JointKind::floating:
      X.p = {qj[0], qj[1], qj[2]};
      X.R = detail::rotation_of_quaternion(qj[3], qj[4], qj[5], qj[6]);
      break;
    case JointKind::spherical:
      X.R = detail::rotation_of_quaternion(qj[1], qj[2], qj[3], qj[0]);
      X.p = detail::anchor_offset(joint.anchor, X.R);
      break;
    case JointKind::translation:
      X.p = {qj[0], qj[1], qj[2]};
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
// `block` (docs/conventions.md): the identity for additive joints; for a
// floating joint dp/dv_lin = R(quat) and dquat/domega = 1/2 (w E + [xyz]x; -xyz^T) (quat (x)
// [omega/2; 1] to first order); for a planar joint d[x y]/d[vx vy] = R2(theta).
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
    case JointKind::translation:
      for (int k = 0; k < 3; ++k) at(k, k) = Scalar(1.0);
      break;
    case JointKind::spherical: {  // the floating joint's quaternion block, w first
      const Scalar half(0.5), w = qj[0], x = qj[1], y = qj[2], z = qj[3];
      const Scalar xyz[3] = {x, y, z};
      for (int c = 0; c < 3; ++c) {
        at(1 + c, c) = half * w;
        at(0, c) = Scalar(-1.0) * half * xyz[c];
      }
      at(1, 1) = Scalar(-1.0) * half * z, at(1, 2) = half * y;
      at(2, 0) = half * z, at(2, 2) = Scalar(-1.0) * half * x;
      at(3, 0) = Scalar(-1.0) * half * y, at(3, 1) = half * x;
      break;
    }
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

// q_out = q (+) dv for one joint (its slices of q, dv and q_out): additive for revolute and
// prismatic joints, M exp6(dv) for a floating joint (dv = [v; omega] in the child frame, the
// quaternion product q exp3(omega) used as given), exp of se(2) for a planar one.
template <class Scalar>
void joint_integrate(const JointModel& joint, const std::vector<Scalar>& q,
                     const std::vector<Scalar>& dv, std::vector<Scalar>& q_out) {
  const Scalar* qj = q.data() + joint.idx_q;
  const Scalar* d = dv.data() + joint.idx_v;
  Scalar* out = q_out.data() + joint.idx_q;
  switch (joint.kind) {
    case JointKind::revolute:
    case JointKind::prismatic:
      out[0] = qj[0] + d[0];
      break;
    case JointKind::translation:
      for (int k = 0; k < 3; ++k) out[k] = qj[k] + d[k];
      break;
    case JointKind::spherical: {  // quat exp3(omega), as MuJoCo's mju_quatIntegrate
      const Quaternion<Scalar> quat{{qj[1], qj[2], qj[3]}, qj[0]};
      const Quaternion<Scalar> next = quat * lie::exp3(Vec3<Scalar>{d[0], d[1], d[2]});
      out[0] = next.w;
      for (int k = 0; k < 3; ++k) out[1 + k] = next.xyz[k];
      break;
    }
    case JointKind::floating: {
      const Quaternion<Scalar> quat{{qj[3], qj[4], qj[5]}, qj[6]};
      const Vec3<Scalar> omega{d[3], d[4], d[5]};
      const Mat3<Scalar> R = detail::rotation_of_quaternion(qj[3], qj[4], qj[5], qj[6]);
      const Vec3<Scalar> p = Vec3<Scalar>{qj[0], qj[1], qj[2]} +
                             R * lie::exp_translation(omega, Vec3<Scalar>{d[0], d[1], d[2]});
      const Quaternion<Scalar> next = quat * lie::exp3(omega);
      for (int k = 0; k < 3; ++k) out[k] = p[k], out[3 + k] = next.xyz[k];
      out[6] = next.w;
      break;
    }
    case JointKind::planar: {
      Scalar a, b;
      lie::se2_coefficients(d[2], a, b);
      const Scalar tx = a * d[0] - b * d[1], ty = b * d[0] + a * d[1];  // in the child frame
      const Scalar c = ScalarTraits<Scalar>::cos(qj[2]), s = ScalarTraits<Scalar>::sin(qj[2]);
      out[0] = qj[0] + c * tx - s * ty;
      out[1] = qj[1] + s * tx + c * ty;
      out[2] = qj[2] + d[2];
      break;
    }
  }
}

// dv = q1 (-) q0 for one joint, the inverse of joint_integrate: log6(M0^-1 M1) for a floating
// joint (rotation of the shorter way, |omega| <= pi), the angle difference unwrapped for
// revolute and planar joints (so that q0 (+) (q1 (-) q0) = q1 exactly).
template <class Scalar>
void joint_difference(const JointModel& joint, const std::vector<Scalar>& q0,
                      const std::vector<Scalar>& q1, std::vector<Scalar>& dv) {
  const Scalar* a = q0.data() + joint.idx_q;
  const Scalar* b = q1.data() + joint.idx_q;
  Scalar* out = dv.data() + joint.idx_v;
  switch (joint.kind) {
    case JointKind::revolute:
    case JointKind::prismatic:
      out[0] = b[0] - a[0];
      break;
    case JointKind::translation:
      for (int k = 0; k < 3; ++k) out[k] = b[k] - a[k];
      break;
    case JointKind::spherical: {
      const Quaternion<Scalar> quat0{{a[1], a[2], a[3]}, a[0]}, quat1{{b[1], b[2], b[3]}, b[0]};
      const Vec3<Scalar> omega = lie::log3(quat0.conjugate() * quat1);
      for (int k = 0; k < 3; ++k) out[k] = omega[k];
      break;
    }
    case JointKind::floating: {
      const Quaternion<Scalar> quat0{{a[3], a[4], a[5]}, a[6]}, quat1{{b[3], b[4], b[5]}, b[6]};
      const Vec3<Scalar> omega = lie::log3(quat0.conjugate() * quat1);
      const Mat3<Scalar> R0 = detail::rotation_of_quaternion(a[3], a[4], a[5], a[6]);
      const Vec3<Scalar> p =
          R0.transpose_times(Vec3<Scalar>{b[0] - a[0], b[1] - a[1], b[2] - a[2]});
      const Vec3<Scalar> u = lie::log_translation(omega, p);
      for (int k = 0; k < 3; ++k) out[k] = u[k], out[3 + k] = omega[k];
      break;
    }
    case JointKind::planar: {
      const Scalar omega = b[2] - a[2];
      const Scalar c = ScalarTraits<Scalar>::cos(a[2]), s = ScalarTraits<Scalar>::sin(a[2]);
      const Scalar px = c * (b[0] - a[0]) + s * (b[1] - a[1]);  // in the frame at q0
      const Scalar py = c * (b[1] - a[1]) - s * (b[0] - a[0]);
      Scalar ca, cb;
      lie::se2_coefficients(omega, ca, cb);
      const Scalar det = ca * ca + cb * cb;  // [a -b; b a]^-1 = [a b; -b a] / (a^2 + b^2)
      out[0] = (ca * px + cb * py) / det;
      out[1] = (ca * py - cb * px) / det;
      out[2] = omega;
      break;
    }
  }
}

// The tangent variation of a raw variation dq of q along the manifold, for one joint: the
// nv x nq block P with dv = P dq (column-major into `block`), the left inverse of
// tangent_map: R^T for a floating joint's position, 2 vec(conj(quat) dquat) = 4 Q^T dquat
// for its unit quaternion (Q its 4 x 3 block of tangent_map) and a spherical joint's,
// R2(theta)^T for a planar
// joint's [x, y]: tangent_map's block transposed, the quaternion's scaled by 4.
template <class Scalar>
void tangent_map_inverse(const JointModel& joint, const std::vector<Scalar>& q, Scalar* block) {
  Scalar Q[7 * 6];
  tangent_map(joint, q, Q);
  const int nq = joint.nq, nv = joint.nv;
  for (int r = 0; r < nv; ++r)
    for (int c = 0; c < nq; ++c) {
      const bool quaternion =
          (joint.kind == JointKind::floating && c >= 3) || joint.kind == JointKind::spherical;
      block[c * nv + r] = quaternion ? Scalar(4.0) * Q[r * nq + c] : Q[r * nq + c];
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

// Every joint kind's pieces agree with each other (model/jcalc.hxx, model/joint.cpp): the motion
// subspace S is the child frame's velocity when q moves along dv = e_k (central differences of
// X_J(q (+) h e_k)), tangent_map is d integrate / d dv, difference inverts integrate, and
// tangent_map_inverse is tangent_map's left inverse. Revolute and spherical joints with an
// anchor away from the child frame's origin (MJCF's joint pos) included.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "casadyn/model/jcalc.hxx"
#include "casadyn/model/joint.hpp"

namespace casadyn {
namespace {

struct Case {
  const char* name;
  JointModel joint;
};

std::vector<Case> cases() {
  const Vec3<double> axis{0.48, -0.6, 0.64}, anchor{0.3, -0.2, 0.5};
  return {{"revolute", make_joint(JointKind::revolute, axis, {0, 0, 0}, 0, 0)},
          {"revolute_anchor", make_joint(JointKind::revolute, axis, anchor, 0, 0)},
          {"prismatic", make_joint(JointKind::prismatic, axis, anchor, 0, 0)},
          {"spherical", make_joint(JointKind::spherical, axis, {0, 0, 0}, 0, 0)},
          {"spherical_anchor", make_joint(JointKind::spherical, axis, anchor, 0, 0)},
          {"translation", make_joint(JointKind::translation, axis, {0, 0, 0}, 0, 0)},
          {"floating", make_joint(JointKind::floating, axis, {0, 0, 0}, 0, 0)},
          {"planar", make_joint(JointKind::planar, axis, {0, 0, 0}, 0, 0)}};
}

// A generic q: unit quaternions where the joint has one.
std::vector<double> random_q(const JointModel& j, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> q(std::size_t(j.nq));
  for (double& x : q) x = u(rng);
  const int quat = j.kind == JointKind::spherical ? 0 : j.kind == JointKind::floating ? 3 : -1;
  if (quat >= 0) {
    double n = 0;
    for (int k = 0; k < 4; ++k) n += q[std::size_t(quat + k)] * q[std::size_t(quat + k)];
    for (int k = 0; k < 4; ++k) q[std::size_t(quat + k)] /= std::sqrt(n);
  }
  return q;
}

std::vector<double> step(const JointModel& j, const std::vector<double>& q, int k, double h) {
  std::vector<double> dv(std::size_t(j.nv), 0.0), out(q.size());
  dv[std::size_t(k)] = h;
  joint_integrate(j, q, dv, out);
  return out;
}

TEST(Joints, MotionSubspaceIsTheChildVelocity) {
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (const Case& c : cases()) {
    const JointModel& j = c.joint;
    const std::vector<double> q = random_q(j, rng);
    const Transform<double> X = jcalc(j, q);
    for (int k = 0; k < j.nv; ++k) {
      const Transform<double> Xp = jcalc(j, step(j, q, k, h)), Xm = jcalc(j, step(j, q, k, -h));
      // child-frame velocity: omega = vee(R^T dR), v = R^T dp
      Mat3<double> dR;
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) dR(r, s) = (Xp.R(r, s) - Xm.R(r, s)) / (2 * h);
      const Vec3<double> dp = (1.0 / (2 * h)) * (Xp.p - Xm.p);
      Mat3<double> W;  // R^T dR
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) {
          double x = 0;
          for (int t = 0; t < 3; ++t) x += X.R(t, r) * dR(t, s);
          W(r, s) = x;
        }
      const Vec3<double> omega{W(2, 1), W(0, 2), W(1, 0)};
      const Vec3<double> v = X.R.transpose_times(dp);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(omega[r], j.S[k].ang[r], 1e-7) << c.name << " dof " << k << " ang " << r;
        EXPECT_NEAR(v[r], j.S[k].lin[r], 1e-7) << c.name << " dof " << k << " lin " << r;
      }
    }
  }
}

TEST(Joints, TangentMapIsTheDerivativeOfIntegrate) {
  std::mt19937 rng(5);
  const double h = 1e-6;
  for (const Case& c : cases()) {
    const JointModel& j = c.joint;
    const std::vector<double> q = random_q(j, rng);
    std::vector<double> T(std::size_t(j.nq * j.nv)), P(std::size_t(j.nq * j.nv));
    tangent_map(j, q, T.data());
    tangent_map_inverse(j, q, P.data());
    for (int k = 0; k < j.nv; ++k) {
      const std::vector<double> qp = step(j, q, k, h), qm = step(j, q, k, -h);
      for (int r = 0; r < j.nq; ++r)
        EXPECT_NEAR((qp[std::size_t(r)] - qm[std::size_t(r)]) / (2 * h),
                    T[std::size_t(k * j.nq + r)], 1e-7)
            << c.name << " row " << r << " col " << k;
    }
    for (int r = 0; r < j.nv; ++r)  // P T = identity
      for (int s = 0; s < j.nv; ++s) {
        double x = 0;
        for (int t = 0; t < j.nq; ++t)
          x += P[std::size_t(t * j.nv + r)] * T[std::size_t(s * j.nq + t)];
        EXPECT_NEAR(x, r == s ? 1.0 : 0.0, 1e-12) << c.name << " (" << r << ", " << s << ")";
      }
  }
}

TEST(Joints, DifferenceInvertsIntegrate) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Case& c : cases()) {
    const JointModel& j = c.joint;
    const std::vector<double> q = random_q(j, rng);
    std::vector<double> dv(std::size_t(j.nv)), q1(q.size()), back(dv.size());
    for (double& x : dv) x = u(rng);
    joint_integrate(j, q, dv, q1);
    joint_difference(j, q, q1, back);
    for (int k = 0; k < j.nv; ++k)
      EXPECT_NEAR(back[std::size_t(k)], dv[std::size_t(k)], 1e-12) << c.name << " dof " << k;
  }
}

}  // namespace
}  // namespace casadyn

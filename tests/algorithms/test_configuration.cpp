// integrate and difference (algorithms/configuration.hxx): inverse of each other on random
// samples, including rotations near pi and near the identity, and finite at the identity.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace casadyn {
namespace {

using test::max_diff;

Model mixed_floating() {
  ModelOptions options;
  options.floating_base = true;  // floating, planar, revolute, continuous and prismatic joints
  return Model::from_file(test::source_path("tests/models/mixed_joints.urdf"), options);
}

// q1 == q2 as configurations: each floating joint's quaternion up to its sign.
double configuration_distance(const Model& model, const std::vector<double>& q1,
                              const std::vector<double>& q2) {
  double worst = 0;
  for (const Body& b : model.bodies) {
    const JointModel& j = b.joint;
    double same = 0, flipped = 0;
    for (int k = 0; k < j.nq; ++k) {
      const double x = q1[std::size_t(j.idx_q + k)], y = q2[std::size_t(j.idx_q + k)];
      same = std::max(same, std::abs(x - y));
      flipped = std::max(flipped, std::abs(k >= 3 ? x + y : x - y));
    }
    worst = std::max(worst, j.kind == JointKind::floating ? std::min(same, flipped) : same);
  }
  return worst;
}

// dv with the floating joint's rotation of angle `angle` (the rest random in [-1, 1]).
std::vector<double> with_rotation(const Model& model, std::vector<double> dv, double angle) {
  for (const Body& b : model.bodies)
    if (b.joint.kind == JointKind::floating) {
      double* w = dv.data() + b.joint.idx_v + 3;
      const double n = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      for (int k = 0; k < 3; ++k) w[k] *= angle / n;
    }
  return dv;
}

TEST(Configuration, IntegrateOfDifferenceIsTheTarget) {
  const Model model = mixed_floating();
  test::Sampler sampler(model, 31);
  Data<double> data(model);
  for (int i = 0; i < 50; ++i) {
    const std::vector<double> q0 = sampler.q(), q1 = sampler.q();
    const std::vector<double> dv = difference(model, data, q0, q1);
    EXPECT_LT(configuration_distance(model, integrate(model, data, q0, dv), q1), 1e-12);
  }
}

TEST(Configuration, DifferenceOfIntegrateIsTheStep) {
  const Model model = mixed_floating();
  test::Sampler sampler(model, 32);
  Data<double> data(model);
  for (double angle : {0.0, 1e-12, 1e-7, 1e-3, 0.5, 2.0, M_PI - 1e-3, M_PI - 1e-7}) {
    for (int i = 0; i < 10; ++i) {
      const std::vector<double> q = sampler.q(), dv = with_rotation(model, sampler.v(), angle);
      const std::vector<double> q1 = integrate(model, data, q, dv);
      const std::vector<double> back = difference(model, data, q, q1);
      // near pi the rotation's axis is known to about eps / (pi - angle)
      const double tol = angle > 3 ? 1e-12 / (M_PI - angle) : 1e-12;
      EXPECT_LT(max_diff(back, dv), tol) << "rotation angle " << angle;
    }
  }
}

TEST(Configuration, IdentityIsExactAndFinite) {
  const Model model = mixed_floating();
  test::Sampler sampler(model, 33);
  Data<double> data(model);
  const std::vector<double> q = sampler.q(), zero(std::size_t(model.nv), 0.0);
  const std::vector<double> dv = difference(model, data, q, q);
  for (double x : dv) EXPECT_TRUE(std::isfinite(x));
  EXPECT_LT(test::max_abs(dv), 1e-15);
  EXPECT_LT(max_diff(integrate(model, data, q, zero), q), 1e-15);
}

TEST(Configuration, AdditiveJointsAddAndSubtract) {
  const Model model = Model::from_file(test::source_path("models/paper/ur5_mod.urdf"));
  test::Sampler sampler(model, 34);
  Data<double> data(model);
  const std::vector<double> q = sampler.q(), dv = sampler.v(3.0), q1 = sampler.q();
  const std::vector<double> next = integrate(model, data, q, dv);
  for (std::size_t k = 0; k < std::size_t(model.nv); ++k) EXPECT_EQ(next[k], q[k] + dv[k]);
  const std::vector<double> d = difference(model, data, q, q1);
  for (std::size_t k = 0; k < std::size_t(model.nv); ++k) EXPECT_EQ(d[k], q1[k] - q[k]);
}

TEST(Configuration, SizesAreChecked) {
  const Model model = mixed_floating();
  Data<double> data(model);
  const std::vector<double> q(std::size_t(model.nq)), v(std::size_t(model.nv));
  EXPECT_THROW(integrate(model, data, std::vector<double>(3), v), std::invalid_argument);
  EXPECT_THROW(difference(model, data, q, std::vector<double>(2)), std::invalid_argument);
}

}  // namespace
}  // namespace casadyn

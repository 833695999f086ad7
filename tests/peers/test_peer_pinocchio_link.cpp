// Link proof: CasADi and Pinocchio's C++ library (libpinocchio wheel) in one process.
// This executable links casadi::casadi and pinocchio only, never casadyn_core: Pinocchio's
// urdfdom brings tinyxml2 v11, casadyn_core Debian's tinyxml2 v9 (same symbol names).
#include <casadi/casadi.hpp>
#include <gtest/gtest.h>

#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <cmath>
#include <string>

namespace {
const std::string kUr5 = std::string(CASADYN_ROBOT_DATA) + "/ur_description/urdf/ur5_robot.urdf";
}

TEST(PeerPinocchioLink, Ur5RneaAndCasadiInOneProcess) {
  pinocchio::Model model;
  pinocchio::urdf::buildModel(kUr5, model);
  ASSERT_EQ(model.nq, 6);
  ASSERT_EQ(model.nv, 6);
  pinocchio::Data data(model);

  Eigen::VectorXd q(6), v(6), a(6);
  q << 0.1, -0.5, 0.8, -1.2, 0.3, 0.9;
  v << 0.2, 0.1, -0.3, 0.4, -0.1, 0.5;
  a << 0.0, 0.3, -0.2, 0.1, 0.2, -0.4;
  const Eigen::VectorXd tau = pinocchio::rnea(model, data, q, v, a);
  ASSERT_EQ(tau.size(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isfinite(tau[i]));
  // Gravity acts on the shoulder lift joint: nonzero torque there.
  EXPECT_GT(std::abs(tau[1]), 1.0);

  // A CasADi function in the same process, evaluated on Pinocchio's output.
  casadi::SX x = casadi::SX::sym("x", 6);
  casadi::Function norm2("norm2", {x}, {dot(x, x)});
  std::vector<double> tv(tau.data(), tau.data() + 6);
  const double n2 = static_cast<double>(norm2(std::vector<casadi::DM>{casadi::DM(tv)})[0]);
  EXPECT_NEAR(n2, tau.squaredNorm(), 1e-9 * (1 + tau.squaredNorm()));
}

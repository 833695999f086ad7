// Link proof: CasADi and Pinocchio's C++ library (libpinocchio wheel) in one process, each
// giving a known value. This executable links casadi::casadi and pinocchio only, never
// casadyn_core: Pinocchio's urdfdom brings tinyxml2 v11, casadyn_core Debian's tinyxml2 v9
// (same symbol names). The cross-checks against casadyn are tests/peers/test_pinocchio_*.py.
#include <casadi/casadi.hpp>
#include <gtest/gtest.h>

#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "pendulum.hpp"

namespace {

using casadyn::test::Pendulum;

const std::string kUr5 = std::string(CASADYN_ROBOT_DATA) + "/ur_description/urdf/ur5_robot.urdf";

// Pinocchio's RNEA on the pendulum (read from a URDF string by urdfdom) is the closed form,
// and so is the closed form written as a CasADi function and evaluated in the same process.
TEST(PeerPinocchioLink, PendulumRneaEqualsTheClosedFormAndCasadisValue) {
  pinocchio::Model model;
  pinocchio::urdf::buildModelFromXML(Pendulum::urdf(), model);
  ASSERT_EQ(model.nq, 1);
  ASSERT_EQ(model.nv, 1);
  pinocchio::Data data(model);

  const casadi::SX q = casadi::SX::sym("q"), a = casadi::SX::sym("a");
  const casadi::Function closed_form(
      "tau", {q, a},
      {(Pendulum::Iyy + Pendulum::m * Pendulum::l * Pendulum::l) * a +
       Pendulum::m * Pendulum::g * Pendulum::l * sin(q)});
  for (const auto& s : casadyn::test::kPendulumStates) {
    Eigen::VectorXd qv(1), vv(1), av(1);
    qv << s.q;
    vv << s.v;
    av << s.a;
    const double tau = pinocchio::rnea(model, data, qv, vv, av)[0];
    EXPECT_NEAR(tau, Pendulum::tau(s.q, s.a), 1e-12) << "q = " << s.q;
    const double by_casadi = static_cast<double>(
        closed_form(std::vector<casadi::DM>{casadi::DM(s.q), casadi::DM(s.a)})[0]);
    EXPECT_NEAR(tau, by_casadi, 1e-12) << "q = " << s.q;
  }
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
  // At rest, none on the shoulder pan joint: its axis is vertical (z, no rotation from the
  // world), parallel to gravity.
  const Eigen::VectorXd tau_static =
      pinocchio::rnea(model, data, q, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  EXPECT_NEAR(tau_static[0], 0.0, 1e-12);
  EXPECT_GT(std::abs(tau_static[1]), 1.0);

  // A CasADi function in the same process, evaluated on Pinocchio's output.
  casadi::SX x = casadi::SX::sym("x", 6);
  casadi::Function norm2("norm2", {x}, {dot(x, x)});
  std::vector<double> tv(tau.data(), tau.data() + 6);
  const double n2 = static_cast<double>(norm2(std::vector<casadi::DM>{casadi::DM(tv)})[0]);
  EXPECT_NEAR(n2, tau.squaredNorm(), 1e-9 * (1 + tau.squaredNorm()));
}

}  // namespace

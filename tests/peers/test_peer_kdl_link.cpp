// Link proof: KDL and kdl_parser (Debian; Debian urdfdom on Debian tinyxml2, as casadyn_core)
// in one executable with casadyn_core. The cross-check against casadyn's numbers is in
// test_kdl_crosscheck.cpp.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <cmath>
#include <string>

#include "casadyn/urdf/urdf.hpp"

namespace {
const std::string kUr5 = std::string(CASADYN_ROBOT_DATA) + "/ur_description/urdf/ur5_robot.urdf";
}

TEST(PeerKdlLink, Ur5ChainIdSolverRne) {
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(kUr5, tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain("base_link", "tool0", chain));
  ASSERT_EQ(chain.getNrOfJoints(), 6u);

  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(6), v(6), a(6), tau(6);
  const double qs[6] = {0.1, -0.5, 0.8, -1.2, 0.3, 0.9};
  for (int i = 0; i < 6; ++i) {
    q(i) = qs[i];
    v(i) = 0.1 * i;
    a(i) = -0.05 * i;
  }
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  ASSERT_GE(solver.CartToJnt(q, v, a, f_ext, tau), 0);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isfinite(tau(i)));
  EXPECT_GT(std::abs(tau(1)), 1.0);  // gravity on the shoulder lift joint
}

TEST(PeerKdlLink, CasadynCoreInSameProcess) {
  // casadyn_core's reader (tinyxml2 v9) in the same process as kdl_parser (urdfdom on v9).
  const casadyn::urdf::Robot robot = casadyn::urdf::read_file(kUr5);
  EXPECT_EQ(robot.name, "ur5");
}

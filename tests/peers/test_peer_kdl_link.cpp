// Link proof: KDL and kdl_parser (Debian; Debian urdfdom on Debian tinyxml2, as casadyn_core)
// in one executable with casadyn_core, both giving the same, known values. The cross-check
// on every robot and function is test_kdl_crosscheck.cpp.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/urdf/urdf.hpp"
#include "pendulum.hpp"

namespace {

using casadyn::test::Pendulum;

const std::string kUr5 = std::string(CASADYN_ROBOT_DATA) + "/ur_description/urdf/ur5_robot.urdf";

// KDL's RNE on the pendulum (kdl_parser on a URDF string) and casadyn's RNEA on the same
// string, in one process, are the closed form.
TEST(PeerKdlLink, PendulumIdSolverAndCasadynEqualTheClosedForm) {
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromString(Pendulum::urdf(), tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain("base", "bob", chain));
  ASSERT_EQ(chain.getNrOfJoints(), 1u);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -Pendulum::g));

  const casadyn::Model model =
      casadyn::Model::from_urdf(casadyn::urdf::read_string(Pendulum::urdf()));
  ASSERT_EQ(model.nv, 1);
  casadyn::Data<double> data(model);
  for (const auto& s : casadyn::test::kPendulumStates) {
    KDL::JntArray q(1), v(1), a(1), tau(1);
    q(0) = s.q, v(0) = s.v, a(0) = s.a;
    KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(solver.CartToJnt(q, v, a, f_ext, tau), 0);
    EXPECT_NEAR(tau(0), Pendulum::tau(s.q, s.a), 1e-12) << "q = " << s.q;
    const std::vector<double> cq{s.q}, cv{s.v}, ca{s.a};
    const std::vector<double>& ours = casadyn::rnea(model, data, cq, cv, ca);
    EXPECT_NEAR(ours.at(0), Pendulum::tau(s.q, s.a), 1e-12) << "q = " << s.q;
  }
}

// KDL's RNE on the UR5 equals casadyn's RNEA (joints matched by name) to the cross-check's
// 1e-9 (1 + max |KDL|).
TEST(PeerKdlLink, Ur5ChainIdSolverRneEqualsCasadyn) {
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
  EXPECT_GT(std::abs(tau(1)), 1.0);  // gravity on the shoulder lift joint

  const casadyn::Model model = casadyn::Model::from_file(kUr5);
  ASSERT_EQ(model.nv, 6);
  std::vector<double> cq(6), cv(6), ca(6);
  std::vector<int> v_of_kdl;  // KDL joint i -> casadyn v index
  for (const KDL::Segment& s : chain.segments) {
    if (s.getJoint().getType() == KDL::Joint::None) continue;
    const int body = model.body_of_joint(s.getJoint().getName());
    ASSERT_GE(body, 0) << s.getJoint().getName();
    v_of_kdl.push_back(model.bodies[body].joint.idx_v);
  }
  ASSERT_EQ(v_of_kdl.size(), 6u);
  for (int i = 0; i < 6; ++i)
    cq[v_of_kdl[i]] = q(i), cv[v_of_kdl[i]] = v(i), ca[v_of_kdl[i]] = a(i);
  casadyn::Data<double> data(model);
  const std::vector<double> ours = casadyn::rnea(model, data, cq, cv, ca);
  double scale = 0;
  for (int i = 0; i < 6; ++i) scale = std::max(scale, std::abs(tau(i)));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ours[v_of_kdl[i]], tau(i), 1e-9 * (1 + scale)) << i;
}

TEST(PeerKdlLink, CasadynCoreInSameProcess) {
  // casadyn_core's reader (tinyxml2 v9) in the same process as kdl_parser (urdfdom on v9).
  const casadyn::urdf::Robot robot = casadyn::urdf::read_file(kUr5);
  EXPECT_EQ(robot.name, "ur5");
}

}  // namespace

// casadyn-bench-kdl: times KDL's chain solvers (Debian orocos-kdl, kdl_parser) on one URDF
// and prints the results as JSON on stdout. Chains only: the tree must have all its moving
// joints on one root-to-leaf path (otherwise the output says "skipped"); no floating base
// (kdl_parser turns floating joints into fixed ones).
//
//   casadyn-bench-kdl URDF [--floating] [--samples N] [--repeats R] [--seed S]
//                     [--max-seconds T] [--functions LIST]
//
// inverse_dynamics: ChainIdSolver_RNE::CartToJnt (no external wrenches); mass_matrix,
// coriolis, gravity: ChainDynParam::JntToMass, JntToCoriolis, JntToGravity.
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "timing.hpp"

namespace {

namespace cb = casadyn::bench;

// Moving joints from the root to this element.
int moving_joints_above(KDL::SegmentMap::const_iterator e, const KDL::Tree& tree) {
  int n = 0;
  for (; e != tree.getRootSegment(); e = GetTreeElementParent(e->second))
    if (GetTreeElementSegment(e->second).getJoint().getType() != KDL::Joint::None) ++n;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  cb::WorkerArgs args;
  if (!cb::parse_worker_args(argc, argv, args, "casadyn-bench-kdl")) return 2;
  const std::string version = KDL_VERSION_STRING;
  if (args.floating) {
    cb::print_worker_json("kdl", version, {}, "no floating base in KDL");
    return 0;
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromFile(args.urdf, tree)) {
    std::fprintf(stderr, "casadyn-bench-kdl: kdl_parser cannot read %s\n", args.urdf.c_str());
    return 1;
  }
  // The leaf with the most moving joints above it; a chain when that is all of them.
  const KDL::SegmentMap& segments = tree.getSegments();
  std::string tip;
  int best = -1;
  for (auto e = segments.begin(); e != segments.end(); ++e) {
    if (!GetTreeElementChildren(e->second).empty()) continue;
    const int n = moving_joints_above(e, tree);
    if (n > best) best = n, tip = e->first;
  }
  if (best != static_cast<int>(tree.getNrOfJoints()) || best <= 0) {
    cb::print_worker_json("kdl", version, {}, "not a serial chain");
    return 0;
  }
  KDL::Chain chain;
  tree.getChain(tree.getRootSegment()->first, tip, chain);
  const unsigned nj = chain.getNrOfJoints();
  const KDL::Vector gravity(0, 0, -9.81);
  KDL::ChainIdSolver_RNE id(chain, gravity);
  KDL::ChainDynParam dyn(chain, gravity);

  const int n = args.options.samples;
  std::mt19937_64 rng(args.options.seed);
  // kdl_parser keeps no joint limits: angles are drawn in [-pi, pi] (timing does not depend on
  // the values).
  std::vector<KDL::JntArray> q(n, KDL::JntArray(nj)), v = q, a = q;
  for (int i = 0; i < n; ++i)
    for (unsigned k = 0; k < nj; ++k) {
      q[i](k) = cb::draw(rng, -M_PI, M_PI);
      v[i](k) = cb::draw(rng, -1, 1);
      a[i](k) = cb::draw(rng, -1, 1);
    }
  KDL::JntArray out(nj);
  KDL::JntSpaceInertiaMatrix M(nj);
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());

  std::vector<cb::Result> results;
  auto time = [&](const char* name, auto&& call) {
    if (args.wants(name)) results.push_back(cb::measure(name, "kdl", args.options, call));
  };
  time("inverse_dynamics", [&](int i) {
    id.CartToJnt(q[i], v[i], a[i], f_ext, out);
    return out(0);
  });
  time("mass_matrix", [&](int i) {
    dyn.JntToMass(q[i], M);
    return M(0, 0);
  });
  time("gravity", [&](int i) {
    dyn.JntToGravity(q[i], out);
    return out(0);
  });
  time("coriolis", [&](int i) {
    dyn.JntToCoriolis(q[i], v[i], out);
    return out(0);
  });
  cb::print_worker_json("kdl", version, results);
  return 0;
}

// casadyn (casadyn_core on double) against KDL 1.5 (Debian's orocos-kdl, kdl_parser 1.14).
//
// Serial robots go through a KDL::Chain (root -> tip): ChainIdSolver_RNE (tau, with f_ext),
// ChainFdSolver_RNE (forward dynamics), ChainDynParam (M, C v, g), ChainFkSolverPos_recursive
// (tip pose) and ChainJntToJacSolver (tip Jacobian: reference point at the tip, base axes =
// casadyn's `jacobian_<tip>`). Trees go through TreeIdSolver_RNE (tau with f_ext; M column by
// column as ID(q, 0, e_i) without gravity; C v; g) and TreeFkSolverPos_recursive (every link).
// Joints are mapped by name. Pass: |casadyn - KDL| <= 1e-9 (1 + max |KDL|) on every sample.
// Samples: the shared sampler (tests/support/sampler.hpp, seed 7), v in [-2, 2], a in [-3, 3],
// f_ext in [-5, 5], as the Python cross-checks.
//
// What KDL cannot represent, and what is compared instead:
// - floating base (KDL has none): talos, solo12 and anymal are compared with a fixed base;
// - planar and floating joints: kdl_parser turns them into fixed joints. mixed_joints is
//   compared with those joints held at q = 0 (identity quaternion), v = a = 0 in casadyn,
//   which is the same mechanism (the design (docs/design.md) and URDF-AND-TESTS.md: a fixed joint
//   is a moving one held at 0 with its rows and columns removed);
// - KDL drops the root link's inertia: irrelevant with a fixed base.
//
// Environment (tests/oracles/validate.py): CASADYN_KDL_SAMPLES (default 20), CASADYN_KDL_ALL_CHAINS
// (1: chains 1..60, else 1, 7, 30, 60), CASADYN_KDL_REPORT (a file: one JSON line per result
// is appended).
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/model/model.hpp"
#include "sampler.hpp"

namespace {

using Vec = std::vector<double>;
constexpr double kTol = 1e-9;

struct Case {
  std::string name, path;
  std::string tip;  // empty: compared as a tree
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string data_robot(const std::string& rel) {
  return std::string(CASADYN_ROBOT_DATA) + "/" + rel;
}
std::string source(const std::string& rel) { return std::string(CASADYN_SOURCE_DIR) + "/" + rel; }

int env_int(const char* name, int fallback) {
  const char* s = std::getenv(name);
  return s && *s ? std::atoi(s) : fallback;
}

std::vector<Case> cases() {
  std::vector<Case> out = {
      {"pantilt", source("models/paper/pantilt.urdf"), "tilt_link"},
      {"ur5_mod", source("models/paper/ur5_mod.urdf"), "tool0"},
      {"snake_robot", source("models/paper/snake_robot.urdf"), "link16"},
      {"ur5", data_robot("ur_description/urdf/ur5_robot.urdf"), "tool0"},
      {"double_pendulum", data_robot("double_pendulum_description/urdf/double_pendulum.urdf"),
       "link2"},
      {"panda", data_robot("panda_description/urdf/panda.urdf"), ""},
      {"talos", data_robot("talos_data/robots/talos_reduced.urdf"), ""},
      {"baxter", data_robot("baxter_description/urdf/baxter.urdf"), ""},
      {"solo12_fixed", data_robot("solo_description/robots/solo12.urdf"), ""},
      {"anymal_fixed", data_robot("anymal_b_simple_description/robots/anymal.urdf"), ""},
      {"mixed_joints", source("tests/models/mixed_joints.urdf"), ""},
  };
  std::vector<int> chains = {1, 7, 30, 60};
  if (env_int("CASADYN_KDL_ALL_CHAINS", 0) == 1) {
    chains.clear();
    for (int n = 1; n <= 60; ++n) chains.push_back(n);
  }
  for (int n : chains) {
    const std::string name = "chain_" + std::to_string(n) + "dof";
    out.push_back({name, std::string(CASADYN_BINARY_DIR) + "/models/chains/" + name + ".urdf",
                   "link" + std::to_string(n)});
    // the same chains as trees too: TreeIdSolver_RNE is a second KDL code path
    if (n == 7) out.push_back({name + "_as_tree", out.back().path, ""});
  }
  return out;
}

// The worst sample of one comparison.
struct Stat {
  std::string function;
  int n = 0;
  double max_abs = 0, max_rel = 0;
  void add(const Vec& ours, const Vec& theirs) {
    ASSERT_EQ(ours.size(), theirs.size()) << function;
    double err = 0, scale = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      const double e = std::abs(ours[i] - theirs[i]);
      err = std::isfinite(e) ? std::max(err, e) : INFINITY;
      scale = std::max(scale, std::abs(theirs[i]));
    }
    max_abs = std::max(max_abs, err);
    max_rel = std::max(max_rel, err / (1 + scale));
    ++n;
  }
};

class Report {
 public:
  Report(std::string robot) : robot_(std::move(robot)) {}
  Stat& operator[](const std::string& f) {
    for (Stat& s : stats_)
      if (s.function == f) return s;
    stats_.push_back(Stat{f});
    return stats_.back();
  }
  void finish(const std::string& note) {
    std::ofstream out;
    if (const char* path = std::getenv("CASADYN_KDL_REPORT")) out.open(path, std::ios::app);
    for (const Stat& s : stats_) {
      EXPECT_GT(s.n, 0) << s.function;
      EXPECT_LE(s.max_rel, kTol) << robot_ << " " << s.function << " vs KDL: max |diff| "
                                 << s.max_abs << ", max rel " << s.max_rel;
      if (out) {
        std::ostringstream line;
        line.precision(6);
        line << "{\"robot\": \"" << robot_ << "\", \"function\": \"" << s.function
             << "\", \"peer\": \"kdl\", \"n\": " << s.n << ", \"max_abs\": " << s.max_abs
             << ", \"max_rel\": " << s.max_rel << ", \"note\": \"" << note << "\"}\n";
        out << line.str();
      }
    }
  }

 private:
  std::string robot_;
  std::vector<Stat> stats_;
};

// casadyn's layout and the KDL joint numbering, by joint name.
struct Mapping {
  std::vector<int> kdl_to_v;  // KDL joint index -> casadyn v index
  std::vector<int> kdl_to_q;  // KDL joint index -> casadyn q index
  std::vector<int> held;      // casadyn bodies whose joints KDL made fixed (held at 0)
};

// A configuration from the shared sampler, the joints KDL holds at their neutral value (0,
// the identity quaternion).
Vec random_q(const casadyn::Model& model, const Mapping& map, casadyn::test::Sampler& sampler) {
  Vec q = sampler.q();
  for (int b : map.held) {
    const casadyn::JointModel& j = model.bodies[b].joint;
    std::fill(q.begin() + j.idx_q, q.begin() + j.idx_q + j.nq, 0.0);
    if (j.kind == casadyn::JointKind::floating) q[j.idx_q + 6] = 1.0;
  }
  return q;
}

// A velocity or acceleration in [-scale, scale] from the shared sampler, 0 at the joints
// KDL holds.
Vec random_v(const casadyn::Model& model, const Mapping& map, double scale,
             casadyn::test::Sampler& sampler) {
  Vec v = sampler.v(scale);
  for (int b : map.held) {
    const casadyn::JointModel& j = model.bodies[b].joint;
    std::fill(v.begin() + j.idx_v, v.begin() + j.idx_v + j.nv, 0.0);
  }
  return v;
}

KDL::JntArray to_kdl(const Mapping& map, const Vec& x) {  // an nv-vector
  KDL::JntArray out(map.kdl_to_v.size());
  for (std::size_t i = 0; i < map.kdl_to_v.size(); ++i) out(i) = x[map.kdl_to_v[i]];
  return out;
}
KDL::JntArray q_to_kdl(const Mapping& map, const Vec& q) {
  KDL::JntArray out(map.kdl_to_q.size());
  for (std::size_t i = 0; i < map.kdl_to_q.size(); ++i) out(i) = q[map.kdl_to_q[i]];
  return out;
}
// A KDL joint vector as casadyn's nv-vector (zero at the joints KDL holds).
Vec restrict_back(const Mapping& map, const KDL::JntArray& x, int nv) {
  Vec out(nv, 0.0);
  for (std::size_t i = 0; i < map.kdl_to_v.size(); ++i) out[map.kdl_to_v[i]] = x(i);
  return out;
}
Vec from_kdl_vec(const KDL::JntArray& x) { return Vec(x.data.data(), x.data.data() + x.rows()); }
// casadyn's nv-vector restricted to the KDL joints, in KDL order.
Vec restrict(const Mapping& map, const Vec& x) {
  Vec out;
  for (int k : map.kdl_to_v) out.push_back(x[k]);
  return out;
}
// casadyn's column-major nv x nv restricted to the KDL joints, in KDL order (row-major).
Vec restrict(const Mapping& map, const Vec& M, int nv) {
  Vec out;
  for (int i : map.kdl_to_v)
    for (int j : map.kdl_to_v) out.push_back(M[i + nv * j]);
  return out;
}
Vec pose_of(const casadyn::Transform<double>& X) {
  Vec out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.push_back(X.R(i, j));
    out.push_back(X.p[i]);
  }
  return out;
}
Vec pose_of(const KDL::Frame& F) {
  Vec out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.push_back(F.M(i, j));
    out.push_back(F.p(i));
  }
  return out;
}

Mapping map_joints(const casadyn::Model& model, const std::map<std::string, int>& kdl_index) {
  Mapping map;
  map.kdl_to_v.assign(kdl_index.size(), -1);
  map.kdl_to_q.assign(kdl_index.size(), -1);
  for (int b = 0; b < model.nb(); ++b) {
    const casadyn::JointModel& j = model.bodies[b].joint;
    auto it = kdl_index.find(j.name);
    if (it == kdl_index.end()) {
      // only planar and floating joints may be missing (kdl_parser makes them fixed)
      EXPECT_TRUE(j.kind == casadyn::JointKind::planar || j.kind == casadyn::JointKind::floating)
          << "KDL has no joint " << j.name;
      map.held.push_back(b);
      continue;
    }
    EXPECT_EQ(j.nv, 1) << j.name;
    map.kdl_to_v[it->second] = j.idx_v;
    map.kdl_to_q[it->second] = j.idx_q;
  }
  for (int k : map.kdl_to_v) EXPECT_GE(k, 0) << "a KDL joint without a casadyn joint";
  return map;
}

// Wrenches in [-5, 5] from the shared sampler on every body but those of the joints KDL
// holds, as casadyn's f_ext (6 x nb) and KDL's map by segment.
std::map<std::string, KDL::Wrench> random_wrenches(const casadyn::Model& model, const Mapping& map,
                                                   Vec& f_ext, casadyn::test::Sampler& sampler) {
  f_ext = sampler.vector(6 * model.nb(), 5);
  std::map<std::string, KDL::Wrench> out;
  for (int b = 0; b < model.nb(); ++b) {
    if (std::find(map.held.begin(), map.held.end(), b) != map.held.end()) {
      std::fill(f_ext.begin() + 6 * b, f_ext.begin() + 6 * b + 6, 0.0);
      continue;
    }
    KDL::Wrench w;
    for (int k = 0; k < 3; ++k) w.force(k) = f_ext[6 * b + k];
    for (int k = 0; k < 3; ++k) w.torque(k) = f_ext[6 * b + 3 + k];
    out[model.bodies[b].name] = w;  // KDL: on segment <child link>, in its frame, about its origin
  }
  return out;
}

class KdlCrossCheck : public ::testing::TestWithParam<Case> {};

TEST_P(KdlCrossCheck, MatchesCasadyn) {
  const Case& c = GetParam();
  const casadyn::Model model = casadyn::Model::from_file(c.path);
  casadyn::Data<double> data(model);
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(c.path, tree)) << c.path;
  const KDL::Vector g(model.gravity[0], model.gravity[1], model.gravity[2]);
  const int nv = model.nv, n_samples = env_int("CASADYN_KDL_SAMPLES", 20);
  casadyn::test::Sampler sampler(model, 7);
  Report report(c.name);

  if (!c.tip.empty()) {  // ---- a chain: it must hold every moving joint
    KDL::Chain chain;
    const std::string root = tree.getRootSegment()->first;
    ASSERT_TRUE(tree.getChain(root, c.tip, chain)) << root << " -> " << c.tip;
    ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), nv) << "the chain misses joints";
    std::map<std::string, int> index;
    int count = 0;
    for (const KDL::Segment& s : chain.segments)
      if (s.getJoint().getType() != KDL::Joint::None) index[s.getJoint().getName()] = count++;
    const Mapping map = map_joints(model, index);
    const int tip_frame = model.frame_index(c.tip);
    ASSERT_GE(tip_frame, 0);

    KDL::ChainIdSolver_RNE id(chain, g);
    KDL::ChainFdSolver_RNE fd(chain, g);
    KDL::ChainDynParam dyn(chain, g);
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jac(chain);
    const unsigned n = chain.getNrOfJoints();
    for (int s = 0; s < n_samples; ++s) {
      const Vec q = random_q(model, map, sampler), v = random_v(model, map, 2, sampler),
                a = random_v(model, map, 3, sampler);
      Vec f_ext;
      auto wrenches = random_wrenches(model, map, f_ext, sampler);
      KDL::Wrenches kf(chain.getNrOfSegments(), KDL::Wrench::Zero()),
          kzero(chain.getNrOfSegments(), KDL::Wrench::Zero());
      for (unsigned i = 0; i < chain.getNrOfSegments(); ++i) {
        auto it = wrenches.find(chain.getSegment(i).getName());
        if (it != wrenches.end()) kf[i] = it->second;
      }
      const KDL::JntArray kq = q_to_kdl(map, q), kv = to_kdl(map, v), ka = to_kdl(map, a);
      KDL::JntArray tau(n), tau_f(n), acc(n), cv(n), gq(n);
      ASSERT_GE(id.CartToJnt(kq, kv, ka, kzero, tau), 0);
      report["inverse_dynamics"].add(restrict(map, casadyn::rnea(model, data, q, v, a)),
                                     from_kdl_vec(tau));
      ASSERT_GE(id.CartToJnt(kq, kv, ka, kf, tau_f), 0);
      report["inverse_dynamics_fext"].add(
          restrict(map, casadyn::rnea(model, data, q, v, a, &f_ext)), from_kdl_vec(tau_f));
      // forward dynamics at KDL's tau, and its residual ID(FD(tau)) - tau through KDL's RNE
      ASSERT_GE(fd.CartToJnt(kq, kv, tau, kzero, acc), 0);
      const Vec ours_a = casadyn::aba(model, data, q, v, restrict_back(map, tau, nv));
      report["forward_dynamics"].add(restrict(map, ours_a), from_kdl_vec(acc));
      KDL::JntArray back(n);
      ASSERT_GE(id.CartToJnt(kq, kv, to_kdl(map, ours_a), kzero, back), 0);
      report["forward_dynamics residual ID(FD(tau))-tau"].add(from_kdl_vec(back),
                                                              from_kdl_vec(tau));
      KDL::JntSpaceInertiaMatrix M(n);
      ASSERT_GE(dyn.JntToMass(kq, M), 0);
      Vec kM;
      for (unsigned i = 0; i < n; ++i)
        for (unsigned j = 0; j < n; ++j) kM.push_back(M(i, j));
      report["mass_matrix"].add(restrict(map, casadyn::crba(model, data, q), nv), kM);
      ASSERT_GE(dyn.JntToCoriolis(kq, kv, cv), 0);
      report["coriolis"].add(restrict(map, casadyn::coriolis(model, data, q, v)), from_kdl_vec(cv));
      ASSERT_GE(dyn.JntToGravity(kq, gq), 0);
      report["gravity"].add(restrict(map, casadyn::gravity(model, data, q)), from_kdl_vec(gq));
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(kq, F), 0);
      casadyn::forward_kinematics(model, data, q);
      report["pose_" + c.tip].add(pose_of(casadyn::frame_pose(model, data, tip_frame)), pose_of(F));
      KDL::Jacobian J(n);
      ASSERT_GE(jac.JntToJac(kq, J), 0);
      const Vec& ours_J =
          casadyn::frame_jacobian(model, data, q, tip_frame, casadyn::JacobianFrame::world);
      Vec oJ, kJ;
      for (int r = 0; r < 6; ++r)
        for (unsigned i = 0; i < n; ++i) {
          oJ.push_back(ours_J[r + 6 * map.kdl_to_v[i]]);
          kJ.push_back(J(r, i));
        }
      report["jacobian_" + c.tip].add(oJ, kJ);
    }
    report.finish("KDL::Chain " + root + " -> " + c.tip);
    return;
  }

  // ---- a tree
  std::map<std::string, int> index;
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Segment& seg = GetTreeElementSegment(element);
    if (seg.getJoint().getType() != KDL::Joint::None)
      index[seg.getJoint().getName()] = GetTreeElementQNr(element);
  }
  ASSERT_EQ(index.size(), tree.getNrOfJoints());
  const Mapping map = map_joints(model, index);
  const unsigned n = tree.getNrOfJoints();
  KDL::TreeIdSolver_RNE id(tree, g), id0(tree, KDL::Vector::Zero());
  KDL::TreeFkSolverPos_recursive fk(tree);
  const KDL::WrenchMap none;
  for (int s = 0; s < n_samples; ++s) {
    const Vec q = random_q(model, map, sampler), v = random_v(model, map, 2, sampler),
              a = random_v(model, map, 3, sampler);
    Vec f_ext;
    const KDL::WrenchMap wrenches = random_wrenches(model, map, f_ext, sampler);
    const KDL::JntArray kq = q_to_kdl(map, q), kv = to_kdl(map, v), ka = to_kdl(map, a), zero(n);
    KDL::JntArray tau(n), tau_f(n), cv(n), gq(n);
    ASSERT_GE(id.CartToJnt(kq, kv, ka, none, tau), 0);
    report["inverse_dynamics"].add(restrict(map, casadyn::rnea(model, data, q, v, a)),
                                   from_kdl_vec(tau));
    ASSERT_GE(id.CartToJnt(kq, kv, ka, wrenches, tau_f), 0);
    report["inverse_dynamics_fext"].add(restrict(map, casadyn::rnea(model, data, q, v, a, &f_ext)),
                                        from_kdl_vec(tau_f));
    ASSERT_GE(id0.CartToJnt(kq, kv, zero, none, cv), 0);
    report["coriolis"].add(restrict(map, casadyn::coriolis(model, data, q, v)), from_kdl_vec(cv));
    ASSERT_GE(id.CartToJnt(kq, zero, zero, none, gq), 0);
    report["gravity"].add(restrict(map, casadyn::gravity(model, data, q)), from_kdl_vec(gq));
    if (s < std::max(1, n_samples / 10)) {  // M column by column: n solves per sample
      Vec kM(n * n);
      for (unsigned j = 0; j < n; ++j) {
        KDL::JntArray e(n), col(n);
        e(j) = 1;
        ASSERT_GE(id0.CartToJnt(kq, zero, e, none, col), 0);
        for (unsigned i = 0; i < n; ++i) kM[i * n + j] = col(i);
      }
      report["mass_matrix"].add(restrict(map, casadyn::crba(model, data, q), nv), kM);
    }
    casadyn::forward_kinematics(model, data, q);
    Vec ours_poses, kdl_poses;
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      const std::string& link = model.frames[f].name;
      if (!tree.getSegments().count(link)) continue;
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(kq, F, link), 0) << link;
      const Vec o = pose_of(casadyn::frame_pose(model, data, f)), k = pose_of(F);
      ours_poses.insert(ours_poses.end(), o.begin(), o.end());
      kdl_poses.insert(kdl_poses.end(), k.begin(), k.end());
    }
    report["pose_<every link>"].add(ours_poses, kdl_poses);
  }
  report.finish(map.held.empty() ? "KDL::Tree"
                                 : "KDL::Tree; planar/floating joints held at 0 (KDL: fixed)");
}

INSTANTIATE_TEST_SUITE_P(Robots, KdlCrossCheck, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

}  // namespace

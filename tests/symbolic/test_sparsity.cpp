// Sparse outputs (docs/catalogue.md "Sparsity"): every sparse output equals its dense counterpart
// (SymbolicOptions::dense) at random points, vectors and scalars stay dense, and the mass
// matrix of a branched tree stores exactly the entries of joints on one branch.
#include <gtest/gtest.h>

#include "casadyn/symbolic/dynamics.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

using casadi::DM;

// Every catalogue function of the default set and the leaf links' frame functions, each with
// its tangent derivative (on a floating base those of the functions whose derivative builds in
// a second or so: the others are built the same way, and cost minutes).
std::vector<FunctionName> every_function(const Model& model) {
  const FunctionNames names(model);
  std::vector<FunctionName> base = default_dynamics_functions();
  for (const FunctionName& f : names.frame_functions(model.leaf_links())) base.push_back(f);
  std::vector<FunctionName> all;
  for (const FunctionName& f : base) {
    all.push_back(f);
    const bool slow = f.kind == FunctionKind::coriolis_matrix ||
                      (model.floating_base && (f.kind == FunctionKind::forward_dynamics_crba ||
                                               f.kind == FunctionKind::coriolis ||
                                               f.kind == FunctionKind::forward_dynamics_fext ||
                                               f.kind == FunctionKind::inverse_dynamics_fext));
    if (!slow) all.push_back({f.kind, f.frame, DerivativeForm::tangent});
  }
  return all;
}

class Sparsity : public ::testing::TestWithParam<test::RobotCase> {};

TEST_P(Sparsity, EverySparseOutputEqualsItsDenseCounterpart) {
  const Model model = test::load(GetParam());
  const SymbolicDynamics sparse(model);
  SymbolicOptions dense_options;
  dense_options.dense = true;
  const SymbolicDynamics dense(model, dense_options);
  test::Sampler s(model, 17);
  long long stored = 0, entries = 0;
  for (const FunctionName& name : every_function(model)) {
    const std::string label = sparse.names().plain(name);
    const casadi::Function fs = sparse.function(name), fd = dense.function(name);
    const std::vector<Argument> outs = outputs(model, name);
    ASSERT_EQ(fs.n_out(), casadi_int(outs.size())) << label;
    for (casadi_int o = 0; o < fs.n_out(); ++o) {
      const casadi::Sparsity& sp = fs.sparsity_out(o);
      EXPECT_TRUE(fd.sparsity_out(o).is_dense()) << label;
      EXPECT_EQ(sp.size(), fd.sparsity_out(o).size()) << label;
      if (outs[std::size_t(o)].shape != Argument::matrix) {
        EXPECT_TRUE(sp.is_dense()) << label;
      }
      stored += sp.nnz(), entries += sp.numel();
    }
    for (int sample = 0; sample < 3; ++sample) {
      std::vector<DM> args;
      for (const Argument& in : inputs(model, name)) {
        const std::vector<double> x = in.configuration ? s.q() : s.vector(in.numel());
        args.push_back(DM::reshape(DM(x), in.rows, in.cols));
      }
      const std::vector<DM> got = fs(args), want = fd(args);
      for (std::size_t o = 0; o < got.size(); ++o) {
        // the same expressions less the constant zeros: the same numbers, bit for bit
        const std::vector<double> g = DM::densify(got[o]).nonzeros(), w = want[o].nonzeros();
        ASSERT_EQ(g.size(), w.size()) << label;
        for (std::size_t k = 0; k < g.size(); ++k)
          EXPECT_TRUE(g[k] == w[k] || (std::isnan(g[k]) && std::isnan(w[k])))
              << label << " output " << o << " entry " << k << ": " << g[k] << " vs " << w[k];
      }
    }
  }
  RecordProperty("stored", std::to_string(stored));
  RecordProperty("entries", std::to_string(entries));
  EXPECT_LT(stored, entries);  // every robot here has structural zeros somewhere
}

INSTANTIATE_TEST_SUITE_P(
    Robots, Sparsity,
    ::testing::Values(test::RobotCase{"pantilt", test::source_path("models/paper/pantilt.urdf")},
                      test::RobotCase{"ur5_mod", test::source_path("models/paper/ur5_mod.urdf")},
                      test::RobotCase{"mixed_joints_floating",
                                      test::source_path("tests/models/mixed_joints.urdf"), true}),
    [](const auto& info) { return info.param.label; });

// Joint dofs i and j couple in M (CRBA: M_ij = S_i^T I^c_j S_j with j's body in the subtree of
// i's, or the other way round) only where one body is an ancestor of the other, or the same:
// the entries between a humanoid's limbs are never stored. Within a branch a few more are the
// constant 0 (a floating base's m I block, a vertical joint axis against the base's z force);
// every entry not stored is 0 (to rounding) in the numeric CRBA at random configurations.
TEST(SparsityOfTheMassMatrix, StoresNoEntryBetweenBranchesAndOnlyZerosAreDropped) {
  for (const test::RobotCase& robot :
       {test::RobotCase{"talos", test::robot_data("talos_data/robots/talos_reduced.urdf"), true},
        test::RobotCase{"mixed_joints", test::source_path("tests/models/mixed_joints.urdf"),
                        true}}) {
    const Model model = test::load(robot);
    const casadi::Sparsity sp = SymbolicDynamics(model).function("mass_matrix").sparsity_out(0);
    std::vector<int> body_of(std::size_t(model.nv));
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
      for (int k = 0; k < model.bodies[b].joint.nv; ++k)
        body_of[std::size_t(model.bodies[b].joint.idx_v + k)] = int(b);
    auto ancestor_or_self = [&](int a, int b) {  // a on the way from b to the root
      for (; b >= 0; b = model.bodies[std::size_t(b)].parent)
        if (a == b) return true;
      return false;
    };
    test::Sampler s(model, 23);
    Data<double> data(model);
    std::vector<std::vector<double>> M;
    for (int sample = 0; sample < 3; ++sample) M.push_back(crba(model, data, s.q()));
    int between_branches = 0;
    for (int i = 0; i < model.nv; ++i) {
      for (int j = 0; j < model.nv; ++j) {
        const int bi = body_of[std::size_t(i)], bj = body_of[std::size_t(j)];
        const bool coupled = ancestor_or_self(bi, bj) || ancestor_or_self(bj, bi);
        between_branches += !coupled;
        if (!coupled) {
          EXPECT_FALSE(sp.has_nz(i, j)) << robot.label << " M(" << i << ", " << j << ")";
        }
        if (sp.has_nz(i, j)) continue;
        for (const std::vector<double>& m : M)  // zero up to rounding
          EXPECT_LE(std::abs(m[std::size_t(i + model.nv * j)]), 1e-13 * test::max_abs(m))
              << robot.label << " M(" << i << ", " << j << ") is not stored";
      }
    }
    EXPECT_GT(between_branches, 0) << robot.label;
    EXPECT_LT(sp.nnz(), model.nv * model.nv - between_branches + 1) << robot.label;
    RecordProperty(robot.label + "_M_nnz", std::to_string(sp.nnz()));
  }
}

}  // namespace
}  // namespace casadyn

// Forward dynamics' analytical derivatives with M^-1 applied by a solve kernel called per column
// (docs/catalogue.md "Symbolic choices"; the default on large robots, forced here on small ones
// with SymbolicOptions::solve_kernel_above = 0): equal to CasADi's AD through the function to
// 1e-10 (1 + |value|), every sparse output equal to its dense counterpart bit for bit, and
// storing every entry the written-out form stores; the code size (codegen's code_size) counts
// each kernel once.
#include <gtest/gtest.h>

#include "casadyn/codegen/compile_policy.hpp"
#include "casadyn/symbolic/dynamics.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

using casadi::DM;

std::vector<double> values(const DM& x) { return DM::densify(x).nonzeros(); }

class SolveKernel : public ::testing::TestWithParam<test::RobotCase> {};

TEST_P(SolveKernel, EqualsAdAndItsDenseForm) {
  const Model m = test::load(GetParam());
  SymbolicOptions kernel, kernel_dense, ad, written_out;
  kernel.solve_kernel_above = kernel_dense.solve_kernel_above = 0;
  kernel_dense.dense = true;
  ad.derivatives = DerivativesMethod::ad;
  written_out.solve_kernel_above = 1e300;
  const SymbolicDynamics by_kernel(m, kernel), by_kernel_dense(m, kernel_dense), by_ad(m, ad),
      by_solves(m, written_out);
  test::Sampler sampler(m, 45);
  for (FunctionKind kind : {FunctionKind::forward_dynamics, FunctionKind::forward_dynamics_fext,
                            FunctionKind::forward_dynamics_crba}) {
    const FunctionName f{kind, -1, DerivativeForm::tangent};
    const std::string label = by_kernel.names().plain(f);
    ASSERT_TRUE(solves_by_kernel(m, f, 0)) << label;
    EXPECT_FALSE(solves_by_kernel(m, f, 1e300)) << label;
    const auto [fk, method] = by_kernel.derivative_function(f, "fk");
    EXPECT_EQ(method, "analytical") << label;
    const casadi::Function fd = by_kernel_dense.derivative_function(f, "fd").first;
    const casadi::Function fa = by_ad.derivative_function(f, "fa").first;
    const casadi::Function fs = by_solves.derivative_function(f, "fs").first;
    // it calls the kernel, and its size counts the kernel once
    ASSERT_TRUE(fk.is_a("MXFunction")) << label;
    long long nodes = fk.n_nodes(), largest = 0;
    int kernels = 0;
    for (const casadi::Function& g : fk.find_functions()) {
      if (!g.is_a("SXFunction")) continue;
      nodes += g.n_nodes(), largest = std::max(largest, (long long)g.n_instructions());
      kernels += g.name().rfind("fk_solve", 0) == 0;
    }
    EXPECT_GE(kernels, 1) << label;
    const CodeSize size = code_size(fk);
    EXPECT_EQ(size.n_nodes, nodes) << label;
    EXPECT_EQ(size.largest_instructions, largest) << label;
    EXPECT_EQ(code_size(fs).n_nodes, fs.n_nodes()) << label;  // an SX function: its own
    ASSERT_EQ(fk.n_out(), fa.n_out()) << label;
    for (casadi_int o = 0; o < fk.n_out(); ++o) {
      EXPECT_EQ(fk.name_out(o), fa.name_out(o)) << label;
      EXPECT_TRUE(fd.sparsity_out(o).is_dense()) << label;
      // every entry the written-out form stores is stored
      const casadi::Sparsity& sk = fk.sparsity_out(o);
      EXPECT_TRUE(fs.sparsity_out(o).is_subset(sk)) << label << " output " << o;
    }
    for (int sample = 0; sample < 3; ++sample) {
      std::vector<DM> args;
      for (const Argument& arg : inputs(m, f)) {
        const std::vector<double> x = arg.configuration ? sampler.q() : sampler.vector(arg.numel());
        args.push_back(DM::reshape(DM(x), arg.rows, arg.cols));
      }
      const std::vector<DM> k = fk(args), d = fd(args), a = fa(args);
      for (std::size_t o = 0; o < k.size(); ++o) {
        const std::vector<double> kv = values(k[o]), dv = values(d[o]), av = values(a[o]);
        EXPECT_LE(test::max_diff(kv, av), 1e-10 * (1 + test::max_abs(av))) << label << " " << o;
        ASSERT_EQ(kv.size(), dv.size());
        for (std::size_t e = 0; e < kv.size(); ++e)
          EXPECT_EQ(kv[e], dv[e]) << label << " output " << o << " entry " << e;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, SolveKernel,
    ::testing::Values(test::RobotCase{"ur5_mod", test::source_path("models/paper/ur5_mod.urdf")},
                      test::RobotCase{"mixed_joints_floating",
                                      test::source_path("tests/models/mixed_joints.urdf"), true}),
    [](const auto& info) { return info.param.label; });

}  // namespace
}  // namespace casadyn

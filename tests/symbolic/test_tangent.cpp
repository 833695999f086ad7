// Derivatives in the tangent space (docs/catalogue.md, derivatives): q's
// columns of <name>_derivatives equal central differences along integrate, a configuration
// output's rows those of difference; <name>_derivatives_raw equals CasADi's Jacobian of the
// function; and integrate/difference derivatives are finite at the identity, the closed forms
// there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "casadyn/symbolic/dynamics.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

using casadi::DM;

std::vector<double> values(const DM& x) { return DM::densify(x).nonzeros(); }

class Tangent : public ::testing::TestWithParam<test::RobotCase> {
 protected:
  void SetUp() override {
    model_ = std::make_unique<Model>(test::load(GetParam()));
    dynamics_ = std::make_unique<SymbolicDynamics>(*model_);
  }
  // The functions checked: dynamics, a frame's pose and Jacobian, and the configuration ones.
  std::vector<std::string> functions() const {
    const std::string leaf = model_->leaf_links().front();
    return {"inverse_dynamics", "forward_dynamics", "mass_matrix", "kinetic_energy",
            "pose:" + leaf,     "jacobian:" + leaf, "integrate",   "difference"};
  }
  std::unique_ptr<Model> model_;
  std::unique_ptr<SymbolicDynamics> dynamics_;
};

TEST_P(Tangent, DerivativesEqualCentralDifferencesAlongIntegrate) {
  const Model& m = *model_;
  const FunctionNames& names = dynamics_->names();
  test::Sampler sampler(m, 41);
  Data<double> data(m);
  const double h = 1e-6;
  for (const std::string& name : functions()) {
    const FunctionName f = names.parse(name);
    const FunctionName df{f.kind, f.frame, DerivativeForm::tangent};
    std::vector<std::vector<double>> in;
    for (const Argument& arg : inputs(m, f))
      in.push_back(arg.configuration ? sampler.q() : sampler.vector(arg.numel(), 0.5));
    std::vector<DM> args;
    for (const std::vector<double>& x : in) args.push_back(DM(x));
    const std::vector<DM> d = dynamics_->function(df)(args);
    const std::vector<Argument> ins = inputs(m, f);
    const Argument out = outputs(m, f).at(0);
    std::vector<std::vector<double>> y0;
    evaluate(m, data, f, in, y0);
    for (std::size_t i = 0; i < ins.size(); ++i) {
      const std::vector<double> dd = values(d.at(i));  // column-major, rows = output's tangent
      const int rows = out.configuration ? m.nv : out.numel();
      const int cols = ins[i].configuration ? m.nv : ins[i].numel();
      ASSERT_EQ(int(dd.size()), rows * cols) << name;
      for (int k = 0; k < cols; ++k) {
        std::vector<double> e(std::size_t(cols), 0.0);
        std::vector<std::vector<double>> y[2];
        for (int side = 0; side < 2; ++side) {
          e[std::size_t(k)] = side ? -h : h;
          std::vector<std::vector<double>> x = in;
          x[i] = ins[i].configuration ? integrate(m, data, in[i], e) : test::axpy(in[i], 1.0, e);
          evaluate(m, data, f, x, y[side]);
        }
        std::vector<double> fd(static_cast<std::size_t>(rows));
        if (out.configuration) {  // tangent steps at the output: (y+ - y0) - (y- - y0)
          const std::vector<double> plus = difference(m, data, y0[0], y[0][0]);
          const std::vector<double> minus = difference(m, data, y0[0], y[1][0]);
          for (int r = 0; r < rows; ++r)
            fd[std::size_t(r)] = (plus[std::size_t(r)] - minus[std::size_t(r)]) / (2 * h);
        } else {
          for (int r = 0; r < rows; ++r)
            fd[std::size_t(r)] = (y[0][0][std::size_t(r)] - y[1][0][std::size_t(r)]) / (2 * h);
        }
        const double scale = 1 + test::max_abs(fd);
        for (int r = 0; r < rows; ++r)
          EXPECT_NEAR(dd[std::size_t(k * rows + r)], fd[std::size_t(r)], 1e-6 * scale)
              << name << " d" << out.name << "_d" << ins[i].name << " (" << r << ", " << k << ")";
      }
    }
  }
}

TEST_P(Tangent, RawDerivativesAreCasadisJacobian) {
  const Model& m = *model_;
  const FunctionNames& names = dynamics_->names();
  test::Sampler sampler(m, 42);
  for (const std::string& name : functions()) {
    const FunctionName f = names.parse(name);
    const casadi::Function base = dynamics_->function(f);
    const casadi::Function raw = dynamics_->function({f.kind, f.frame, DerivativeForm::raw});
    std::vector<DM> args;
    for (const Argument& arg : inputs(m, f))
      args.push_back(DM(arg.configuration ? sampler.q() : sampler.vector(arg.numel(), 0.5)));
    const std::vector<DM> ours = raw(args);
    std::vector<DM> jac_args = args;
    for (casadi_int k = 0; k < base.n_out(); ++k)
      jac_args.push_back(DM::zeros(base.sparsity_out(k)));
    const std::vector<DM> theirs = base.jacobian()(jac_args);
    ASSERT_EQ(ours.size(), theirs.size()) << name;
    for (std::size_t k = 0; k < ours.size(); ++k) {
      const std::vector<double> a = values(ours[k]), b = values(theirs[k]);
      ASSERT_EQ(a.size(), b.size()) << name;
      EXPECT_LT(test::max_diff(a, b), 1e-10 * (1 + test::max_abs(b))) << name << " output " << k;
    }
  }
}

// At the identity (dv = 0, q0 = q1) the tangent derivatives are finite and have their closed
// forms (Pinocchio's dIntegrate and dDifference there): d(q + 0)/dq = d(q + 0)/ddv = I,
// d(q1 - q0)/dq0 = -I and d(q1 - q0)/dq1 = I.
TEST_P(Tangent, ConfigurationDerivativesAreFiniteAtTheIdentity) {
  const Model& m = *model_;
  test::Sampler sampler(m, 43);
  const std::vector<double> q = sampler.q(), zero(std::size_t(m.nv), 0.0);
  std::vector<double> eye(std::size_t(m.nv * m.nv), 0.0), minus_eye = eye;
  for (int k = 0; k < m.nv; ++k) eye[k * (m.nv + 1)] = 1, minus_eye[k * (m.nv + 1)] = -1;
  for (const auto& [name, second, expected] :
       {std::tuple<std::string, std::vector<double>, std::vector<std::vector<double>>>{
            "integrate_derivatives", zero, {eye, eye}},
        {"difference_derivatives", q, {minus_eye, eye}}}) {
    const std::vector<DM> d = dynamics_->function(name)(std::vector<DM>{DM(q), DM(second)});
    ASSERT_EQ(d.size(), expected.size()) << name;
    for (std::size_t k = 0; k < d.size(); ++k) {
      for (double x : values(d[k])) EXPECT_TRUE(std::isfinite(x)) << name;
      EXPECT_LT(test::max_diff(values(d[k]), expected[k]), 1e-13) << name << " output " << k;
    }
  }
}

// The analytical derivatives on double (catalogue/derivatives.hxx) equal CasADi's AD through
// the function, to 1e-10 (1 + |value|).
class AnalyticalAgainstAd : public ::testing::TestWithParam<test::RobotCase> {};

TEST_P(AnalyticalAgainstAd, AgreeTo1e10) {
  const Model m = test::load(GetParam());
  SymbolicOptions ad;
  ad.derivatives = DerivativesMethod::ad;
  const SymbolicDynamics dynamics(m, ad);
  test::Sampler sampler(m, 44);
  Data<double> data(m);
  for (const FunctionSpec& spec : catalogue()) {
    if (!has_analytical_derivatives(spec.kind)) continue;
    if (spec.needs_forward_dynamics && !m.singular_joints().empty()) continue;
    const FunctionName f{spec.kind, -1, DerivativeForm::tangent};

    std::vector<std::vector<double>> in;
    std::vector<DM> args;
    for (const Argument& arg : inputs(m, f)) {
      in.push_back(arg.configuration ? sampler.q() : sampler.vector(arg.numel()));
      args.push_back(DM::reshape(DM(in.back()), arg.rows, arg.cols));
    }
    std::vector<std::vector<double>> analytical;
    evaluate_derivatives(m, data, f, in, analytical);
    const auto [function, method] = dynamics.derivative_function(f, "f");
    ASSERT_EQ(method, "ad");
    const std::vector<DM> by_ad = function(args);
    ASSERT_EQ(by_ad.size(), analytical.size()) << spec.name;
    for (std::size_t k = 0; k < by_ad.size(); ++k) {
      const std::vector<double> b = values(by_ad[k]);
      EXPECT_LE(test::max_diff(analytical[k], b), 1e-10 * (1 + test::max_abs(b)))
          << spec.name << " output " << k;
    }
  }
}

// The robots whose AD derivatives build in a second or two (ANYmal, the snake and the chains
// take 5 to 10 s each: their analytical derivatives are checked against Pinocchio's in
// tests/peers instead).
std::vector<test::RobotCase> agreement_robots() {
  const std::vector<std::string> labels = {
      "pantilt", "ur5_mod", "ur5", "panda", "double_pendulum", "solo12", "mixed_joints_floating"};
  std::vector<test::RobotCase> robots;
  for (const test::RobotCase& r : test::robot_cases())
    if (std::find(labels.begin(), labels.end(), r.label) != labels.end()) robots.push_back(r);
  return robots;
}

INSTANTIATE_TEST_SUITE_P(Robots, AnalyticalAgainstAd, ::testing::ValuesIn(agreement_robots()),
                         [](const ::testing::TestParamInfo<test::RobotCase>& info) {
                           return info.param.label;
                         });

std::vector<test::RobotCase> robots() {
  return {{"mixed_joints_floating", test::source_path("tests/models/mixed_joints.urdf"), true},
          {"solo12", test::robot_data("solo_description/robots/solo12.urdf"), true},
          {"ur5_mod", test::source_path("models/paper/ur5_mod.urdf")}};
}

std::string label(const ::testing::TestParamInfo<test::RobotCase>& info) {
  return info.param.label;
}

INSTANTIATE_TEST_SUITE_P(Robots, Tangent, ::testing::ValuesIn(robots()), label);

}  // namespace
}  // namespace casadyn

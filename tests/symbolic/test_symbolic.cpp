// The catalogue's casadi::Functions equal the numeric path, and their derivatives equal
// central finite differences of it.
#include <gtest/gtest.h>

#include <functional>

#include "casadyn/symbolic/dynamics.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

using casadi::DM;

using Case = test::RobotCase;

std::vector<double> to_vector(const DM& x) {
  return std::vector<double>(casadi::DM::densify(x).nonzeros());
}

// An input as the function expects it (f_ext is 6 x nb).
DM argument(const casadi::Function& f, casadi_int i, const std::vector<double>& x) {
  return DM::reshape(DM(x), f.size1_in(i), f.size2_in(i));
}

// The numeric path of a catalogue function: inputs by name, output flattened column-major.
std::vector<double> numeric(const Model& model, const std::string& name,
                            const std::map<std::string, std::vector<double>>& in) {
  Data<double> d(model);
  const auto& q = in.at("q");
  auto get = [&](const char* k) { return in.at(k); };
  if (name == "inverse_dynamics") return rnea(model, d, q, get("v"), get("a"));
  if (name == "inverse_dynamics_fext") {
    auto f = get("f_ext");
    return rnea(model, d, q, get("v"), get("a"), &f);
  }
  if (name == "forward_dynamics") return aba(model, d, q, get("v"), get("tau"));
  if (name == "forward_dynamics_fext") {
    auto f = get("f_ext");
    return aba(model, d, q, get("v"), get("tau"), &f);
  }
  if (name == "forward_dynamics_crba")
    return forward_dynamics_crba(model, d, q, get("v"), get("tau"));
  if (name == "mass_matrix") return crba(model, d, q);
  if (name == "coriolis") return coriolis(model, d, q, get("v"));
  if (name == "gravity") return gravity(model, d, q);
  if (name == "coriolis_matrix") return coriolis_matrix(model, d, q, get("v"));
  if (name == "kinetic_energy") return {kinetic_energy(model, d, q, get("v"))};
  if (name == "potential_energy") return {potential_energy(model, d, q)};
  if (name == "center_of_mass") {
    const Vec3<double> c = center_of_mass(model, d, q);
    return {c[0], c[1], c[2]};
  }
  if (name == "integrate") return integrate(model, d, q, get("dv"));
  if (name == "difference") return difference(model, d, get("q0"), get("q1"));
  throw std::invalid_argument(name);
}

// The frame-less functions of the default set, by their plain names.
std::vector<std::string> dynamics_names(const SymbolicDynamics& dynamics) {
  std::vector<std::string> names;
  for (const FunctionName& f : default_dynamics_functions())
    names.push_back(dynamics.names().plain(f));
  return names;
}

class Symbolic : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    model_ = std::make_unique<Model>(test::load(GetParam()));
    dynamics_ = std::make_unique<SymbolicDynamics>(*model_);
  }
  std::map<std::string, std::vector<double>> sample(test::Sampler& s) const {
    return {{"q", s.q()},  {"v", s.v()},  {"a", s.a()},  {"tau", s.tau()},
            {"dv", s.v()}, {"q0", s.q()}, {"q1", s.q()}, {"f_ext", s.vector(6 * model_->nb())}};
  }
  std::unique_ptr<Model> model_;
  std::unique_ptr<SymbolicDynamics> dynamics_;
};

TEST_P(Symbolic, EveryFunctionEqualsTheNumericPath) {
  test::Sampler s(*model_, 5);
  for (const std::string& name : dynamics_names(*dynamics_)) {
    const casadi::Function f = dynamics_->function(name);
    for (int n = 0; n < 5; ++n) {
      const auto in = sample(s);
      std::vector<DM> args;
      for (casadi_int i = 0; i < f.n_in(); ++i) args.push_back(argument(f, i, in.at(f.name_in(i))));
      const std::vector<double> got = to_vector(f(args).at(0));
      const std::vector<double> expected = numeric(*model_, name, in);
      ASSERT_EQ(got.size(), expected.size()) << name;
      EXPECT_LE(test::max_diff(got, expected), 1e-10 * (1 + test::max_abs(expected))) << name;
    }
  }
}

TEST_P(Symbolic, DerivativesEqualFiniteDifferences) {
  test::Sampler s(*model_, 6);
  const double h = 1e-6;
  // raw q: the entries as they are, differenced one by one (the tangent space: test_tangent)
  for (const std::string& name : dynamics_names(*dynamics_)) {
    if (name == "coriolis_matrix" && model_->nv > 20)
      continue;  // the largest; covered on the small models
    const casadi::Function d = dynamics_->function(name + "_derivatives_raw");
    const auto in = sample(s);
    std::vector<DM> args;
    for (casadi_int i = 0; i < d.n_in(); ++i) args.push_back(argument(d, i, in.at(d.name_in(i))));
    const std::vector<DM> out = d(args);
    for (casadi_int i = 0; i < d.n_in(); ++i) {
      const std::string input = d.name_in(i);
      const std::vector<double>& x = in.at(input);
      const DM& J = out.at(i);
      ASSERT_EQ(J.size2(), casadi_int(x.size())) << d.name_out(i);
      for (std::size_t c = 0; c < x.size(); ++c) {
        auto plus = in, minus = in;
        plus[input][c] += h, minus[input][c] -= h;
        const std::vector<double> fp = numeric(*model_, name, plus),
                                  fm = numeric(*model_, name, minus);
        double scale = 1;
        for (std::size_t r = 0; r < fp.size(); ++r) scale = std::max(scale, std::abs(fp[r]));
        for (std::size_t r = 0; r < fp.size(); ++r) {
          const double fd = (fp[r] - fm[r]) / (2 * h);
          EXPECT_NEAR(double(J(r, c)), fd, 1e-5 * (scale + std::abs(fd)))
              << d.name_out(i) << " (" << r << ", " << c << ")";
        }
      }
    }
  }
}

TEST_P(Symbolic, DerivativeIdentities) {
  test::Sampler s(*model_, 8);
  const auto in = sample(s);
  const std::vector<double> M = numeric(*model_, "mass_matrix", in);
  const int nv = model_->nv;
  // dtau/da = M
  const casadi::Function id = dynamics_->function("inverse_dynamics_derivatives");
  const DM dtau_da = id(std::vector<DM>{DM(in.at("q")), DM(in.at("v")), DM(in.at("a"))}).at(2);
  EXPECT_LE(test::max_diff(to_vector(dtau_da), M), 1e-10 * (1 + test::max_abs(M)));
  // da/dtau = M^-1, for ABA and CRBA + Cholesky
  for (const char* name : {"forward_dynamics_derivatives", "forward_dynamics_crba_derivatives"}) {
    const casadi::Function fd = dynamics_->function(name);
    const DM da_dtau = fd(std::vector<DM>{DM(in.at("q")), DM(in.at("v")), DM(in.at("tau"))}).at(2);
    const DM product = casadi::DM::mtimes(casadi::DM::reshape(DM(M), nv, nv), da_dtau);
    EXPECT_LE(double(casadi::DM::norm_inf(product - casadi::DM::eye(nv))), 1e-9) << name;
  }
}

TEST_P(Symbolic, FrameFunctionsEqualTheNumericPath) {
  test::Sampler s(*model_, 9);
  const std::vector<double> q = s.q();
  Data<double> d(*model_);
  forward_kinematics(*model_, d, q);
  for (const std::string& link : model_->leaf_links()) {
    const int frame = model_->frame_index(link);
    const std::vector<std::string> names = {"pose:" + link, "jacobian:" + link,
                                            "jacobian_local:" + link};
    const DM T = dynamics_->function(names[0])(std::vector<DM>{DM(q)}).at(0);
    forward_kinematics(*model_, d, q);
    const Transform<double> X = frame_pose(*model_, d, frame);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(double(T(r, 3)), X.p[r], 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(double(T(r, c)), X.R(r, c), 1e-12);
    }
    for (int k = 1; k <= 2; ++k) {
      const DM J = dynamics_->function(names[k])(std::vector<DM>{DM(q)}).at(0);
      const std::vector<double> expected = frame_jacobian(
          *model_, d, q, frame, k == 1 ? JacobianFrame::world : JacobianFrame::local);
      EXPECT_LE(test::max_diff(to_vector(casadi::DM::densify(J)), expected), 1e-12) << names[k];
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) { return info.param.label; }

INSTANTIATE_TEST_SUITE_P(
    Robots, Symbolic,
    ::testing::Values(
        Case{"ur5_mod", test::source_path("models/paper/ur5_mod.urdf"), false},
        Case{"mixed_joints_floating", test::source_path("tests/models/mixed_joints.urdf"), true},
        Case{"panda", test::robot_data("panda_description/urdf/panda.urdf"), false},
        Case{"solo12", test::robot_data("solo_description/robots/solo12.urdf"), true}),
    case_name);

}  // namespace
}  // namespace casadyn

// The inertial-parameter regressors, base parameters, pseudo-inertia and log-Cholesky
// parameters on every test robot, by identities against the algorithms that take the inertias
// from the model (RNEA, the energies), for the URDF's pi and for random physically consistent
// pi: tau = Y pi, T = Y_T pi, U = Y_U pi, tau = Y_b (K pi). Pinocchio's regressors are
// compared in tests/peers/test_pinocchio_regressor.py.
#include <gtest/gtest.h>

#include <cmath>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/algorithms/inertial_parameters.hxx"
#include "test_support.hpp"

namespace casadyn {
namespace {

constexpr int kSamples = 10;
constexpr double kTol = 1e-10;

// y = A x, A rows x cols column-major
std::vector<double> times(const std::vector<double>& A, int rows, const std::vector<double>& x) {
  std::vector<double> y(std::size_t(rows), 0.0);
  for (std::size_t c = 0; c < x.size(); ++c)
    for (int r = 0; r < rows; ++r) y[std::size_t(r)] += A[c * std::size_t(rows) + r] * x[c];
  return y;
}

// Whether the symmetric 4 x 4 J (column-major) is positive definite: Cholesky.
bool positive_definite(const double* J) {
  double L[4][4] = {};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j <= i; ++j) {
      double s = J[4 * j + i];
      for (int k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
      if (i == j) {
        if (!(s > 0)) return false;
        L[i][i] = std::sqrt(s);
      } else {
        L[i][j] = s / L[j][j];
      }
    }
  return true;
}

// A model with the inertias of pi.
Model with_parameters(Model model, const std::vector<double>& pi) {
  for (int i = 0; i < model.nb(); ++i)
    model.bodies[i].inertia = inertia_of_parameters(pi.data() + 10 * i);
  model.base_parameters_cache.reset();
  return model;
}

class Regressor : public ::testing::TestWithParam<test::RobotCase> {
 protected:
  void SetUp() override { model_ = std::make_unique<Model>(test::load(GetParam())); }
  static void expect_close(const std::vector<double>& x, const std::vector<double>& y,
                           const std::string& what) {
    ASSERT_EQ(x.size(), y.size()) << what;
    EXPECT_LE(test::max_diff(x, y), kTol * (1 + test::max_abs(y))) << what;
  }
  // Random physically consistent parameters: log-Cholesky coordinates in [-1, 1].
  std::vector<double> random_parameters(test::Sampler& s) const {
    const std::vector<double> theta = s.vector(10 * model_->nb());
    std::vector<double> pi(theta.size());
    for (int i = 0; i < model_->nb(); ++i)
      parameters_of_log_cholesky(theta.data() + 10 * i, pi.data() + 10 * i);
    return pi;
  }
  std::unique_ptr<Model> model_;
};

TEST_P(Regressor, TimesParametersIsInverseDynamicsAndEnergies) {
  const Model& model = *model_;
  test::Sampler s(model, 14);
  Data<double> data(model);
  for (int n = 0; n < kSamples; ++n) {
    const bool urdf = n % 2 == 0;
    const std::vector<double> pi = urdf ? inertial_parameters(model) : random_parameters(s);
    const Model other = with_parameters(model, pi);
    Data<double> other_data(other);
    const std::vector<double> q = s.q(), v = s.v(2), a = s.a(3);
    const std::string what = urdf ? "URDF pi" : "random pi";
    const std::vector<double> tau = rnea(other, other_data, q, v, a);
    expect_close(times(joint_torque_regressor(model, data, q, v, a), model.nv, pi), tau,
                 "tau, " + what);
    expect_close(times(kinetic_energy_regressor(model, data, q, v), 1, pi),
                 {kinetic_energy(other, other_data, q, v)}, "T, " + what);
    expect_close(times(potential_energy_regressor(model, data, q), 1, pi),
                 {potential_energy(other, other_data, q)}, "U, " + what);
  }
}

TEST_P(Regressor, BaseRegressorReproducesTorques) {
  const Model& model = *model_;
  const BaseParameters& base = base_parameters(model);
  ASSERT_EQ(base.parameters, 10 * model.nb());
  ASSERT_EQ(int(base.columns.size()), base.count);
  ASSERT_GT(base.count, 0);
  // the rank cut falls in a wide gap: nothing kept near the tolerance, nothing dropped above it
  EXPECT_GT(base.smallest_kept, 1e3 * base.tolerance);
  EXPECT_LT(base.largest_dropped, 1e-3 * base.tolerance);
  test::Sampler s(model, 15);
  Data<double> data(model);
  for (int n = 0; n < kSamples; ++n) {
    const std::vector<double> pi = n % 2 == 0 ? inertial_parameters(model) : random_parameters(s);
    std::vector<double> pi_b(std::size_t(base.count), 0.0);
    for (int r = 0; r < base.count; ++r)
      for (int c = 0; c < base.parameters; ++c)
        pi_b[std::size_t(r)] += base.matrix[std::size_t(r * base.parameters + c)] * pi[c];
    const std::vector<double> q = s.q(), v = s.v(2), a = s.a(3);
    const std::vector<double> Y = joint_torque_regressor(model, data, q, v, a);
    std::vector<double> Y_b;
    for (int c : base.columns)
      Y_b.insert(Y_b.end(), Y.begin() + std::ptrdiff_t(c) * model.nv,
                 Y.begin() + std::ptrdiff_t(c + 1) * model.nv);
    expect_close(times(Y_b, model.nv, pi_b), times(Y, model.nv, pi), "Y_b pi_b");
  }
}

TEST_P(Regressor, PseudoInertiaOfConsistentParametersIsPositiveDefinite) {
  const Model& model = *model_;
  test::Sampler s(model, 16);
  const std::vector<double> pi = random_parameters(s);
  for (int i = 0; i < model.nb(); ++i) {
    double J[16];
    pseudo_inertia(pi.data() + 10 * i, J);
    EXPECT_TRUE(positive_definite(J)) << "body " << i;
    // m, h and trace(Sigma) = 1/2 trace(I) read back
    EXPECT_EQ(J[15], pi[10 * i]);
    EXPECT_NEAR(J[0] + J[5] + J[10], 0.5 * (pi[10 * i + 4] + pi[10 * i + 6] + pi[10 * i + 9]),
                1e-12 * (1 + std::abs(J[0] + J[5] + J[10])));
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, Regressor, ::testing::ValuesIn(test::robot_cases()));

// A body that violates the triangle inequality (Ixx > Iyy + Izz about the COM) has a
// pseudo-inertia that is not positive definite; a point mass at the origin is on the boundary.
TEST(PseudoInertia, DetectsPhysicallyInconsistentParameters) {
  const double bad[10] = {1, 0, 0, 0, 3, 0, 1, 0, 0, 1};
  double J[16];
  pseudo_inertia(bad, J);
  EXPECT_FALSE(positive_definite(J));
  const double good[10] = {1, 0.1, 0, 0, 1.5, 0, 1, 0, 0, 1};
  pseudo_inertia(good, J);
  EXPECT_TRUE(positive_definite(J));
}

// The base parameters of the double pendulum, a closed form (Khalil & Dombre 2002, ch. 12):
// two parallel horizontal axes (x), gravity in their plane: of 20 parameters, per link the
// rotational inertia about the axis and the two first moments in the plane (link 2's mass
// folded into link 1's), 6 in all.
TEST(BaseParameters, DoublePendulumCount) {
  const Model model =
      Model::from_file(test::robot_data("double_pendulum_description/urdf/double_pendulum.urdf"));
  ASSERT_EQ(model.nb(), 2);
  EXPECT_EQ(base_parameters(model).count, 6);
}

// Each options set is computed once and kept with the model: a second call returns the same
// object, equal to a fresh computation, and other options do not evict it.
TEST(BaseParameters, KeptPerOptions) {
  const Model model =
      Model::from_file(test::robot_data("double_pendulum_description/urdf/double_pendulum.urdf"));
  ParameterOptions friction;
  friction.friction = true;
  ParameterOptions gravity;
  gravity.any_gravity = true;
  const BaseParameters& first = base_parameters(model, friction);
  const BaseParameters& plain = base_parameters(model);
  const BaseParameters& tilted = base_parameters(model, gravity);
  EXPECT_EQ(&base_parameters(model, friction), &first);
  EXPECT_EQ(&base_parameters(model), &plain);
  EXPECT_EQ(&base_parameters(model, gravity), &tilted);
  const BaseParameters fresh = compute_base_parameters(model, friction);
  EXPECT_EQ(first.count, fresh.count);
  EXPECT_EQ(first.columns, fresh.columns);
  EXPECT_EQ(first.matrix, fresh.matrix);
  EXPECT_EQ(plain.count, 6);
  EXPECT_GT(first.count, plain.count);  // fv, fc, Ia of two joints add base parameters
}

}  // namespace
}  // namespace casadyn

// Proves the C++ side of the CasADi wheel links with this toolchain (new C++11 ABI):
// build a casadi::Function, call it on DM, differentiate it, compare with the closed form.
#include <casadi/casadi.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "casadyn/symbolic/version.hpp"

namespace {

// f(x) = sin(x0) * x1^2, df/dx = [cos(x0) x1^2, 2 sin(x0) x1].
casadi::Function make_f() {
  casadi::SX x = casadi::SX::sym("x", 2);
  casadi::SX f = sin(x(0)) * pow(x(1), 2);
  return casadi::Function("f", {x}, {f, jacobian(f, x)}, {"x"}, {"f", "df_dx"});
}

}  // namespace

TEST(CasadiSmoke, Version) {
  EXPECT_EQ(casadyn::casadi_version(), casadi::CasadiMeta::version());
  EXPECT_EQ(casadyn::casadi_version().substr(0, 4), "3.8.") << casadyn::casadi_version();
}

TEST(CasadiSmoke, CallAndJacobian) {
  casadi::Function f = make_f();
  EXPECT_EQ(f.n_in(), 1);
  EXPECT_EQ(f.n_out(), 2);
  EXPECT_EQ(f.name_in(0), "x");
  EXPECT_EQ(f.name_out(1), "df_dx");

  const double x0 = 0.7, x1 = -1.3;
  std::vector<casadi::DM> out = f(std::vector<casadi::DM>{casadi::DM(std::vector<double>{x0, x1})});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(static_cast<double>(out[0]), std::sin(x0) * x1 * x1, 1e-14);
  ASSERT_EQ(out[1].size1(), 1);
  ASSERT_EQ(out[1].size2(), 2);
  std::vector<double> jac = out[1].get_elements();
  EXPECT_NEAR(jac[0], std::cos(x0) * x1 * x1, 1e-14);
  EXPECT_NEAR(jac[1], 2 * std::sin(x0) * x1, 1e-14);
}

TEST(CasadiSmoke, FunctionJacobianAndMX) {
  // The same through Function::jacobian() and an MX graph calling f.
  casadi::Function f = make_f();
  casadi::Function jf = f.jacobian();  // inputs: x, out_f, out_df_dx; outputs: jac_*
  casadi::MX x = casadi::MX::sym("x", 2);
  std::vector<casadi::MX> fx = f(std::vector<casadi::MX>{x});
  casadi::Function g("g", {x}, {2 * fx[0]});
  const double x0 = -0.4, x1 = 2.5;
  casadi::DM xv = casadi::DM(std::vector<double>{x0, x1});
  EXPECT_NEAR(static_cast<double>(g(std::vector<casadi::DM>{xv})[0]), 2 * std::sin(x0) * x1 * x1,
              1e-14);

  std::vector<casadi::DM> jout =
      jf(std::vector<casadi::DM>{xv, casadi::DM(0), casadi::DM::zeros(1, 2)});
  std::vector<double> jac = jout[0].get_elements();  // jac_f_x
  ASSERT_EQ(jac.size(), 2u);
  EXPECT_NEAR(jac[0], std::cos(x0) * x1 * x1, 1e-14);
  EXPECT_NEAR(jac[1], 2 * std::sin(x0) * x1, 1e-14);
}

// The templated algorithms on casadi::SX give the double path's numbers.
#include <gtest/gtest.h>

#include "casadyn/symbolic/casadi_scalar.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

std::vector<casadi::SX> elements(const casadi::SX& x) {
  std::vector<casadi::SX> e(x.numel());
  for (casadi_int i = 0; i < x.numel(); ++i) e[i] = x(i);
  return e;
}

TEST(SymbolicRnea, EqualsTheDoublePathOnFloatingMixedJoints) {
  ModelOptions options;
  options.floating_base = true;
  const Model model =
      Model::from_file(test::source_path("tests/models/mixed_joints.urdf"), options);
  const casadi::SX q = casadi::SX::sym("q", model.nq), v = casadi::SX::sym("v", model.nv),
                   a = casadi::SX::sym("a", model.nv), f = casadi::SX::sym("f_ext", 6 * model.nb());
  Data<casadi::SX> sym(model);
  const std::vector<casadi::SX> fe = elements(f);
  const std::vector<casadi::SX> tau = rnea(model, sym, elements(q), elements(v), elements(a), &fe);
  const casadi::Function id("id", {q, v, a, f}, {casadi::SX::vertcat(tau)});

  Data<double> data(model);
  test::Sampler s(model, 11);
  const std::vector<double> qn = s.q(), vn = s.v(), an = s.a(), fn = s.vector(6 * model.nb());
  const std::vector<double> expected = rnea(model, data, qn, vn, an, &fn);
  const std::vector<casadi::DM> out = id(std::vector<casadi::DM>{qn, vn, an, fn});
  const std::vector<double> got = out.at(0).nonzeros();
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i], expected[i], 1e-12 * (1 + std::abs(expected[i])));
}

}  // namespace
}  // namespace casadyn

// Symbolic inertial parameters (SymbolicOptions::symbolic_parameters): every function that
// depends on inertia takes pi as its last input; at the URDF's pi it equals the function
// without parameters, and its derivatives (CasADi's AD then) equal the analytical ones (those of
// inverse dynamics and gravity here). Against
// Pinocchio at other pi: tests/peers/test_pinocchio_regressor.py (and, for issue 13's kinds,
// tests/python/test_options.py).
#include <gtest/gtest.h>

#include "casadyn/symbolic/dynamics.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

using casadi::DM;

std::vector<double> flat(const DM& x) { return std::vector<double>(DM::densify(x).nonzeros()); }

class SymbolicParameters : public ::testing::TestWithParam<test::RobotCase> {};

TEST_P(SymbolicParameters, AtTheUrdfParametersEqualTheFunctionsWithout) {
  const Model model = test::load(GetParam());
  // the function options of the kinds that take them: a wrench at the last link; a 3d contact
  // there where the model has the joints for it (else the contact kinds are left out)
  FunctionOptions options;
  const int last = int(model.frames.size()) - 1;
  options.fext_frames = {last};
  bool contacts = model.nv >= 6;
  try {
    if (contacts) check_contacts(model, {Contact{last, 3}});
  } catch (const std::invalid_argument&) {
    contacts = false;
  }
  if (contacts) options.contacts = {Contact{last, 3}};
  SymbolicOptions without, with;
  without.functions = with.functions = options;
  with.functions.symbolic_parameters = true;
  const SymbolicDynamics plain(model, without), parametric(model, with);
  const std::vector<double> pi = inertial_parameters(model);
  test::Sampler s(model, 61);
  for (const FunctionSpec& spec : catalogue()) {
    if (spec.per_frame) continue;
    if (spec.needs_forward_dynamics && !model.singular_joints().empty()) continue;
    if (!contacts && (spec.kind == FunctionKind::forward_dynamics_contact ||
                      spec.kind == FunctionKind::impulse_dynamics))
      continue;
    for (DerivativeForm form : {DerivativeForm::none, DerivativeForm::tangent}) {
      // derivatives: of inverse dynamics and gravity, analytical without pi, AD with it (FD's
      // AD derivatives take tens of seconds on the floating tree)
      if (form == DerivativeForm::tangent && spec.kind != FunctionKind::inverse_dynamics &&
          spec.kind != FunctionKind::gravity)
        continue;
      const FunctionName f{spec.kind, -1, form};
      const casadi::Function a = plain.function(f), b = parametric.function(f);
      const bool takes = depends_on_inertia(spec.kind);
      ASSERT_EQ(b.n_in(), a.n_in() + (takes ? 1 : 0)) << b.name();
      if (takes) {
        EXPECT_EQ(b.name_in(b.n_in() - 1), "pi");
        EXPECT_EQ(b.size1_in(b.n_in() - 1), 10 * model.nb());
      }
      std::vector<DM> args;
      for (const Argument& arg : inputs(model, f, options))
        args.push_back(
            DM::reshape(DM(arg.configuration ? s.q() : s.vector(arg.numel())), arg.rows, arg.cols));
      const std::vector<DM> want = a(args);
      if (takes) args.push_back(DM(pi));
      const std::vector<DM> got = b(args);
      // the derivative has one output more, d<out>_dpi, after the others of each output
      ASSERT_EQ(got.size(), want.size() + (takes && form != DerivativeForm::none ? 1 : 0));
      const std::size_t per = std::size_t(a.n_in());
      for (std::size_t k = 0; k < want.size(); ++k) {
        const std::size_t g = form == DerivativeForm::none ? k : k + k / per;
        const std::vector<double> x = flat(got[g]), y = flat(want[k]);
        EXPECT_LE(test::max_diff(x, y), 1e-10 * (1 + test::max_abs(y)))
            << b.name() << " output " << b.name_out(casadi_int(g));
      }
    }
  }
}

std::vector<test::RobotCase> robots() {
  std::vector<test::RobotCase> robots;
  for (const test::RobotCase& r : test::robot_cases())
    if (r.label == "ur5_mod" || r.label == "panda" || r.label == "mixed_joints_floating" ||
        r.label == "double_pendulum")
      robots.push_back(r);
  return robots;
}

INSTANTIATE_TEST_SUITE_P(Robots, SymbolicParameters, ::testing::ValuesIn(robots()),
                         [](const ::testing::TestParamInfo<test::RobotCase>& info) {
                           return info.param.label;
                         });

}  // namespace
}  // namespace casadyn

// The catalogue (catalogue/catalogue.hpp, names.hpp): the name parser, the shapes, and the
// one evaluation on double, interleaved on one Data.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "casadyn/catalogue/names.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

using test::source_path;

Model names_model() { return Model::from_file(source_path("tests/models/names.urdf")); }

TEST(FunctionNames, AmbiguousPlainNameListsEveryReading) {
  const Model model = names_model();
  const FunctionNames names(model);
  try {
    names.parse("jacobian_local_foo");
    FAIL() << "jacobian_local_foo reads two ways and must be refused";
  } catch (const FunctionNameError& e) {
    std::vector<std::string> readings = e.readings();
    std::sort(readings.begin(), readings.end());
    EXPECT_EQ(readings, (std::vector<std::string>{"jacobian:local_foo", "jacobian_local:foo"}));
    EXPECT_NE(std::string(e.what()).find("jacobian_local:foo"), std::string::npos);
  }
  EXPECT_THROW(names.parse("pose_tool_derivatives"),
               FunctionNameError);  // pose:tool_derivatives too
}

TEST(FunctionNames, SpellingsReadOneWay) {
  const Model model = names_model();
  const FunctionNames names(model);
  const FunctionName world = names.parse("jacobian:local_foo");
  EXPECT_EQ(world.kind, FunctionKind::jacobian);
  EXPECT_EQ(world.frame, model.frame_index("local_foo"));
  const FunctionName local = names.parse("jacobian_local:foo");
  EXPECT_EQ(local.kind, FunctionKind::jacobian_local);
  EXPECT_EQ(local.frame, model.frame_index("foo"));
  EXPECT_EQ(names.parse("inverse_dynamics:derivatives"),
            (FunctionName{FunctionKind::inverse_dynamics, -1, DerivativeForm::tangent}));
  EXPECT_EQ(names.parse("pose:tool:derivatives_raw"),
            (FunctionName{FunctionKind::pose, model.frame_index("tool"), DerivativeForm::raw}));
  EXPECT_EQ(names.parse("pose:tool_derivatives").frame, model.frame_index("tool_derivatives"));
  EXPECT_THROW(names.parse("pose:no_such_link"), FunctionNameError);
  EXPECT_THROW(names.parse("inverse_dynamics:tool"), FunctionNameError);  // takes no frame
  EXPECT_THROW(names.parse("no_such_kind:tool"), FunctionNameError);
  EXPECT_THROW(names.parse("jacobian_nothing"), FunctionNameError);
}

TEST(FunctionNames, EveryFunctionRoundTrips) {
  const Model model = names_model();
  const FunctionNames names(model);
  int ambiguous = 0;
  for (const FunctionSpec& s : catalogue())
    for (int frame = s.per_frame ? 0 : -1; frame < (s.per_frame ? int(model.frames.size()) : 0);
         ++frame)
      for (DerivativeForm form :
           {DerivativeForm::none, DerivativeForm::tangent, DerivativeForm::raw}) {
        const FunctionName f{s.kind, frame, form};
        EXPECT_EQ(names.parse(names.spelled(f)), f) << names.spelled(f);
        try {
          EXPECT_EQ(names.parse(names.plain(f)), f) << names.plain(f);
        } catch (const FunctionNameError& e) {  // then the spelling is among the readings
          ++ambiguous;
          const auto& r = e.readings();
          EXPECT_NE(std::find(r.begin(), r.end(), names.spelled(f)), r.end()) << e.what();
        }
      }
  EXPECT_GT(ambiguous, 0);  // the model is made to have some
}

TEST(FunctionNames, CollidingIdentifiersGetSuffixes) {
  const Model model = names_model();
  const FunctionNames names(model);
  EXPECT_EQ(names.identifiers().at(std::size_t(model.frame_index("a-b"))), "a_b");
  EXPECT_EQ(names.identifiers().at(std::size_t(model.frame_index("a_b"))), "a_b_2");
  EXPECT_EQ(names.parse("pose_a_b_2").frame, model.frame_index("a_b"));
  EXPECT_EQ(c_identifier("a-b.c d"), "a_b_c_d");
  EXPECT_EQ(robot_identifier("2dof"), "robot_2dof");
}

// Every function of the catalogue on this model, with inputs drawn by the sampler; wrenches
// at the first and the last frame for the *_fext_frames functions, and a 3d contact at a frame
// of the last body for the contact functions (left out where that is rank-deficient).
struct Call {
  FunctionName f;
  std::vector<std::vector<double>> in;
};

FunctionOptions call_options(const Model& model) {
  FunctionOptions options;
  options.fext_frames = {0, int(model.frames.size()) - 1};
  for (int frame = int(model.frames.size()) - 1; frame >= 0; --frame)
    if (model.frames[std::size_t(frame)].body == model.nb() - 1) {
      options.contacts = {{frame, 3}};
      break;
    }
  try {
    check_contacts(model, options.contacts);
  } catch (const std::invalid_argument&) {
    options.contacts.clear();
  }
  return options;
}

std::vector<Call> every_call(const Model& model, test::Sampler& sampler) {
  std::vector<Call> calls;
  for (const FunctionSpec& s : catalogue()) {
    if (s.needs_forward_dynamics && !model.singular_joints().empty()) continue;
    const int frames = s.per_frame ? int(model.frames.size()) : 1;
    for (int frame = 0; frame < frames; frame += std::max(1, frames / 3)) {
      Call c{{s.kind, s.per_frame ? frame : -1, DerivativeForm::none}, {}};
      try {
        check_options(c.f, call_options(model));
      } catch (const std::invalid_argument&) {
        continue;  // no contact for this model
      }
      for (const Argument& arg : inputs(model, c.f, call_options(model)))
        c.in.push_back(arg.configuration ? sampler.q() : sampler.vector(arg.numel()));
      calls.push_back(std::move(c));
    }
  }
  return calls;
}

class CatalogueOnRobots : public ::testing::TestWithParam<test::RobotCase> {};

TEST_P(CatalogueOnRobots, OutputsHaveTheirShapes) {
  const Model model = test::load(GetParam());
  test::Sampler sampler(model, 11);
  Data<double> data(model);
  std::vector<std::vector<double>> out;
  for (const Call& c : every_call(model, sampler)) {
    evaluate(model, data, c.f, c.in, out, call_options(model));
    const std::vector<Argument> outs = outputs(model, c.f, call_options(model));
    ASSERT_EQ(out.size(), outs.size());
    for (std::size_t k = 0; k < outs.size(); ++k) EXPECT_EQ(int(out[k].size()), outs[k].numel());
  }
}

// One Data through every function in a shuffled order, twice: each result equals that of a
// fresh Data (no function reads what another left in a buffer).
TEST_P(CatalogueOnRobots, InterleavedOnOneDataEqualsFreshData) {
  const Model model = test::load(GetParam());
  test::Sampler sampler(model, 12);
  std::vector<Call> calls = every_call(model, sampler);
  std::mt19937 shuffle(13);
  Data<double> shared(model);
  std::vector<std::vector<double>> got, want;
  for (int round = 0; round < 2; ++round) {
    std::shuffle(calls.begin(), calls.end(), shuffle);
    for (const Call& c : calls) {
      evaluate(model, shared, c.f, c.in, got, call_options(model));
      Data<double> fresh(model);
      evaluate(model, fresh, c.f, c.in, want, call_options(model));
      const FunctionNames names(model);
      for (std::size_t k = 0; k < want.size(); ++k)
        EXPECT_EQ(got[k], want[k]) << names.spelled(c.f);
    }
  }
}

// The L^T D L solve after crba and ltdl_factor is the same with coriolis_matrix in between
// (data.C and data.ltdl are separate buffers).
TEST_P(CatalogueOnRobots, CoriolisMatrixBetweenFactorAndSolveChangesNothing) {
  const Model model = test::load(GetParam());
  if (!model.singular_joints().empty()) GTEST_SKIP() << "singular forward dynamics";
  test::Sampler sampler(model, 14);
  const std::vector<double> q = sampler.q(), v = sampler.v(), b = sampler.tau();
  Data<double> data(model);
  crba(model, data, q);
  ltdl_factor(model, data);
  std::vector<double> alone = b, interleaved = b;
  ltdl_solve(model, data, alone.data());
  coriolis_matrix(model, data, q, v);
  ltdl_solve(model, data, interleaved.data());
  EXPECT_EQ(alone, interleaved);
}

std::string label(const ::testing::TestParamInfo<test::RobotCase>& info) {
  return info.param.label;
}

INSTANTIATE_TEST_SUITE_P(Robots, CatalogueOnRobots, ::testing::ValuesIn(test::robot_cases()),
                         label);

}  // namespace
}  // namespace casadyn

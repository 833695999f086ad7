// libFuzzer target: any bytes through the URDF reader and the model builder, then one
// numeric RNEA, CRBA and ABA at q = 0 on small models. The reader and the builder may only
// throw their documented exception types; anything else (another exception, a crash, a
// sanitizer report, a leak) is a bug. Built and run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/model/model.hpp"
#include "casadyn/urdf/urdf.hpp"

namespace {

constexpr int kMaxBodiesForDynamics = 200;

// q = 0 with unit quaternions (w = 1) for floating joints, so that q is a valid configuration.
std::vector<double> zero_configuration(const casadyn::Model& model) {
  std::vector<double> q(model.nq, 0.0);
  for (const casadyn::Body& body : model.bodies)
    if (body.joint.kind == casadyn::JointKind::floating) q[body.joint.idx_q + 6] = 1.0;
  return q;
}

void run_dynamics(const casadyn::Model& model) {
  casadyn::Data<double> data(model);
  const std::vector<double> q = zero_configuration(model);
  const std::vector<double> v(model.nv, 0.1), a(model.nv, 1.0);
  const std::vector<double> tau = casadyn::rnea(model, data, q, v, a);
  casadyn::crba(model, data, q);
  casadyn::aba(model, data, q, v, tau);
}

void run(const std::string& text, bool floating, bool strict) {
  casadyn::urdf::ReadOptions read;
  read.strict = strict;
  const casadyn::urdf::Robot robot = casadyn::urdf::read_string(text, read, "fuzz.urdf");
  casadyn::ModelOptions options;
  options.floating_base = floating;
  options.strict = strict;
  const casadyn::Model model = casadyn::Model::from_urdf(robot, options);
  if (model.nb() <= kMaxBodiesForDynamics) run_dynamics(model);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  // The input's length picks the options (a flag byte in front would break every seed's
  // XML), so one corpus covers fixed and floating base, strict and not.
  const std::size_t flags = size % 4;
  const std::string text(reinterpret_cast<const char*>(bytes), size);
  try {
    run(text, flags & 1, flags & 2);
  } catch (const casadyn::urdf::ParseError&) {
  } catch (const casadyn::ModelError&) {
  } catch (const casadyn::NumericError&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "undocumented exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

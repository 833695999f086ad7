// libFuzzer target: any bytes through the MJCF reader (includes, defaults, the compiler step)
// and Model::from_mjcf, then one numeric RNEA, CRBA and ABA at qpos0's kind of configuration on
// small models. The reader and the builder may only throw their documented exception types;
// anything else (another exception, a crash, a sanitizer report, a leak, a hang) is a bug.
// Built and run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/mjcf/mjcf.hpp"
#include "casadyn/model/model.hpp"

namespace {

constexpr int kMaxBodiesForDynamics = 200;

// q = 0 with unit quaternions (w = 1, first for MJCF's) where a joint has one.
std::vector<double> zero_configuration(const casadyn::Model& model) {
  std::vector<double> q(model.nq, 0.0);
  for (const casadyn::Body& body : model.bodies)
    if (body.joint.kind == casadyn::JointKind::spherical) q[body.joint.idx_q] = 1.0;
  return q;
}

void run(const std::string& text, bool strict) {
  casadyn::mjcf::ReadOptions read;
  read.strict = strict;
  // Includes resolve against the seeds' folder, so that the seeds' includes are found.
  const casadyn::mjcf::Model description =
      casadyn::mjcf::read_string(text, read, "fuzz.xml", FUZZ_MJCF_DIRECTORY);
  casadyn::ModelOptions options;
  options.strict = strict;
  const casadyn::Model model = casadyn::Model::from_mjcf(description, options);
  if (model.nb() > kMaxBodiesForDynamics) return;
  casadyn::Data<double> data(model);
  const std::vector<double> q = zero_configuration(model);
  const std::vector<double> v(model.nv, 0.1), a(model.nv, 1.0);
  const std::vector<double> tau = casadyn::rnea(model, data, q, v, a);
  casadyn::crba(model, data, q);
  casadyn::aba(model, data, q, v, tau);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  // The input's length picks strict or not (a flag byte in front would break every seed).
  const std::string text(reinterpret_cast<const char*>(bytes), size);
  try {
    run(text, size % 2 == 1);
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

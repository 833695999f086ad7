// libFuzzer target: any bytes through the URDF reader and the model builder, then one
// numeric RNEA, CRBA and ABA at q = 0 on small models. The reader and the builder may only
// throw their documented exception types; anything else (another exception, a crash, a
// sanitizer report, a leak) is a bug. Built and run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  // The input's length picks the options (a flag byte in front would break every seed's
  // XML), so one corpus covers fixed and floating base, strict and not.
  const std::size_t flags = size % 4;
  const std::string text(reinterpret_cast<const char*>(bytes), size);
  return casadyn::fuzz::guarded([&] {
    casadyn::urdf::ReadOptions read;
    read.strict = flags & 2;
    const casadyn::urdf::Robot robot = casadyn::urdf::read_string(text, read, "fuzz.urdf");
    casadyn::ModelOptions options;
    options.floating_base = flags & 1;
    options.strict = flags & 2;
    casadyn::fuzz::run_dynamics(casadyn::Model::from_urdf(robot, options));
  });
}

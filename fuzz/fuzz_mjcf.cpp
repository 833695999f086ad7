// libFuzzer target: any bytes through the MJCF reader (includes, defaults, the compiler step)
// and Model::from_mjcf, then one numeric RNEA, CRBA and ABA at q = 0 (unit quaternions) on
// small models. The reader and the builder may only throw their documented exception types;
// anything else (another exception, a crash, a sanitizer report, a leak, a hang) is a bug.
// Built and run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "casadyn/mjcf/mjcf.hpp"
#include "fuzz_run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  // The input's length picks strict or not (a flag byte in front would break every seed).
  const std::string text(reinterpret_cast<const char*>(bytes), size);
  return casadyn::fuzz::guarded([&] {
    casadyn::mjcf::ReadOptions read;
    read.strict = size % 2 == 1;
    // Includes resolve against the seeds' folder, so that the seeds' includes are found.
    const casadyn::mjcf::Model description =
        casadyn::mjcf::read_string(text, read, "fuzz.xml", FUZZ_MJCF_DIRECTORY);
    casadyn::ModelOptions options;
    options.strict = read.strict;
    casadyn::fuzz::run_dynamics(casadyn::Model::from_mjcf(description, options));
  });
}

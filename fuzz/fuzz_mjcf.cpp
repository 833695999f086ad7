// libFuzzer target: any bytes through the MJCF reader (includes, defaults, the compiler step).
// The reader may only throw its documented exception type; anything else (another exception,
// a crash, a sanitizer report, a leak, a hang) is a bug. Built and run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "casadyn/mjcf/mjcf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  // The input's length picks strict or not (a flag byte in front would break every seed).
  const std::string text(reinterpret_cast<const char*>(bytes), size);
  casadyn::mjcf::ReadOptions options;
  options.strict = size % 2 == 1;
  try {
    // Includes resolve against the seeds' folder, so that the seeds' includes are found.
    casadyn::mjcf::read_string(text, options, "fuzz.xml", FUZZ_MJCF_DIRECTORY);
  } catch (const casadyn::urdf::ParseError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "undocumented exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

#include "casadyn/codegen/compile_policy.hpp"

#include <algorithm>
#include <sstream>

namespace casadyn {

std::string with_optimisation(const std::string& cflags, const std::string& level) {
  std::istringstream in(cflags);
  std::string word, out;
  while (in >> word)
    if (word.rfind("-O", 0) != 0) out += word + " ";
  return out + level;
}

bool uses_target_clones(const casadi::Function& f, const std::string& cflags,
                        const CompilePolicy& policy) {
  return !policy.target_clones.empty() && policy.march.empty() && !policy.clang &&
         cflags.find("-O0") == std::string::npos &&
         code_size(f).largest_instructions <= policy.target_clones_up_to;
}

std::string with_target_clones(const std::string& c_source, const std::string& clones) {
  std::string targets;  // "arch=x86-64-v3", "default"
  std::istringstream list(clones);
  for (std::string t; std::getline(list, t, ',');)
    if (!t.empty()) targets += (targets.empty() ? "\"" : ", \"") + t + "\"";
  const std::string preamble =
      "/* casadyn: each function body compiled for " + clones +
      ", the CPU choosing at load time (GCC's target_clones) */\n"
      "#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && __GNUC__ >= 11\n"
      "#define CASADYN_TARGET_CLONES __attribute__((target_clones(" +
      targets +
      ")))\n"
      "#else\n"
      "#define CASADYN_TARGET_CLONES\n"
      "#endif\n";
  // CasADi's function bodies start a line "static int casadi_f<N>(" (its helpers are
  // casadi_<name>, without a number). A scan, not std::regex: the sources of the large
  // derivatives are tens of megabytes.
  const std::string start = "static int casadi_f";
  std::string out = preamble;
  out.reserve(preamble.size() + c_source.size() + 4096);
  std::size_t line = 0;
  while (line < c_source.size()) {
    std::size_t end = c_source.find('\n', line);
    end = end == std::string::npos ? c_source.size() : end + 1;
    if (c_source.compare(line, start.size(), start) == 0) {
      std::size_t k = line + start.size();
      while (k < end && c_source[k] >= '0' && c_source[k] <= '9') ++k;
      if (k > line + start.size() && k < end && c_source[k] == '(') out += "CASADYN_TARGET_CLONES ";
    }
    out.append(c_source, line, end - line);
    line = end;
  }
  return out;
}

std::string with_inline_trigonometry(const std::string& c_source) {
  // Our own, not libm's (see compile_policy.hpp): GCC does not inline libm's sin and cos, and
  // the call costs more than the polynomial, mostly in the registers it spills.
  static const char* const kTrigonometry =
      R"(/* casadyn: sin and cos inline (docs/generate.md "Trigonometry") */
static inline double casadyn_sin_cos(double x, int cosine) {
  if (!(x > -1e5 && x < 1e5)) return cosine ? cos(x) : sin(x);
  const long k = (long)(x * 0.6366197723675814 + (x < 0 ? -0.5 : 0.5));
  const double kd = (double)k;
  const double r = ((x - kd * 1.5707963267341256) - kd * 6.077100506303966e-11) -
                   kd * 2.0222662487959506e-21;
  const double z = r * r;
  const double s = r + r * z * (-1.0 / 6 + z * (1.0 / 120 + z * (-1.0 / 5040 +
      z * (1.0 / 362880 + z * (-1.0 / 39916800 + z * (1.0 / 6227020800.0 +
      z * (-1.0 / 1307674368000.0)))))));
  const double c = 1.0 + z * (-0.5 + z * (1.0 / 24 + z * (-1.0 / 720 + z * (1.0 / 40320 +
      z * (-1.0 / 3628800 + z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0 +
      z * (1.0 / 20922789888000.0))))))));
  const long quadrant = k + cosine;
  const double value = (quadrant & 1) ? c : s;
  return (quadrant & 2) ? -value : value;
}
#define sin(x) casadyn_sin_cos((x), 0)
#define cos(x) casadyn_sin_cos((x), 1)
)";
  const std::string include = "#include <math.h>\n";
  const std::size_t at = c_source.find(include);
  if (at == std::string::npos) return c_source;
  std::string out = c_source;
  out.insert(at + include.size(), kTrigonometry);
  return out;
}

bool is_clang(const std::string& compiler_version) {
  return compiler_version.find("clang") != std::string::npos;
}

namespace {

// The flags by the policy's levels, before -march.
std::string leveled_cflags(const casadi::Function& f, const CompilePolicy& policy) {
  if (!policy.lower_optimisation_for_large) return policy.cflags;
  const CodeSize size = code_size(f);
  const long long n = size.largest_instructions;
  if (policy.clang) {
    if (n > policy.clang_o0_above) return with_optimisation(policy.cflags, "-O0");
    if (n > policy.clang_o2_above) return with_optimisation(policy.cflags, "-O2");
    return policy.cflags;
  }
  const std::string cflags = policy.gcc_flags.empty() || !f.is_a("SXFunction")
                                 ? policy.cflags
                                 : policy.cflags + " " + policy.gcc_flags;
  if (n > policy.o0_above || size.largest_output_entries > policy.o0_outputs_above)
    return with_optimisation(cflags, "-O0");
  if (n > policy.o1_above) return with_optimisation(cflags, policy.o1_level);
  return cflags;
}

}  // namespace

std::string function_cflags(const casadi::Function& f, const CompilePolicy& policy) {
  const std::string cflags = leveled_cflags(f, policy);
  return policy.march.empty() ? cflags : cflags + " -march=" + policy.march;
}

}  // namespace casadyn

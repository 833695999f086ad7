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
  if (n > policy.o1_above) return with_optimisation(cflags, "-O1");
  return cflags;
}

}  // namespace

std::string function_cflags(const casadi::Function& f, const CompilePolicy& policy) {
  const std::string cflags = leveled_cflags(f, policy);
  return policy.march.empty() ? cflags : cflags + " -march=" + policy.march;
}

}  // namespace casadyn

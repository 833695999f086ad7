#include "casadyn/codegen/compile_policy.hpp"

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

std::string function_cflags(const casadi::Function& f, const CompilePolicy& policy) {
  if (!policy.lower_optimisation_for_large) return policy.cflags;
  if (policy.clang) {
    if (f.n_instructions() > policy.clang_o0_above) return with_optimisation(policy.cflags, "-O0");
    if (f.n_instructions() > policy.clang_o2_above) return with_optimisation(policy.cflags, "-O2");
    return policy.cflags;
  }
  casadi_int output_entries = 0;
  for (casadi_int o = 0; o < f.n_out(); ++o) output_entries += f.nnz_out(o);
  if (f.n_instructions() > policy.o0_above || output_entries > policy.o0_outputs_above)
    return with_optimisation(policy.cflags, "-O0");
  if (f.n_instructions() > policy.o1_above) return with_optimisation(policy.cflags, "-O1");
  return policy.cflags;
}

}  // namespace casadyn

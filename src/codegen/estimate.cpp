#include "estimate.hpp"

#include <cstdio>

#include "casadyn/codegen/codegen.hpp"
#include "casadyn/symbolic/dynamics.hpp"

namespace casadyn {

namespace codegen {

double estimate(const Model& model, const TreeSize& t, const FunctionName& name, bool analytical) {
  const FunctionSpec& s = name.spec();
  const EstimateTerms e = s.estimate(t, name);
  if (name.derivative == DerivativeForm::none) return e.f;
  if (analytical && has_analytical_derivatives(model, name))
    return s.analytical_estimate(t, e.f, solves_by_kernel(model, name));
  return e.f +
         e.ratio * e.f * e.inputs;  // CasADi's AD, fitted on UR5, Panda, a 30-DOF chain, Talos
}

std::string limit_message(const std::string& amount, long long limit) {
  return "the functions asked for would be " + amount + " instructions (limit " +
         std::to_string(limit) +
         "): the C code would take too long to compile; lift the limit with --max-instructions N "
         "(0: no limit), or ask for fewer functions/derivatives";
}

std::string about(double instructions) {
  char g[32], n[64];
  std::snprintf(g, sizeof g, "%.3g", instructions);
  std::snprintf(n, sizeof n, "about %.0f", std::stod(g));
  return n;
}

}  // namespace codegen

double estimate_instructions(const Model& model, const FunctionName& f, bool analytical) {
  return codegen::estimate(model, TreeSize(model), f, analytical);
}

}  // namespace casadyn

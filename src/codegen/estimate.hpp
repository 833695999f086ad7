// The resource limit's estimate (docs/generate.md "Resource limits"): a function's
// n_instructions from the model's size alone, before anything is built.
#pragma once

#include <string>
#include <vector>

#include "casadyn/catalogue/catalogue.hpp"

namespace casadyn::codegen {

// The model's size as the estimator uses it: depth[i] is the number of velocity coordinates on
// the path from the world to body i, own joint included.
struct TreeSize {
  explicit TreeSize(const Model& model);
  double nv = 0, nq = 0, nb = 0;
  double sum_depth = 0;     // sum over bodies of depth (mass_matrix, coriolis_matrix work)
  double mass_entries = 0;  // structural non-zeros of the mass matrix
  double sum_depth2 = 0;    // sum of depth^2 (the Cholesky factorisation of forward_dynamics_crba)
  std::vector<double> depth;
};

// analytical: the derivatives method is (DerivativesMethod::analytical)
double estimate(const Model& model, const TreeSize& tree, const FunctionName& f, bool analytical);

// "the functions asked for would be <amount> instructions (limit N): ..."; `amount`: "about
// 1960000" (the estimate) or "at least 1318" (the functions built so far).
std::string limit_message(const std::string& amount, long long limit);
// Three significant digits, written out: "about 1960000".
std::string about(double instructions);

}  // namespace casadyn::codegen

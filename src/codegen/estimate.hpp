// The resource limit's estimate (docs/generate.md "Resource limits"): a function's
// n_instructions from the model's size alone, before anything is built.
#pragma once

#include <string>
#include <vector>

#include "casadyn/catalogue/catalogue.hpp"

namespace casadyn::codegen {

// Its row's estimate (catalogue/table.hxx); with `analytical` (DerivativesMethod::analytical)
// a derivative's by the analytical algorithms where f has them, else by CasADi's AD.
double estimate(const Model& model, const TreeSize& tree, const FunctionName& f, bool analytical);

// "the functions asked for would be <amount> instructions (limit N): ..."; `amount`: "about
// 1960000" (the estimate) or "at least 1318" (the functions built so far).
std::string limit_message(const std::string& amount, long long limit);
// Three significant digits, written out: "about 1960000".
std::string about(double instructions);

}  // namespace casadyn::codegen

// The catalogue's evaluation on double, compiled once.
#include "casadyn/catalogue/derivatives.hxx"
#include "casadyn/catalogue/evaluate.hxx"

namespace casadyn {
template void evaluate(const Model&, Data<double>&, const FunctionName&,
                       const std::vector<Vector<double>>&, std::vector<Vector<double>>&,
                       const FunctionOptions&);
template void evaluate_derivatives(const Model&, Data<double>&, const FunctionName&,
                                   const std::vector<Vector<double>>&,
                                   std::vector<Vector<double>>&);
}  // namespace casadyn

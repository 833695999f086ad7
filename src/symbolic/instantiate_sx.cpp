// The algorithms and the catalogue's evaluation on casadi::SX, compiled once.
#include "casadyn/algorithms/algorithms_impl.hpp"
#include "casadyn/catalogue/derivatives.hxx"
#include "casadyn/catalogue/evaluate.hxx"
#include "casadyn/symbolic/casadi_scalar.hpp"

namespace casadyn {
CASADYN_ALGORITHMS(, casadi::SX)
template const std::vector<CatalogueEntry<casadi::SX>>& catalogue_entries();
template void evaluate(const Model&, Data<casadi::SX>&, const FunctionName&,
                       const std::vector<Vector<casadi::SX>>&, std::vector<Vector<casadi::SX>>&,
                       const FunctionOptions&);
template void evaluate_derivatives(const Model&, Data<casadi::SX>&, const FunctionName&,
                                   const std::vector<Vector<casadi::SX>>&,
                                   std::vector<Vector<casadi::SX>>&);
template void forward_dynamics_derivative_columns(const Model&, Data<casadi::SX>&,
                                                  const FunctionName&,
                                                  const std::vector<Vector<casadi::SX>>&,
                                                  std::vector<Vector<casadi::SX>>&);
}  // namespace casadyn

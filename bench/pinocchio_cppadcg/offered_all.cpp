#include "functions.hpp"

namespace casadyn::bench::pinocchio_cppadcg {

const std::vector<Offered>& offered() {
  static const std::vector<Offered> all = {
      {"inverse_dynamics", inverse_dynamics, inverse_dynamics_reference},
      {"forward_dynamics", forward_dynamics, forward_dynamics_reference},
      {"mass_matrix", mass_matrix, mass_matrix_reference},
      {"inverse_dynamics_derivatives", inverse_dynamics_derivatives,
       inverse_dynamics_derivatives_reference},
      {"forward_dynamics_derivatives", forward_dynamics_derivatives,
       forward_dynamics_derivatives_reference}};
  return all;
}

}  // namespace casadyn::bench::pinocchio_cppadcg

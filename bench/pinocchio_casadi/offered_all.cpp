#include "functions.hpp"

namespace casadyn::bench::pinocchio_casadi {

const std::vector<Offered>& offered() {
  static const std::vector<Offered> all = {
      {"inverse_dynamics", inverse_dynamics},
      {"forward_dynamics", forward_dynamics},
      {"mass_matrix", mass_matrix},
      {"inverse_dynamics_derivatives", inverse_dynamics_derivatives},
      {"forward_dynamics_derivatives", forward_dynamics_derivatives}};
  return all;
}

}  // namespace casadyn::bench::pinocchio_casadi

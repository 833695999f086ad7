// CASADYN_BENCH_PINOCCHIO_CASADI=SMOKE (bench/CMakeLists.txt): inverse_dynamics only; the
// worker reports the others as not built.
#include "functions.hpp"

namespace casadyn::bench::pinocchio_casadi {

const std::vector<Offered>& offered() {
  static const std::vector<Offered> smoke = {{"inverse_dynamics", inverse_dynamics},
                                             {"forward_dynamics", nullptr},
                                             {"mass_matrix", nullptr},
                                             {"inverse_dynamics_derivatives", nullptr},
                                             {"forward_dynamics_derivatives", nullptr}};
  return smoke;
}

}  // namespace casadyn::bench::pinocchio_casadi

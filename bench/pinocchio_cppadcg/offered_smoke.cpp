// CASADYN_BENCH_PINOCCHIO_CPPADCG=SMOKE (bench/CMakeLists.txt): inverse_dynamics only; the
// worker reports the others as not built.
#include "functions.hpp"

namespace casadyn::bench::pinocchio_cppadcg {

const std::vector<Offered>& offered() {
  static const std::vector<Offered> smoke = {
      {"inverse_dynamics", inverse_dynamics, inverse_dynamics_reference},
      {"forward_dynamics", nullptr, nullptr},
      {"mass_matrix", nullptr, nullptr},
      {"inverse_dynamics_derivatives", nullptr, nullptr},
      {"forward_dynamics_derivatives", nullptr, nullptr}};
  return smoke;
}

}  // namespace casadyn::bench::pinocchio_cppadcg

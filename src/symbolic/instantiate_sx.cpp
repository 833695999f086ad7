// The algorithms on casadi::SX, compiled once.
#include "casadyn/algorithms/algorithms_impl.hpp"
#include "casadyn/symbolic/casadi_scalar.hpp"

namespace casadyn {
CASADYN_ALGORITHMS(, casadi::SX)
}  // namespace casadyn

// The algorithms on double, compiled once.
#include "casadyn/algorithms/algorithms_impl.hpp"

namespace casadyn {
CASADYN_ALGORITHMS(, double)
}  // namespace casadyn

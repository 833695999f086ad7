// Layer 6: the size of a casadi::Function's code, for the symbolic choices (derivative symbols)
// and the compile policy (codegen/compile_policy.hpp).
#pragma once

#include <casadi/casadi.hpp>

namespace casadyn {

// The size of f's code. For a function that calls others (forward dynamics' derivatives with
// a solve kernel, SymbolicDynamics), n_nodes and n_instructions are summed over f and each
// distinct SX or MX function it calls, each once: the size of the code, not of the work of a
// call (a kernel mapped over 100 columns counts once). Each becomes its own C function, and
// GCC's time grows with the longest: largest_instructions and largest_output_entries are
// those of the largest SX function (for an SX function, its own).
struct CodeSize {
  long long n_nodes = 0, n_instructions = 0;
  long long largest_instructions = 0, largest_output_entries = 0;
};
CodeSize code_size(const casadi::Function& f);

}  // namespace casadyn

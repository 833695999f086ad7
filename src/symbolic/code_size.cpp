#include "casadyn/symbolic/code_size.hpp"

#include <algorithm>

namespace casadyn {

CodeSize code_size(const casadi::Function& f) {
  CodeSize size;
  std::vector<casadi::Function> all{f};
  for (const casadi::Function& g : f.find_functions()) all.push_back(g);
  for (const casadi::Function& g : all) {
    const bool sx = g.is_a("SXFunction");
    if (!sx && !g.is_a("MXFunction")) continue;  // a Map: the loop over its function's calls
    size.n_nodes += g.n_nodes();
    size.n_instructions += g.n_instructions();
    if (!sx) continue;  // MX instructions are calls, copies and loops
    long long entries = 0;
    for (casadi_int o = 0; o < g.n_out(); ++o) entries += g.nnz_out(o);
    size.largest_instructions = std::max(size.largest_instructions, (long long)g.n_instructions());
    size.largest_output_entries = std::max(size.largest_output_entries, entries);
  }
  return size;
}

}  // namespace casadyn

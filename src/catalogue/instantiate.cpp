// The catalogue's table and evaluation on double, compiled once.
#include "casadyn/catalogue/derivatives.hxx"
#include "casadyn/catalogue/evaluate.hxx"

namespace casadyn {

const std::vector<FunctionSpec>& catalogue() {
  static const std::vector<FunctionSpec> specs = [] {
    std::vector<FunctionSpec> out;
    for (const CatalogueEntry<double>& entry : catalogue_entries<double>())
      out.push_back(entry.spec);
    return out;
  }();
  return specs;
}

template const std::vector<CatalogueEntry<double>>& catalogue_entries();
template void evaluate(const Model&, Data<double>&, const FunctionName&,
                       const std::vector<Vector<double>>&, std::vector<Vector<double>>&,
                       const FunctionOptions&);
template void evaluate_derivatives(const Model&, Data<double>&, const FunctionName&,
                                   const std::vector<Vector<double>>&,
                                   std::vector<Vector<double>>&);
}  // namespace casadyn

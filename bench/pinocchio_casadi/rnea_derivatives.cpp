#include <pinocchio/algorithm/rnea-derivatives.hpp>

#include "sx.hpp"

namespace casadyn::bench::pinocchio_casadi {

casadi::Function inverse_dynamics_derivatives(const pinocchio::Model& model) {
  const ADModel m = model.cast<SX>();
  ADData data(m);
  const Input q("q", m.nq), v("v", m.nv), a("a", m.nv);
  pinocchio::computeRNEADerivatives(m, data, q.eigen, v.eigen, a.eigen);
  const ADMatrix dq = data.dtau_dq, dv = data.dtau_dv, M = symmetric(data.M);
  return make("inverse_dynamics_derivatives", {&q, &v, &a}, {"q", "v", "a"},
              {to_sx(dq), to_sx(dv), to_sx(M)}, {"dtau_dq", "dtau_dv", "dtau_da"});
}

}  // namespace casadyn::bench::pinocchio_casadi

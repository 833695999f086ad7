#include <pinocchio/algorithm/rnea.hpp>

#include "sx.hpp"

namespace casadyn::bench::pinocchio_casadi {

casadi::Function inverse_dynamics(const pinocchio::Model& model) {
  const ADModel m = model.cast<SX>();
  ADData data(m);
  const Input q("q", m.nq), v("v", m.nv), a("a", m.nv);
  const ADMatrix tau = pinocchio::rnea(m, data, q.eigen, v.eigen, a.eigen);
  return make("inverse_dynamics", {&q, &v, &a}, {"q", "v", "a"}, {to_sx(tau)}, {"tau"});
}

}  // namespace casadyn::bench::pinocchio_casadi

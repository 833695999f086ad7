#include <pinocchio/algorithm/aba.hpp>

#include "sx.hpp"

namespace casadyn::bench::pinocchio_casadi {

casadi::Function forward_dynamics(const pinocchio::Model& model) {
  const ADModel m = model.cast<SX>();
  ADData data(m);
  const Input q("q", m.nq), v("v", m.nv), tau("tau", m.nv);
  const ADMatrix a = pinocchio::aba(m, data, q.eigen, v.eigen, tau.eigen);
  return make("forward_dynamics", {&q, &v, &tau}, {"q", "v", "tau"}, {to_sx(a)}, {"a"});
}

}  // namespace casadyn::bench::pinocchio_casadi

#include <pinocchio/algorithm/aba-derivatives.hpp>

#include "sx.hpp"

namespace casadyn::bench::pinocchio_casadi {

casadi::Function forward_dynamics_derivatives(const pinocchio::Model& model) {
  const ADModel m = model.cast<SX>();
  ADData data(m);
  const Input q("q", m.nq), v("v", m.nv), tau("tau", m.nv);
  pinocchio::computeABADerivatives(m, data, q.eigen, v.eigen, tau.eigen);
  const ADMatrix dq = data.ddq_dq, dv = data.ddq_dv, Minv = symmetric(data.Minv);
  return make("forward_dynamics_derivatives", {&q, &v, &tau}, {"q", "v", "tau"},
              {to_sx(dq), to_sx(dv), to_sx(Minv)}, {"da_dq", "da_dv", "da_dtau"});
}

}  // namespace casadyn::bench::pinocchio_casadi

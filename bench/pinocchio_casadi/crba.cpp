#include <pinocchio/algorithm/crba.hpp>

#include "sx.hpp"

namespace casadyn::bench::pinocchio_casadi {

casadi::Function mass_matrix(const pinocchio::Model& model) {
  const ADModel m = model.cast<SX>();
  ADData data(m);
  const Input q("q", m.nq);
  const ADMatrix M = symmetric(pinocchio::crba(m, data, q.eigen));
  return make("mass_matrix", {&q}, {"q"}, {to_sx(M)}, {"M"});
}

}  // namespace casadyn::bench::pinocchio_casadi

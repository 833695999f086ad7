#include <pinocchio/algorithm/aba.hpp>

#include "codegen.hpp"

namespace casadyn::bench::pinocchio_cppadcg {

std::string forward_dynamics(const pinocchio::Model& model, const std::string& function,
                             const std::string& library, const std::vector<std::string>& flags) {
  return compile<pinocchio::CodeGenABA<double>>(model, function, library, flags);
}

Eigen::VectorXd forward_dynamics_reference(const pinocchio::Model& model, pinocchio::Data& data,
                                           const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                           const Eigen::VectorXd& u) {
  return pinocchio::aba(model, data, q, v, u);
}

}  // namespace casadyn::bench::pinocchio_cppadcg

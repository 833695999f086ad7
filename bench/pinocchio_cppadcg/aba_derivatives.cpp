#include <pinocchio/algorithm/aba-derivatives.hpp>

#include "codegen.hpp"

namespace casadyn::bench::pinocchio_cppadcg {

std::string forward_dynamics_derivatives(const pinocchio::Model& model, const std::string& function,
                                         const std::string& library,
                                         const std::vector<std::string>& flags) {
  return compile<pinocchio::CodeGenABADerivatives<double>>(model, function, library, flags);
}

Eigen::VectorXd forward_dynamics_derivatives_reference(const pinocchio::Model& model,
                                                       pinocchio::Data& data,
                                                       const Eigen::VectorXd& q,
                                                       const Eigen::VectorXd& v,
                                                       const Eigen::VectorXd& u) {
  pinocchio::computeABADerivatives(model, data, q, v, u);
  return row_major_blocks(data.ddq_dq, data.ddq_dv, data.Minv);
}

}  // namespace casadyn::bench::pinocchio_cppadcg

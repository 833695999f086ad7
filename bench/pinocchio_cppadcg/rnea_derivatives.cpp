#include <pinocchio/algorithm/rnea-derivatives.hpp>

#include "codegen.hpp"

namespace casadyn::bench::pinocchio_cppadcg {

std::string inverse_dynamics_derivatives(const pinocchio::Model& model, const std::string& function,
                                         const std::string& library,
                                         const std::vector<std::string>& flags) {
  return compile<pinocchio::CodeGenRNEADerivatives<double>>(model, function, library, flags);
}

Eigen::VectorXd inverse_dynamics_derivatives_reference(const pinocchio::Model& model,
                                                       pinocchio::Data& data,
                                                       const Eigen::VectorXd& q,
                                                       const Eigen::VectorXd& v,
                                                       const Eigen::VectorXd& u) {
  pinocchio::computeRNEADerivatives(model, data, q, v, u);
  return row_major_blocks(data.dtau_dq, data.dtau_dv, data.M);
}

}  // namespace casadyn::bench::pinocchio_cppadcg

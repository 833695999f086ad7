#include <pinocchio/algorithm/crba.hpp>

#include "codegen.hpp"

namespace casadyn::bench::pinocchio_cppadcg {

std::string mass_matrix(const pinocchio::Model& model, const std::string& function,
                        const std::string& library, const std::vector<std::string>& flags) {
  return compile<pinocchio::CodeGenCRBA<double>>(model, function, library, flags);
}

Eigen::VectorXd mass_matrix_reference(const pinocchio::Model& model, pinocchio::Data& data,
                                      const Eigen::VectorXd& q, const Eigen::VectorXd&,
                                      const Eigen::VectorXd&) {
  return upper_triangle(pinocchio::crba(model, data, q));
}

}  // namespace casadyn::bench::pinocchio_cppadcg

// casadyn-bench-pinocchio-cppadcg: Pinocchio's own code generation (codegen/cppadcg-algo.hpp,
// CodeGen* on CppADCodeGen), one translation unit per algorithm so that the template-heavy
// compile runs in parallel. Each generator tapes Pinocchio's algorithm on
// CppAD::AD<CppAD::cg::CG<double>> (CppAD's tape optimised as Pinocchio does), writes its C and
// compiles it with `flags` (gcc) into a shared library in the current folder; it returns the
// library's file name. The function inside is named `function`; its input and output are
// Pinocchio's CodeGen* ones:
//
//   inverse_dynamics              x = [q, v, a]   -> tau                       CodeGenRNEA
//   forward_dynamics              x = [q, v, tau] -> a                         CodeGenABA
//   mass_matrix                   x = q           -> upper triangle of M, row by row
//                                                                              CodeGenCRBA
//   inverse_dynamics_derivatives  x = [q, v, a]   -> dtau_dq, dtau_dv, dtau_da (upper
//                                                    triangle), each row-major
//                                                    CodeGenRNEADerivatives
//   forward_dynamics_derivatives  x = [q, v, tau] -> da_dq, da_dv, da_dtau (upper
//                                                    triangle), each row-major
//                                                    CodeGenABADerivatives
//
// (the derivatives are Pinocchio's analytical tangent-space ones, taped, not CppAD's Jacobian).
#pragma once

#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include <string>
#include <vector>

namespace casadyn::bench::pinocchio_cppadcg {

using Generator = std::string (*)(const pinocchio::Model& model, const std::string& function,
                                  const std::string& library,
                                  const std::vector<std::string>& flags);

// "cppadcg-2.4.3, cppad-20250000.2": the versions these were compiled with (version.cpp).
std::string versions();

// Pinocchio's numeric values of a function at (q, v, u), in the layout its generated function
// writes (above). Each is defined beside its generator, in that algorithm's translation unit:
// instantiating Pinocchio's algorithms on double costs about 30 s of GCC CPU each, so a build
// without a generator does not pay for its reference either.
using Reference = Eigen::VectorXd (*)(const pinocchio::Model& model, pinocchio::Data& data,
                                      const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                      const Eigen::VectorXd& u);

// The five functions in this order, each with its generator and reference where this build has
// them (offered_all.cpp; offered_smoke.cpp: inverse_dynamics only, the others nullptr).
struct Offered {
  const char* name;
  Generator generate;
  Reference reference;
};
const std::vector<Offered>& offered();

std::string inverse_dynamics(const pinocchio::Model&, const std::string&, const std::string&,
                             const std::vector<std::string>&);
std::string forward_dynamics(const pinocchio::Model&, const std::string&, const std::string&,
                             const std::vector<std::string>&);
std::string mass_matrix(const pinocchio::Model&, const std::string&, const std::string&,
                        const std::vector<std::string>&);
std::string inverse_dynamics_derivatives(const pinocchio::Model&, const std::string&,
                                         const std::string&, const std::vector<std::string>&);
std::string forward_dynamics_derivatives(const pinocchio::Model&, const std::string&,
                                         const std::string&, const std::vector<std::string>&);

Eigen::VectorXd inverse_dynamics_reference(const pinocchio::Model&, pinocchio::Data&,
                                           const Eigen::VectorXd&, const Eigen::VectorXd&,
                                           const Eigen::VectorXd&);
Eigen::VectorXd forward_dynamics_reference(const pinocchio::Model&, pinocchio::Data&,
                                           const Eigen::VectorXd&, const Eigen::VectorXd&,
                                           const Eigen::VectorXd&);
Eigen::VectorXd mass_matrix_reference(const pinocchio::Model&, pinocchio::Data&,
                                      const Eigen::VectorXd&, const Eigen::VectorXd&,
                                      const Eigen::VectorXd&);
Eigen::VectorXd inverse_dynamics_derivatives_reference(const pinocchio::Model&, pinocchio::Data&,
                                                       const Eigen::VectorXd&,
                                                       const Eigen::VectorXd&,
                                                       const Eigen::VectorXd&);
Eigen::VectorXd forward_dynamics_derivatives_reference(const pinocchio::Model&, pinocchio::Data&,
                                                       const Eigen::VectorXd&,
                                                       const Eigen::VectorXd&,
                                                       const Eigen::VectorXd&);

}  // namespace casadyn::bench::pinocchio_cppadcg

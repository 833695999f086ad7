// What every generator of functions.hpp shares: tape, write and compile one CodeGen* of
// Pinocchio with chosen flags instead of its compileLib's fixed -Ofast.
#pragma once

#include <pinocchio/codegen/cppadcg-algo.hpp>

#include <string>
#include <vector>

#include "functions.hpp"

namespace casadyn::bench::pinocchio_cppadcg {

template <class CodeGen>
std::string compile(const pinocchio::Model& model, const std::string& function,
                    const std::string& library, const std::vector<std::string>& flags) {
  // dynamicLibManager_ptr is protected in Pinocchio's CodeGenBase.
  struct Compiled : CodeGen {
    using CodeGen::CodeGen;
    std::string build(const std::vector<std::string>& flags) {
      this->initLib();  // tapes the algorithm, CppAD's optimize, C sources in memory
      CppAD::cg::GccCompiler<double> compiler("/usr/bin/gcc");
      compiler.setCompileFlags(flags);  // Pinocchio's compileLib: {"-Ofast"}
      this->dynamicLibManager_ptr->createDynamicLibrary(compiler, false);
      return this->dynamicLibManager_ptr->getLibraryName() +
             CppAD::cg::system::SystemInfo<>::DYNAMIC_LIB_EXTENSION;
    }
  };
  Compiled generated(model, function, library);
  return generated.build(flags);
}

// The upper triangle of a symmetric matrix, row by row (CodeGenCRBA's output).
inline Eigen::VectorXd upper_triangle(const Eigen::MatrixXd& m) {
  Eigen::VectorXd out(m.rows() * (m.rows() + 1) / 2);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = i; j < m.cols(); ++j) out[k++] = m(i, j);
  return out;
}

// Three nv x nv blocks, each row-major (CodeGenRNEADerivatives', CodeGenABADerivatives' output).
inline Eigen::VectorXd row_major_blocks(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                        const Eigen::MatrixXd& c) {
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Index nv = a.rows();
  Eigen::VectorXd out(3 * nv * nv);
  Eigen::Map<RowMatrix>(out.data(), nv, nv) = a;
  Eigen::Map<RowMatrix>(out.data() + nv * nv, nv, nv) = b;
  Eigen::Map<RowMatrix>(out.data() + 2 * nv * nv, nv, nv) = c;
  return out;
}

}  // namespace casadyn::bench::pinocchio_cppadcg

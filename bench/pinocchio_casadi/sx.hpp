// What every builder of functions.hpp shares: the model on SX, symbolic inputs, the function.
#pragma once

#include <pinocchio/autodiff/casadi.hpp>
// autodiff/casadi.hpp first: it specialises Eigen and Pinocchio's traits for casadi::SX.
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include <string>
#include <vector>

#include "functions.hpp"

namespace casadyn::bench::pinocchio_casadi {

using SX = casadi::SX;
using ADModel = pinocchio::ModelTpl<SX>;
using ADData = pinocchio::DataTpl<SX>;
using ADVector = Eigen::Matrix<SX, Eigen::Dynamic, 1>;
using ADMatrix = Eigen::Matrix<SX, Eigen::Dynamic, Eigen::Dynamic>;

// A symbolic input: the casadi column and the same symbols as an Eigen vector.
struct Input {
  SX sx;
  ADVector eigen;
  Input(const std::string& name, int n) : sx(SX::sym(name, n)), eigen(n) {
    for (int k = 0; k < n; ++k) eigen[k] = sx(k);
  }
};

inline SX to_sx(const ADMatrix& m) {
  SX out(m.rows(), m.cols());
  pinocchio::casadi::copy(m, out);
  return out;
}

// Pinocchio fills the upper triangle of M and M^-1: the lower one mirrored.
inline ADMatrix symmetric(ADMatrix m) {
  m.triangularView<Eigen::StrictlyLower>() = m.transpose().triangularView<Eigen::StrictlyLower>();
  return m;
}

inline casadi::Function make(const std::string& name, const std::vector<const Input*>& inputs,
                             const std::vector<std::string>& input_names,
                             const std::vector<SX>& outputs,
                             const std::vector<std::string>& output_names) {
  std::vector<SX> in;
  for (const Input* x : inputs) in.push_back(x->sx);
  return casadi::Function(name, in, outputs, input_names, output_names,
                          casadi::Dict{{"cse", true}});
}

}  // namespace casadyn::bench::pinocchio_casadi

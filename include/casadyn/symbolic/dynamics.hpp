// Layer 5: the function catalogue of DESIGN.md as casadi::Functions, built by running the
// templated algorithms on casadi::SX, and their derivatives by CasADi's sparse AD.
//
//   casadyn::Model model = casadyn::Model::from_file("ur5.urdf");
//   casadyn::SymbolicDynamics dynamics(model);
//   casadi::Function id = dynamics.function("inverse_dynamics");  // tau = id(q, v, a)
#pragma once

#include <casadi/casadi.hpp>

#include <string>
#include <vector>

#include "casadyn/model/model.hpp"

namespace casadyn {

struct SymbolicOptions {
  bool cse = true;  // CasADi's common subexpression elimination on every function
};

class SymbolicDynamics {
 public:
  explicit SymbolicDynamics(Model model, SymbolicOptions options = {});

  // A catalogue function by name: inverse_dynamics, ..., pose_<frame>, jacobian_<frame>,
  // jacobian_local_<frame>, or any of them followed by "_derivatives". The function's name is
  // `prefix + name`. Throws std::invalid_argument for an unknown name and ModelError where
  // forward dynamics is singular for this model.
  casadi::Function function(const std::string& name, const std::string& prefix = "") const;

  // The dynamics functions of the catalogue (no frame functions, no derivatives).
  static const std::vector<std::string>& dynamics_names();
  // pose_, jacobian_ and jacobian_local_ names for the given link names.
  std::vector<std::string> frame_function_names(const std::vector<std::string>& links) const;

  const Model& model() const { return model_; }

 private:
  struct Expressions;
  // for_derivatives: where there is a choice of expression, pick the one whose Jacobian is smaller
  Expressions build(const std::string& name, bool for_derivatives = false) const;
  Expressions derivatives(const std::string& name) const;
  Expressions forward_dynamics_derivatives_by_id(const std::string& name) const;

  Model model_;
  SymbolicOptions options_;
};

}  // namespace casadyn

// Layer 6: the function catalogue as casadi::Functions, built by running the catalogue's
// templated evaluation on casadi::SX, and their derivatives by CasADi's sparse AD.
//
//   casadyn::Model model = casadyn::Model::from_file("ur5.urdf");
//   casadyn::SymbolicDynamics dynamics(model);
//   casadi::Function id = dynamics.function("inverse_dynamics");  // tau = id(q, v, a)
#pragma once

#include <casadi/casadi.hpp>

#include <string>
#include <utility>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/catalogue/names.hpp"
#include "casadyn/model/model.hpp"

namespace casadyn {

// How derivatives are built: analytical, the smaller of the analytical algorithms
// (catalogue/derivatives.hxx, where a function has them) and CasADi's AD through the function;
// or AD only.
enum class DerivativesMethod { analytical, ad };

struct SymbolicOptions {
  bool cse = true;  // CasADi's common subexpression elimination on every function
  DerivativesMethod derivatives = DerivativesMethod::analytical;
  // The function options of every function built (catalogue/options.hpp). Where they make pi
  // (10 nb, algorithms/inertial_parameters.hxx) and the gravity vector g (3) inputs
  // (FunctionOptions::takes_pi, takes_gravity_vector), they come last, pi then gravity_vector,
  // and the derivatives are CasADi's AD, with outputs d<out>_dpi, d<out>_dgravity_vector.
  FunctionOptions functions;
  // Every output dense. Otherwise a matrix output (Argument::matrix: M, C, J, every derivative)
  // stores only its structural nonzeros, the entries that are not the constant 0 (docs/design.md
  // "Sparsity"); vectors and scalars are always dense.
  bool dense = false;
  // Forward dynamics' analytical derivatives apply M^-1 by solve kernels called per column
  // where the solves written out would be over this many instructions (solves_by_kernel; the
  // chains from 36 DOF, whose written-out derivatives GCC would compile at -O0: below that the
  // written-out form executes fewer instructions, docs/benchmarks/derivatives-kernel.md); 0:
  // always.
  double solve_kernel_above = 200000;
};

// Whether forward dynamics' analytical derivatives (f their tangent or raw form) apply M^-1 by
// one solve kernel called per column, a casadi::Function with calls (docs/catalogue.md "Symbolic
// choices"), rather than written out: where the solves written out would be over `above`
// instructions (about 4 per entry of M's L^T D L factor and column).
bool solves_by_kernel(const Model& model, const FunctionName& f,
                      double above = SymbolicOptions().solve_kernel_above);

class SymbolicDynamics {
 public:
  explicit SymbolicDynamics(Model model, SymbolicOptions options = {});
  // names() refers to this object's model
  SymbolicDynamics(const SymbolicDynamics&) = delete;
  SymbolicDynamics& operator=(const SymbolicDynamics&) = delete;

  // A catalogue function by any name FunctionNames::parse accepts. The casadi::Function's name
  // is `prefix` + its plain name. Throws FunctionNameError for an unknown or ambiguous name
  // and ModelError where forward dynamics is singular for this model.
  casadi::Function function(const std::string& name, const std::string& prefix = "") const;
  casadi::Function function(const FunctionName& f, const std::string& prefix = "") const;
  // The same function under another casadi::Function name (generate: a symbol made unique).
  casadi::Function function_as(const FunctionName& f, const std::string& function_name) const;

  // The derivative f under that name, and its method: the smallest (n_nodes) of CasADi's AD
  // through the function (for forward dynamics also through -M^-1 dID) and, where the function
  // has them and the method is analytical, the analytical derivatives.
  std::pair<casadi::Function, std::string> derivative_function(const FunctionName& f,
                                                               const std::string& name) const;

  // The functions casadi::external looks up in a library to differentiate the generated
  // function f, named `name` there (docs/derivative_symbols.md): jac_<name>,
  // adj1_<name> and jac_adj1_<name>, in CasADi's calling conventions (those of f.jacobian(),
  // f.reverse(1) and its jacobian()), with respect to f's own inputs (q raw), their sparsity
  // CasADi's structural one. Each is the smaller (n_nodes) of the ways built: jac_ from the
  // analytical tangent derivatives chained to raw q (method "analytical") or CasADi's AD of f
  // ("ad"); adj1_ as J^T lambda of that jac_ or CasADi's reverse mode of f; jac_adj1_ as CasADi's
  // AD of either adj1_ (an SX one). f is function_as(name, ...): an SX function of the
  // catalogue. Without jac_adj1_ (two symbols returned) where it would be over
  // second_order_limit nodes (code_size: each called function once), by an estimate before it
  // is built or by its count after (0: no limit).
  struct DerivativeSymbol {
    casadi::Function f;
    std::string method;  // "analytical": built from the analytical derivatives; "ad": CasADi's
  };
  std::vector<DerivativeSymbol> derivative_symbols(const FunctionName& name,
                                                   const casadi::Function& f,
                                                   long long second_order_limit = 0) const;

  const Model& model() const { return model_; }
  const FunctionNames& names() const { return names_; }

 private:
  // AD is tried too where an analytical derivative (or jac_ symbol) is under this many nodes:
  // on small functions it is sometimes smaller (UR5's gravity: 170 nodes against 409).
  static constexpr casadi_int kTryAdBelow = 20000;
  struct Expressions;
  static std::vector<std::vector<casadi::SX>> add_inputs(const Model& m, const FunctionName& f,
                                                         const FunctionOptions& options,
                                                         Expressions& e);
  static void add_outputs(const std::vector<Argument>& outs,
                          const std::vector<std::vector<casadi::SX>>& out, Expressions& e);
  // for_derivatives: where there is a choice of expression, pick the one whose Jacobian is smaller
  Expressions build(const FunctionName& f, bool for_derivatives = false) const;
  Expressions derivatives(const FunctionName& f) const;
  Expressions forward_dynamics_derivatives_by_id(const FunctionName& f) const;
  Expressions analytical_derivatives(const FunctionName& f) const;
  casadi::Function forward_dynamics_derivatives_by_kernel(const FunctionName& f,
                                                          const std::string& name) const;
  // With symbolic parameters and f depending on inertia: pi appended to e's inputs (the first
  // call) and data's inertias made of it.
  // With symbolic gravity and f depending on it: gravity_vector appended likewise (after pi).
  void add_parameters(const FunctionName& f, Expressions& e, Data<casadi::SX>& data) const;
  bool has_extra_inputs(const FunctionName& f) const;  // pi or gravity_vector
  // The raw configuration columns and rows of a derivative mapped into the tangent space.
  void to_tangent(const FunctionName& f, Expressions& d) const;
  // Tangent columns (rows x nv) of an output y (vectorised) in q made raw (rows x nq).
  casadi::MX raw_columns(const casadi::MX& tangent, const casadi::MX& y, const casadi::MX& q) const;
  // The casadi::Function of e's outputs as stored (sparse or dense), after CSE.
  casadi::Function make_function(const FunctionName& f, const std::string& name,
                                 const Expressions& e) const;

  Model model_;
  FunctionNames names_;
  SymbolicOptions options_;
};

}  // namespace casadyn

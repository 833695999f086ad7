// The derivative symbols of a generated function (docs/derivative_symbols.md): the
// functions CasADi's External looks up in a library, by name, to differentiate a function it
// loaded from there:
//
//   jac_<f>(inputs, out_<o>...) -> jac_<o>_<i>         (outputs outer; numel(o) x numel(i))
//   adj1_<f>(inputs, out_<o>..., adj_<o>...) -> adj_<i> (one reverse sweep, lambda^T J)
//   jac_adj1_<f>: adj1_<f>.jacobian()                   (the Hessian of lambda^T f, and more)
//
// the out_<o> being the nominal outputs, inputs with no nonzeros. Signatures, names and sparsity
// are those of CasADi's own f.jacobian(), f.reverse(1) and reverse(1).jacobian(), so that an
// external loaded from a library is differentiable as the SX function is.
#include <algorithm>

#include "casadyn/symbolic/code_size.hpp"
#include "casadyn/symbolic/dynamics.hpp"

namespace casadyn {

using casadi::Function;
using casadi::MX;
using casadi::Sparsity;
using casadi::SX;

namespace {

// f's inputs, then out_<o> for each output with no nonzeros: the first inputs of CasADi's
// jacobian() and reverse() functions of f.
std::vector<MX> nominal_inputs(const Function& f) {
  std::vector<MX> in;
  for (casadi_int i = 0; i < f.n_in(); ++i) in.push_back(MX::sym(f.name_in(i), f.sparsity_in(i)));
  for (casadi_int o = 0; o < f.n_out(); ++o)
    in.push_back(MX::sym("out_" + f.name_out(o), Sparsity(f.size1_out(o), f.size2_out(o))));
  return in;
}

bool is_sx(const Function& g) { return g.is_a("SXFunction"); }

// Whether every floating joint hangs from the world (and no spherical joint, whose R(quat)
// enters the velocities of its subtree). The analytical derivatives are the
// derivatives of f only at unit quaternions (they take R(quat) for a rotation); at a root
// joint that R enters the functions only through the gravity in the root's frame, so there
// they are exact at any quaternion, as jac_ must be (its own derivative, jac_adj1_, is taken
// in all four directions); below the root they are not (measured: a floating joint inside a
// tree, |quat| = 1.3, errors of order 1 in its descendants' columns).
bool floating_joints_at_root(const Model& m) {
  return std::all_of(m.bodies.begin(), m.bodies.end(), [](const Body& b) {
    return b.joint.kind != JointKind::spherical &&
           (b.joint.kind != JointKind::floating || b.parent < 0);
  });
}

// g's outputs projected onto `patterns` (entries outside them are zero for every input: the
// patterns are structural), as an SX function with CSE where g is one or calls only SX
// functions (expand: true), else as an MX function.
Function finished(const Function& g, const std::vector<Sparsity>& patterns, bool expand, bool cse,
                  const std::string& name) {
  if (expand) {
    const Function e = is_sx(g) ? g : g.expand();
    const std::vector<SX> in = e.sx_in();
    std::vector<SX> out = e(in);
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = SX::project(out[k], patterns.at(k));
    if (cse) out = SX::cse(out);
    return Function(name, in, out, g.name_in(), g.name_out());
  }
  const std::vector<MX> in = g.mx_in();
  std::vector<MX> out = g(in);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = MX::project(out[k], patterns.at(k));
  return Function(name, in, out, g.name_in(), g.name_out());
}

std::vector<Sparsity> patterns_out(const Function& g) {
  std::vector<Sparsity> p;
  for (casadi_int k = 0; k < g.n_out(); ++k) p.push_back(g.sparsity_out(k));
  return p;
}

// The smaller by the instructions of its code (code_size: a called kernel counted once).
bool smaller(const Function& a, const Function& b) {
  return code_size(a).n_instructions < code_size(b).n_instructions;
}

}  // namespace

std::vector<SymbolicDynamics::DerivativeSymbol> SymbolicDynamics::derivative_symbols(
    const FunctionName& name, const Function& f, long long second_order_limit) const {
  const Model& m = model_;
  const std::string symbol = f.name();
  const casadi_int n_in = f.n_in(), n_out = f.n_out();
  std::vector<Sparsity> jac_patterns;  // CasADi's structural sparsity of each jac_ block
  for (casadi_int o = 0; o < n_out; ++o)
    for (casadi_int i = 0; i < n_in; ++i) jac_patterns.push_back(f.jac_sparsity(o, i));

  // jac_: the analytical tangent derivatives, their configuration columns made raw.
  DerivativeSymbol jac;
  const FunctionName tangent{name.kind, name.frame, DerivativeForm::tangent};
  const std::vector<Argument> ins = inputs(m, name.base(), options_.functions);
  const std::vector<Argument> outs = outputs(m, name.base(), options_.functions);
  const bool configuration_output =
      std::any_of(outs.begin(), outs.end(), [](const Argument& a) { return a.configuration; });
  if (options_.derivatives == DerivativesMethod::analytical && !configuration_output &&
      has_analytical_derivatives(m, tangent) && casadi_int(ins.size()) == n_in &&
      floating_joints_at_root(m)) {
    const auto [d, method] = derivative_function(tangent, symbol + "_tangent");
    if (method == "analytical") {
      const std::vector<MX> in = nominal_inputs(f);
      const std::vector<MX> x(in.begin(), in.begin() + n_in);
      const std::vector<MX> dt = d(x), y = f(x);
      std::vector<MX> blocks;
      std::vector<std::string> out_names;
      for (casadi_int o = 0; o < n_out; ++o)
        for (casadi_int i = 0; i < n_in; ++i) {
          MX block = dt.at(std::size_t(o * n_in + i));
          if (ins[std::size_t(i)].configuration && !m.additive())
            block = raw_columns(block, MX::vec(y[std::size_t(o)]), x[std::size_t(i)]);
          blocks.push_back(block);
          out_names.push_back("jac_" + f.name_out(o) + "_" + f.name_in(i));
        }
      std::vector<std::string> in_names = f.name_in();
      for (casadi_int o = 0; o < n_out; ++o) in_names.push_back("out_" + f.name_out(o));
      const Function g("jac_" + symbol, in, blocks, in_names, out_names);
      jac = {finished(g, jac_patterns, is_sx(d), options_.cse, g.name()), "analytical"};
    }
  }
  if (jac.f.is_null() || code_size(jac.f).n_instructions < kTryAdBelow) {
    const Function ad = f.jacobian();
    const Function ad_jac = finished(ad, jac_patterns, true, options_.cse, ad.name());
    if (jac.f.is_null() || smaller(ad_jac, jac.f)) jac = {ad_jac, "ad"};
  }

  // adj1_: lambda^T jac_, or CasADi's reverse mode of f.
  const Function ad_reverse = f.reverse(1);
  const std::string adj1_name = ad_reverse.name();  // adj1_<symbol>
  std::vector<DerivativeSymbol> adj1{
      {finished(ad_reverse, patterns_out(ad_reverse), true, options_.cse, adj1_name), "ad"}};
  if (jac.method == "analytical") {
    std::vector<MX> in = nominal_inputs(f);
    const std::vector<MX> J = jac.f(in);
    for (casadi_int o = 0; o < n_out; ++o)
      in.push_back(MX::sym("adj_" + f.name_out(o), f.sparsity_out(o)));
    std::vector<MX> out;
    for (casadi_int i = 0; i < n_in; ++i) {
      MX sum = MX(f.numel_in(i), 1);
      for (casadi_int o = 0; o < n_out; ++o)
        sum += MX::mtimes(J[std::size_t(o * n_in + i)].T(),
                          MX::vec(in[std::size_t(n_in + n_out + o)]));
      out.push_back(MX::reshape(sum, f.size1_in(i), f.size2_in(i)));
    }
    const Function g(adj1_name, in, out, ad_reverse.name_in(), ad_reverse.name_out());
    adj1.push_back({finished(g, patterns_out(ad_reverse), is_sx(jac.f), options_.cse, adj1_name),
                    "analytical"});
  }
  DerivativeSymbol best_adj1 = adj1[0];
  for (const DerivativeSymbol& a : adj1)
    if (smaller(a.f, best_adj1.f)) best_adj1 = a;
  // jac_adj1_: CasADi's AD of each adj1_ that is an SX function (through the solve kernels'
  // calls, MX, it is far larger: Talos' forward_dynamics_fext, 37 M instructions), each built
  // only where an estimate is within the limit (CasADi's AD of adj1_ costs about its nodes
  // times half the entries of its inputs or of its outputs, the fewer: Talos' forward dynamics
  // 2.5 M nodes, 98 s to build), projected onto the intersection of their patterns (each is
  // structural: an entry outside either is zero); the smaller kept, left out where over the limit.
  std::vector<Function> second;
  std::vector<std::string> second_methods;
  for (const DerivativeSymbol& a : adj1) {
    if (!is_sx(a.f)) continue;
    double inputs = 0, outputs = 0;  // the directions of forward and of reverse mode
    for (casadi_int i = 0; i < a.f.n_in(); ++i) inputs += double(a.f.nnz_in(i));
    for (casadi_int o = 0; o < a.f.n_out(); ++o) outputs += double(a.f.nnz_out(o));
    if (second_order_limit > 0 &&
        double(a.f.n_nodes()) * std::min(inputs, outputs) / 2 > double(second_order_limit))
      continue;
    second.push_back(a.f.jacobian());
    second_methods.push_back(a.method);
  }
  if (second.empty()) return {jac, best_adj1};
  std::vector<Sparsity> second_patterns = patterns_out(second[0]);
  for (std::size_t c = 1; c < second.size(); ++c)
    for (std::size_t k = 0; k < second_patterns.size(); ++k)
      second_patterns[k] = second_patterns[k] * second[c].sparsity_out(casadi_int(k));
  DerivativeSymbol jac_adj1;
  for (std::size_t c = 0; c < second.size(); ++c) {
    const Function g = finished(second[c], second_patterns, true, options_.cse, "jac_" + adj1_name);
    if (jac_adj1.f.is_null() || smaller(g, jac_adj1.f)) jac_adj1 = {g, second_methods[c]};
  }
  if (second_order_limit > 0 && code_size(jac_adj1.f).n_nodes > second_order_limit)
    return {jac, best_adj1};
  return {jac, best_adj1, jac_adj1};
}

}  // namespace casadyn

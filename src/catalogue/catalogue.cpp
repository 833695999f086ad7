#include "casadyn/catalogue/catalogue.hpp"

#include <stdexcept>

#include "casadyn/algorithms/base_parameters.hpp"

namespace casadyn {

namespace {

constexpr Dim k1{Dim::constant, 1}, k3{Dim::constant, 3}, k4{Dim::constant, 4},
    k6{Dim::constant, 6}, kNq{Dim::nq, 0}, kNv{Dim::nv, 0}, kNb{Dim::nb, 0}, k4Nb{Dim::per_body, 4},
    k10Nb{Dim::per_body, 10}, kBase{Dim::base, 0};

// The arguments that several functions share (a and tau are inputs of some, outputs of others).
const ArgumentSpec q{"q", kNq, k1, true}, v{"v", kNv, k1}, a{"a", kNv, k1}, tau{"tau", kNv, k1},
    f_ext{"f_ext", k6, kNb}, pi{"pi", k10Nb, k1};

}  // namespace

int Dim::resolve(const Model& model) const {
  switch (of) {
    case constant:
      return value;
    case nq:
      return model.nq;
    case nv:
      return model.nv;
    case nb:
      return model.nb();
    case per_body:
      return value * model.nb();
    case base:
      return model.nb() > kBaseParameterMaxBodies ? 0 : base_parameters(model).count;
  }
  return value;
}

const std::vector<FunctionSpec>& catalogue() {
  using K = FunctionKind;
  // kind, name, per_frame, inputs, outputs, needs_forward_dynamics, in_default_set
  static const std::vector<FunctionSpec> table = {
      {K::inverse_dynamics, "inverse_dynamics", false, {q, v, a}, {tau}, false, true},
      {K::inverse_dynamics_fext,
       "inverse_dynamics_fext",
       false,
       {q, v, a, f_ext},
       {tau},
       false,
       true},
      {K::forward_dynamics, "forward_dynamics", false, {q, v, tau}, {a}, true, true},
      {K::forward_dynamics_fext,
       "forward_dynamics_fext",
       false,
       {q, v, tau, f_ext},
       {a},
       true,
       true},
      {K::forward_dynamics_crba, "forward_dynamics_crba", false, {q, v, tau}, {a}, true, true},
      {K::mass_matrix, "mass_matrix", false, {q}, {{"M", kNv, kNv}}, false, true},
      {K::coriolis, "coriolis", false, {q, v}, {{"c", kNv, k1}}, false, true},
      {K::gravity, "gravity", false, {q}, {{"g", kNv, k1}}, false, true},
      {K::coriolis_matrix, "coriolis_matrix", false, {q, v}, {{"C", kNv, kNv}}, false, true},
      {K::kinetic_energy, "kinetic_energy", false, {q, v}, {{"T", k1, k1}}, false, true},
      {K::potential_energy, "potential_energy", false, {q}, {{"U", k1, k1}}, false, true},
      {K::center_of_mass, "center_of_mass", false, {q}, {{"com", k3, k1}}, false, true},
      {K::integrate,
       "integrate",
       false,
       {q, {"dv", kNv, k1}},
       {{"q_next", kNq, k1, true}},
       false,
       true},
      {K::difference,
       "difference",
       false,
       {{"q0", kNq, k1, true}, {"q1", kNq, k1, true}},
       {{"dv", kNv, k1}},
       false,
       true},
      {K::pose, "pose", true, {q}, {{"T", k4, k4}}, false, true},
      {K::jacobian, "jacobian", true, {q}, {{"J", k6, kNv}}, false, true},
      {K::jacobian_local, "jacobian_local", true, {q}, {{"J", k6, kNv}}, false, true},
      {K::regressor, "regressor", false, {q, v, a}, {{"Y", kNv, k10Nb}}, false, false},
      {K::kinetic_energy_regressor,
       "kinetic_energy_regressor",
       false,
       {q, v},
       {{"Y", k1, k10Nb}},
       false,
       false},
      {K::potential_energy_regressor,
       "potential_energy_regressor",
       false,
       {q},
       {{"Y", k1, k10Nb}},
       false,
       false},
      {K::base_regressor, "base_regressor", false, {q, v, a}, {{"Y_b", kNv, kBase}}, false, false},
      {K::pseudo_inertia, "pseudo_inertia", false, {pi}, {{"J", k4, k4Nb}}, false, false},
      {K::inertial_parameters_from_log_cholesky,
       "inertial_parameters_from_log_cholesky",
       false,
       {{"theta", k10Nb, k1}},
       {pi},
       false,
       false},
  };
  return table;
}

// The table is in FunctionKind's order (checked once), so a kind is its index: spec() is on
// the numeric path of every evaluate.
const FunctionSpec& spec(FunctionKind kind) {
  static const bool in_order = [] {
    for (std::size_t k = 0; k < catalogue().size(); ++k)
      if (static_cast<std::size_t>(catalogue()[k].kind) != k) return false;
    return true;
  }();
  if (!in_order) throw std::logic_error("catalogue: the table is not in FunctionKind's order");
  return catalogue().at(static_cast<std::size_t>(kind));
}

namespace {

Argument resolve(const Model& model, const ArgumentSpec& s) {
  const auto one = [](const Dim& d) { return d.of == Dim::constant && d.value == 1; };
  const Argument::Shape shape = !one(s.cols)  ? Argument::matrix
                                : one(s.rows) ? Argument::scalar
                                              : Argument::vector;
  return {s.name, s.rows.resolve(model), s.cols.resolve(model), shape, s.configuration};
}

}  // namespace

std::vector<FunctionName> default_dynamics_functions() {
  std::vector<FunctionName> functions;
  for (const FunctionSpec& s : catalogue())
    if (!s.per_frame && s.in_default_set) functions.push_back({s.kind, -1, DerivativeForm::none});
  return functions;
}

bool has_analytical_derivatives(FunctionKind kind) {
  switch (kind) {
    case FunctionKind::inverse_dynamics:
    case FunctionKind::inverse_dynamics_fext:
    case FunctionKind::forward_dynamics:
    case FunctionKind::forward_dynamics_fext:
    case FunctionKind::forward_dynamics_crba:
    case FunctionKind::coriolis:
    case FunctionKind::gravity:
      return true;
    default:
      return false;
  }
}

bool has_analytical_derivatives(const Model& model, const FunctionName& f) {
  return f.derivative != DerivativeForm::none && has_analytical_derivatives(f.kind) &&
         (f.derivative == DerivativeForm::tangent || model.additive());
}

std::vector<Argument> inputs(const Model& model, const FunctionName& f) {
  std::vector<Argument> args;
  for (const ArgumentSpec& s : f.spec().inputs) args.push_back(resolve(model, s));
  return args;
}

std::vector<Argument> outputs(const Model& model, const FunctionName& f) {
  std::vector<Argument> outs;
  for (const ArgumentSpec& s : f.spec().outputs) outs.push_back(resolve(model, s));
  if (f.derivative == DerivativeForm::none) return outs;
  std::vector<Argument> derivatives;
  const bool tangent = f.derivative == DerivativeForm::tangent;
  for (const Argument& out : outs)
    for (const Argument& in : inputs(model, f))
      derivatives.push_back(
          {"d" + out.name + "_d" + in.name, tangent && out.configuration ? model.nv : out.numel(),
           tangent && in.configuration ? model.nv : in.numel(), Argument::matrix});
  return derivatives;
}

}  // namespace casadyn

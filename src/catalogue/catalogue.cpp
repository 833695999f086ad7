#include "casadyn/catalogue/catalogue.hpp"

#include <cmath>
#include <stdexcept>

#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/algorithms/contact.hxx"

namespace casadyn {

namespace {

constexpr Dim k1{Dim::constant, 1}, k3{Dim::constant, 3}, k4{Dim::constant, 4},
    k6{Dim::constant, 6}, kNq{Dim::nq, 0}, kNv{Dim::nv, 0}, kNb{Dim::nb, 0},
    kNf{Dim::fext_frames, 0}, kNc{Dim::contact_rows, 0}, k4Nb{Dim::per_body, 4},
    k10Nb{Dim::per_body, 10}, kPi{Dim::parameters, 0}, kBase{Dim::base, 0};

// The arguments that several functions share (a and tau are inputs of some, outputs of others).
const ArgumentSpec q{"q", kNq, k1, true}, v{"v", kNv, k1}, a{"a", kNv, k1}, tau{"tau", kNv, k1},
    f_ext{"f_ext", k6, kNb}, twist{"twist", k6, k1}, acceleration{"acceleration", k6, k1},
    f_frames{"f_frames", k6, kNf}, pi{"pi", k10Nb, k1};

}  // namespace

int Dim::resolve(const Model& model, const FunctionOptions& options) const {
  switch (of) {
    case constant:
      return value;
    case nq:
      return model.nq;
    case nv:
      return model.nv;
    case nb:
      return model.n_public_bodies();
    case fext_frames:
      return int(options.fext_frames.size());
    case contact_rows:
      return options.contact_rows();
    case per_body:
      return value * model.n_public_bodies();
    case parameters:
      return parameter_count(model, options.parameters);
    case base:  // base_regressor is refused under --mimic
      return model.nb() > kBaseParameterMaxBodies || model.mimic
                 ? 0
                 : base_parameters(model, options.parameters).count;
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
      // generated only when named (docs/design.md "Function catalogue")
      {K::velocity, "velocity", true, {q, v}, {twist}, false, false},
      {K::velocity_local, "velocity_local", true, {q, v}, {twist}, false, false},
      {K::acceleration, "acceleration", true, {q, v, a}, {acceleration}, false, false},
      {K::acceleration_local, "acceleration_local", true, {q, v, a}, {acceleration}, false, false},
      {K::jacobian_dot, "jacobian_dot", true, {q, v}, {{"dJ", k6, kNv}}, false, false},
      {K::jacobian_dot_local, "jacobian_dot_local", true, {q, v}, {{"dJ", k6, kNv}}, false, false},
      {K::center_of_mass_velocity,
       "center_of_mass_velocity",
       false,
       {q, v},
       {{"vcom", k3, k1}},
       false,
       false},
      {K::center_of_mass_jacobian,
       "center_of_mass_jacobian",
       false,
       {q},
       {{"Jcom", k3, kNv}},
       false,
       false},
      {K::centroidal_momentum, "centroidal_momentum", false, {q, v}, {{"h", k6, k1}}, false, false},
      {K::centroidal_momentum_matrix,
       "centroidal_momentum_matrix",
       false,
       {q},
       {{"Ag", k6, kNv}},
       false,
       false},
      {K::centroidal_momentum_matrix_dot,
       "centroidal_momentum_matrix_dot",
       false,
       {q, v},
       {{"dAg", k6, kNv}},
       false,
       false},
      {K::inverse_dynamics_fext_frames,
       "inverse_dynamics_fext_frames",
       false,
       {q, v, a, f_frames},
       {tau},
       false,
       false},
      {K::forward_dynamics_fext_frames,
       "forward_dynamics_fext_frames",
       false,
       {q, v, tau, f_frames},
       {a},
       true,
       false},
      {K::forward_dynamics_contact,
       "forward_dynamics_contact",
       false,
       {q, v, tau},
       {a, {"lambda", kNc, k1}},
       true,
       false},
      {K::impulse_dynamics,
       "impulse_dynamics",
       false,
       {q, v},
       {{"v_plus", kNv, k1}, {"impulse", kNc, k1}},
       true,
       false},
      {K::regressor, "regressor", false, {q, v, a}, {{"Y", kNv, kPi}}, false, false},
      {K::kinetic_energy_regressor,
       "kinetic_energy_regressor",
       false,
       {q, v},
       {{"Y", k1, kPi}},
       false,
       false},
      {K::potential_energy_regressor,
       "potential_energy_regressor",
       false,
       {q},
       {{"Y", k1, kPi}},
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
      {K::passive_forces,
       "passive_forces",
       false,
       {q, v},
       {{"tau_passive", kNv, k1}},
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

Argument resolve(const Model& model, const ArgumentSpec& s, const FunctionOptions& options) {
  const auto one = [](const Dim& d) { return d.of == Dim::constant && d.value == 1; };
  const Argument::Shape shape = !one(s.cols)  ? Argument::matrix
                                : one(s.rows) ? Argument::scalar
                                              : Argument::vector;
  return {s.name, s.rows.resolve(model, options), s.cols.resolve(model, options), shape,
          s.configuration};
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
  // under --mimic the derivatives are CasADi's AD of the composed function
  return f.derivative != DerivativeForm::none && has_analytical_derivatives(f.kind) &&
         !model.mimic && (f.derivative == DerivativeForm::tangent || model.additive());
}

std::vector<Argument> inputs(const Model& model, const FunctionName& f,
                             const FunctionOptions& options) {
  std::vector<Argument> args;
  for (const ArgumentSpec& s : f.spec().inputs) args.push_back(resolve(model, s, options));
  return args;
}

void check_options(const FunctionName& f, const FunctionOptions& options) {
  for (const ArgumentSpec& s : f.spec().inputs)
    if (s.cols.of == Dim::fext_frames && options.fext_frames.empty())
      throw std::invalid_argument(std::string(f.spec().name) +
                                  " needs the frames of its wrenches (--fext-frames FRAME,...)");
  for (const ArgumentSpec& s : f.spec().outputs)
    if (s.rows.of == Dim::contact_rows && options.contacts.empty())
      throw std::invalid_argument(std::string(f.spec().name) +
                                  " needs contacts (--contacts FRAME:3d,FRAME:6d,...)");
}

int FunctionOptions::contact_rows() const {
  int m = 0;
  for (const Contact& c : contacts) m += c.dim;
  return m;
}

bool available_with_mimic(FunctionKind kind) {
  return kind != FunctionKind::forward_dynamics_contact && kind != FunctionKind::impulse_dynamics &&
         kind != FunctionKind::base_regressor;
}

void check_contacts(const Model& model, const std::vector<Contact>& contacts) {
  if (contacts.empty()) return;
  if (model.mimic) throw std::invalid_argument("--contacts is not available with --mimic");
  // A generic configuration (no joint at a special angle, a rotated floating base), zero
  // velocity: the rows' dependence there is structural, not a singular pose.
  std::vector<double> q(std::size_t(model.nq), 0.0), v(std::size_t(model.nv), 0.0);
  for (const Body& body : model.bodies) {
    const JointModel& j = body.joint;
    for (int k = 0; k < j.nq; ++k)
      q[std::size_t(j.idx_q + k)] = 0.3 + 0.17 * double(j.idx_q + k) / model.nq;
    const double w[4] = {0.1, -0.2, 0.3, 0.9}, n = std::sqrt(0.01 + 0.04 + 0.09 + 0.81);
    if (j.kind == JointKind::floating)
      for (int k = 0; k < 4; ++k) q[std::size_t(j.idx_q + 3 + k)] = w[k] / n;
    if (j.kind == JointKind::spherical)  // w first
      for (int k = 0; k < 4; ++k) q[std::size_t(j.idx_q + k)] = w[(k + 3) % 4] / n;
  }
  Data<double> data(model);
  detail::contact_rows(model, data, q, &v, contacts);
  crba(model, data, q);
  try {
    ltdl_factor(model, data);
  } catch (const NumericError&) {
    return;  // forward dynamics is singular: refused by require_forward_dynamics
  }
  try {
    detail::operational_space_inverse(model, data);
  } catch (const NumericError&) {
    std::string list;
    for (const Contact& c : contacts)
      list += (list.empty() ? "" : ", ") + model.frames.at(std::size_t(c.frame)).name + ":" +
              std::to_string(c.dim) + "d";
    throw std::invalid_argument(
        "the contacts " + list + " are rank-deficient for this model: their " +
        std::to_string(int(data.gamma.size())) +
        " rows of J are dependent (two 6d contacts on one body, a contact on a link fixed to the "
        "world, more rows than the joints below them can move)");
  }
}

std::vector<Argument> outputs(const Model& model, const FunctionName& f,
                              const FunctionOptions& options) {
  std::vector<Argument> outs;
  for (const ArgumentSpec& s : f.spec().outputs) outs.push_back(resolve(model, s, options));
  if (f.derivative == DerivativeForm::none) return outs;
  std::vector<Argument> derivatives;
  const bool tangent = f.derivative == DerivativeForm::tangent;
  for (const Argument& out : outs)
    for (const Argument& in : inputs(model, f, options))
      derivatives.push_back(
          {"d" + out.name + "_d" + in.name, tangent && out.configuration ? model.nv : out.numel(),
           tangent && in.configuration ? model.nv : in.numel(), Argument::matrix});
  return derivatives;
}

}  // namespace casadyn

#include "casadyn/catalogue/catalogue.hpp"

#include <cmath>
#include <stdexcept>

#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/algorithms/contact.hxx"

namespace casadyn {

TreeSize::TreeSize(const Model& model) {
  nv = model.nv, nq = model.nq, nb = model.nb();
  depth.resize(model.bodies.size());
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const double own = b.joint.nv;
    depth[i] = own + (b.parent >= 0 ? depth[static_cast<std::size_t>(b.parent)] : 0.0);
    sum_depth += depth[i];
    mass_entries += own * (2 * depth[i] - own);
    sum_depth2 += depth[i] * depth[i];
    ball_joints += b.joint.kind == JointKind::floating || b.joint.kind == JointKind::spherical;
  }
  for (const Frame& frame : model.frames)
    frame_depth.push_back(frame.body >= 0 ? depth[static_cast<std::size_t>(frame.body)] : 0.0);
}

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
    case frames:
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

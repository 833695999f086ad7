#include "estimate.hpp"

#include <cstdio>

#include "casadyn/codegen/codegen.hpp"
#include "casadyn/symbolic/dynamics.hpp"

namespace casadyn {

namespace codegen {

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
  }
}

namespace {
int floating_joints(const Model& model) {
  int n = 0;
  for (const Body& body : model.bodies)
    n += body.joint.kind == JointKind::floating || body.joint.kind == JointKind::spherical;
  return n;
}
}  // namespace

// Coefficients fitted on UR5, Panda, a 60-DOF chain and Talos (docs/generate.md).
// The analytical derivatives (catalogue/derivatives.hxx), fitted on the 30- and 60-DOF chains
// (within 1.1x of the real counts; the _fext forward dynamics 1.3x over): RNEA's derivatives
// cost about 1120 nv + 59 mass_entries, forward dynamics' add its -M^-1 solves, 4 sum_depth
// per column, on the columns of q, v, tau (and f_ext).
// With a solve kernel (solves_by_kernel) the solves' code is one column's.
double analytical_estimate(const TreeSize& t, const FunctionName& name, double f, bool kernel) {
  using K = FunctionKind;
  const double rnea = 1120 * t.nv + 59 * t.mass_entries, wrenches = 72 * t.sum_depth;
  const double solve = 4 * t.sum_depth;
  switch (name.kind) {
    case K::inverse_dynamics:
      return rnea;
    case K::inverse_dynamics_fext:
      return rnea + wrenches;
    case K::coriolis:
      return 0.75 * rnea;
    case K::gravity:
      return 0.12 * rnea;
    case K::forward_dynamics:
    case K::forward_dynamics_crba:
      return f + rnea + solve * (kernel ? 1 : 3 * t.nv);
    case K::forward_dynamics_fext:
      return f + rnea + wrenches + solve * (kernel ? 1 : 3 * t.nv + 6 * t.nb);
    default:
      return 0;
  }
}

double estimate(const Model& model, const TreeSize& t, const FunctionName& name, bool analytical) {
  // Instructions of the function itself, and the input entries its derivative effectively
  // depends on, as vectors of nv (a tree's coupling: each output entry depends on its body's
  // ancestors and descendants, mass_entries / nv of them on average).
  double f = 0, inputs = 0, ratio = 0;
  const double coupling = t.nv > 0 ? t.mass_entries / t.nv : 0;
  const double id = 140 * t.nv;
  using K = FunctionKind;
  switch (name.kind) {
    case K::inverse_dynamics:
      f = id, inputs = 3 * coupling, ratio = 0.43;
      break;
    case K::coriolis:
      f = id, inputs = 2 * coupling, ratio = 0.65;
      break;
    case K::inverse_dynamics_fext:
      f = id + 10 * t.nb, inputs = 3 * coupling, ratio = 0.43;  // linear in f_ext: cheap
      break;
    case K::forward_dynamics:
      f = 220 * t.nv + 6.3 * t.sum_depth, inputs = 3 * coupling, ratio = 0.35;
      break;
    case K::forward_dynamics_fext:
    case K::forward_dynamics_fext_frames:
      f = 220 * t.nv + 6.3 * t.sum_depth + 10 * t.nb, inputs = 3 * coupling, ratio = 0.4;
      break;
    case K::inverse_dynamics_fext_frames:
      f = id + 40 * t.nb, inputs = 3 * coupling, ratio = 0.43;
      break;
    case K::forward_dynamics_contact:
    case K::impulse_dynamics:  // CRBA, L^T D L, and per contact row a Jacobian and a solve
      f = id + 20 * t.sum_depth + t.sum_depth2 + 6 * (200 * t.nv + 2 * t.sum_depth),
      inputs = 3 * coupling, ratio = 0.6;
      break;
    case K::forward_dynamics_crba:
      f = id + 20 * t.sum_depth + t.sum_depth2, inputs = 3 * coupling, ratio = 0.39;
      break;
    case K::mass_matrix:
      f = 20 * t.sum_depth + t.mass_entries, inputs = coupling, ratio = 0.5;
      break;
    case K::coriolis_matrix:
      f = 316 * t.nv + 42.6 * t.sum_depth, inputs = 2 * coupling, ratio = 0.8;
      break;
    case K::gravity:
      f = 12 * t.nv + 0.7 * t.sum_depth, inputs = coupling, ratio = 0.45;
      break;
    // Scalar and 3-vector outputs: their derivatives are a small multiple of the function.
    case K::potential_energy:
      f = 16 * t.nv, inputs = 1, ratio = 0.6;
      break;
    case K::kinetic_energy:
      f = 50 * t.nv, inputs = 1, ratio = 1;
      break;
    case K::center_of_mass:
      f = 40 * t.nv, inputs = 1, ratio = 0.8;
      break;
    case K::integrate:
    case K::difference:  // per floating joint about 150 instructions, per other joint 1 to 20
      f = 2 * t.nq + 150 * floating_joints(model), inputs = 1, ratio = 1;
      break;
    case K::passive_forces:  // per dof a spring and a damper, a quaternion's log per ball joint
      f = 4 * t.nv + 150 * floating_joints(model), inputs = 1, ratio = 1;
      break;
    case K::pose:
    case K::jacobian:
    case K::jacobian_local: {
      const int body = model.frames.at(std::size_t(name.frame)).body;
      const double depth = body >= 0 ? t.depth[static_cast<std::size_t>(body)] : 0.0;
      const double per = name.kind == K::pose ? 30 : name.kind == K::jacobian ? 45 : 70;
      f = 20 + per * depth, inputs = depth;
      ratio = name.kind == K::pose ? 0.55 : name.kind == K::jacobian ? 1.0 : 1.3;
      break;
    }
    // Not fitted (generated only when named): forward kinematics to the frame's body and, for
    // J-dot, a few times a Jacobian; the centroidal functions walk the whole tree.
    case K::velocity:
    case K::velocity_local:
    case K::acceleration:
    case K::acceleration_local:
    case K::jacobian_dot:
    case K::jacobian_dot_local: {
      const int body = model.frames.at(std::size_t(name.frame)).body;
      const double depth = body >= 0 ? t.depth[static_cast<std::size_t>(body)] : 0.0;
      const bool dot = name.kind == K::jacobian_dot || name.kind == K::jacobian_dot_local;
      f = 20 + (dot ? 200 : 90) * depth, inputs = 2 * depth, ratio = 1.3;
      break;
    }
    case K::center_of_mass_velocity:
    case K::centroidal_momentum:
      f = 80 * t.nv, inputs = 2, ratio = 1;
      break;
    case K::center_of_mass_jacobian:
    case K::centroidal_momentum_matrix:
    case K::centroidal_momentum_matrix_dot:
      f = (name.kind == K::centroidal_momentum_matrix_dot ? 400 : 150) * t.nv + 20 * t.sum_depth,
      inputs = coupling, ratio = 1.3;
      break;
    // The regressors: 10 forces carried from each body to each ancestor. Fitted on the 30-DOF
    // chain (128 k instructions; UR5 2.1 k, Talos floating 31.5 k: there 3x over).
    case K::regressor:
    case K::base_regressor:
      f = 50 * t.nv + 280 * t.sum_depth, inputs = 3 * coupling, ratio = 0.5;
      break;
    case K::kinetic_energy_regressor:
    case K::potential_energy_regressor:
      f = 125 * t.nv, inputs = 1, ratio = 1;
      break;
    case K::pseudo_inertia:
    case K::inertial_parameters_from_log_cholesky:
      f = 40 * t.nb, inputs = 1, ratio = 1;
      break;
  }
  if (name.derivative == DerivativeForm::none) return f;
  if (analytical && has_analytical_derivatives(model, name))
    return analytical_estimate(t, name, f, solves_by_kernel(model, name));
  return f + ratio * f * inputs;  // CasADi's AD, fitted on UR5, Panda, a 30-DOF chain, Talos
}

std::string limit_message(const std::string& amount, long long limit) {
  return "the functions asked for would be " + amount + " instructions (limit " +
         std::to_string(limit) +
         "): the C code would take too long to compile; lift the limit with --max-instructions N "
         "(0: no limit), or ask for fewer functions/derivatives";
}

std::string about(double instructions) {
  char g[32], n[64];
  std::snprintf(g, sizeof g, "%.3g", instructions);
  std::snprintf(n, sizeof n, "about %.0f", std::stod(g));
  return n;
}

}  // namespace codegen

double estimate_instructions(const Model& model, const FunctionName& f, bool analytical) {
  return codegen::estimate(model, codegen::TreeSize(model), f, analytical);
}

}  // namespace casadyn

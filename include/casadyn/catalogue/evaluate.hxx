// The catalogue's evaluation, templated on the scalar: each function as the algorithm calls
// of docs/design.md's table. Compiled for double in src/catalogue/instantiate.cpp and for
// casadi::SX in src/symbolic/instantiate_sx.cpp.
#pragma once

#include <algorithm>

#include "casadyn/algorithms/algorithms_impl.hpp"
#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/algorithms/identification.hxx"
#include "casadyn/algorithms/inertial_parameters.hxx"
#include "casadyn/algorithms/passive_forces.hxx"
#include "casadyn/catalogue/catalogue.hpp"

namespace casadyn {

namespace detail {

template <class Scalar>
void evaluate_mimic(const Model& model, Data<Scalar>& data, const FunctionName& f,
                    const std::vector<Vector<Scalar>>& in, std::vector<Vector<Scalar>>& out,
                    const FunctionOptions& options);

template <class Scalar>
void assign_pose(const Transform<Scalar>& X, Vector<Scalar>& T) {
  T.assign(16, Scalar(0.0));  // 4 x 4, column-major
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T[std::size_t(4 * c + r)] = X.R(r, c);
    T[std::size_t(12 + r)] = X.p[r];
  }
  T[15] = Scalar(1.0);
}

// [linear; angular]
template <class Scalar>
void assign_motion(const Motion<Scalar>& m, Vector<Scalar>& y) {
  y.assign({m.lin[0], m.lin[1], m.lin[2], m.ang[0], m.ang[1], m.ang[2]});
}

// The unsuffixed frame kinds are in world axes (LOCAL_WORLD_ALIGNED), the _local ones in the
// frame's.
inline JacobianFrame axes_of(bool world) {
  return world ? JacobianFrame::world : JacobianFrame::local;
}

// The regressors of pi with its payloads and friction parameters (identification.hxx).
template <class Scalar>
void identified_regressor(const Model& model, Data<Scalar>& data, FunctionKind kind,
                          const std::vector<Vector<Scalar>>& in, const ParameterOptions& options,
                          Vector<Scalar>& Y) {
  using K = FunctionKind;
  const bool torque = kind == K::regressor || kind == K::base_regressor;
  const Vector<Scalar>& Y_bodies = torque ? joint_torque_regressor(model, data, in[0], in[1], in[2])
                                   : kind == K::kinetic_energy_regressor
                                       ? kinetic_energy_regressor(model, data, in[0], in[1])
                                       : potential_energy_regressor(model, data, in[0]);
  if (options == ParameterOptions{} && model.public_bodies.empty()) {
    Y = Y_bodies;
    return;
  }
  Vector<Scalar> coulomb, half_v2;  // the friction columns (energy: only 1/2 Ia v^2)
  for (std::size_t i = 0; torque && options.friction && i < in[1].size(); ++i)
    coulomb.push_back(coulomb_sign(in[1][i]));
  for (std::size_t i = 0; kind == K::kinetic_energy_regressor && i < in[1].size(); ++i)
    half_v2.push_back(Scalar(0.5) * in[1][i] * in[1][i]);
  extend_regressor(model, options, torque ? model.nv : 1, Y_bodies, torque ? &in[1] : nullptr,
                   torque ? &coulomb : nullptr,
                   torque ? &in[2] : (half_v2.empty() ? nullptr : &half_v2), Y);
}

// tau less the joint friction fv v + fc tanh(v / eps): what forward dynamics leaves the bodies.
template <class Scalar>
Vector<Scalar> tau_without_friction(const Data<Scalar>& data, const Vector<Scalar>& v,
                                    const Vector<Scalar>& tau) {
  Vector<Scalar> t = tau;
  add_joint_friction<Scalar>(data, v, -1.0, t);
  return t;
}

// The columns of the regressor that the base parameters keep: tau = Y_b pi_b.
template <class Scalar>
void base_regressor(const Model& model, Data<Scalar>& data, const std::vector<Vector<Scalar>>& in,
                    const ParameterOptions& options, Vector<Scalar>& Y_b) {
  const BaseParameters& base = base_parameters(model, options);
  Vector<Scalar> Y;
  identified_regressor(model, data, FunctionKind::base_regressor, in, options, Y);
  const std::size_t nv = std::size_t(model.nv);
  Y_b.resize(nv * base.columns.size());
  for (std::size_t k = 0; k < base.columns.size(); ++k)
    std::copy_n(Y.begin() + std::ptrdiff_t(nv * std::size_t(base.columns[k])), nv,
                Y_b.begin() + std::ptrdiff_t(nv * k));
}

// pseudo_inertia (pi -> 4 x 4 nb) and inertial_parameters_from_log_cholesky (theta -> pi), body
// by body.
template <class Scalar>
void per_body_parameters(const Model& model, FunctionKind kind, const Vector<Scalar>& x,
                         Vector<Scalar>& y) {
  const bool pseudo = kind == FunctionKind::pseudo_inertia;
  const std::size_t nb = std::size_t(model.n_public_bodies());
  check_size(pseudo ? "pi" : "theta", x.size(), 10 * int(nb));
  const std::size_t per = pseudo ? 16 : 10;
  y.resize(per * nb);
  for (std::size_t i = 0; i < nb; ++i) {
    if (pseudo) pseudo_inertia(x.data() + 10 * i, y.data() + per * i);
    else parameters_of_log_cholesky(x.data() + 10 * i, y.data() + per * i);
  }
}

}  // namespace detail

template <class Scalar>
void evaluate(const Model& model, Data<Scalar>& data, const FunctionName& f,
              const std::vector<Vector<Scalar>>& in, std::vector<Vector<Scalar>>& out,
              const FunctionOptions& options) {
  const FunctionSpec& s = f.spec();
  detail::check_size("inputs", in.size(), int(s.inputs.size()));
  check_options(f, options);
  if (s.needs_forward_dynamics) model.require_forward_dynamics();
  if (model.mimic) return detail::evaluate_mimic(model, data, f, in, out, options);
  out.resize(s.outputs.size());
  Vector<Scalar>& y = out[0];
  auto scalar = [&y](const Scalar& x) { y.assign(1, x); };
  const Vector<Scalar>* f_ext =  // on the algorithms' bodies (Model::public_bodies)
      in.size() > 3 ? body_wrenches_of_public_wrenches(model, data, in[3]) : nullptr;
  // --friction-parameters: joint friction and armature, the URDF's values unless a caller
  // (symbolic parameters) has set them; the forward kinds take the friction from tau
  const bool friction = options.parameters.friction;
  if (friction && data.viscous.empty()) set_friction_parameters<Scalar>(model, data, nullptr, 0);
  using K = FunctionKind;
  const bool forward = f.kind == K::forward_dynamics || f.kind == K::forward_dynamics_fext ||
                       f.kind == K::forward_dynamics_crba ||
                       f.kind == K::forward_dynamics_fext_frames ||
                       f.kind == K::forward_dynamics_contact;
  const Vector<Scalar> tau_bodies =
      friction && forward ? detail::tau_without_friction(data, in[1], in[2]) : Vector<Scalar>{};
  const Vector<Scalar>& tau = friction && forward ? tau_bodies : in.size() > 2 ? in[2] : in[0];
  switch (f.kind) {
    case K::inverse_dynamics:
    case K::inverse_dynamics_fext:
      y = rnea(model, data, in[0], in[1], in[2], f_ext);
      if (friction) add_joint_friction(data, in[1], 1.0, y);
      break;
    case K::forward_dynamics:
    case K::forward_dynamics_fext:
      y = aba(model, data, in[0], in[1], tau, f_ext);
      break;
    case K::forward_dynamics_crba:
      y = forward_dynamics_crba(model, data, in[0], in[1], tau);
      break;
    case K::mass_matrix:
      y = crba(model, data, in[0]);
      break;
    case K::coriolis:
      y = coriolis(model, data, in[0], in[1]);
      break;
    case K::gravity:
      y = gravity(model, data, in[0]);
      break;
    case K::coriolis_matrix:
      y = coriolis_matrix(model, data, in[0], in[1]);
      break;
    case K::kinetic_energy:
      scalar(kinetic_energy(model, data, in[0], in[1]));
      break;
    case K::potential_energy:
      scalar(potential_energy(model, data, in[0]));
      break;
    case K::center_of_mass: {
      const Vec3<Scalar> com = center_of_mass(model, data, in[0]);
      y.assign({com[0], com[1], com[2]});
      break;
    }
    case K::integrate:
      y = integrate(model, data, in[0], in[1]);
      break;
    case K::difference:
      y = difference(model, data, in[0], in[1]);
      break;
    case K::pose:
      forward_kinematics(model, data, in[0]);
      detail::assign_pose(frame_pose(model, data, f.frame), y);
      break;
    case K::jacobian:
    case K::jacobian_local: {
      const JacobianFrame axes =
          f.kind == K::jacobian ? JacobianFrame::world : JacobianFrame::local;
      y = frame_jacobian(model, data, in[0], f.frame, axes);
      break;
    }
    case K::velocity:
    case K::velocity_local:
      forward_kinematics(model, data, in[0], in[1]);
      detail::assign_motion(
          frame_velocity(model, data, f.frame, detail::axes_of(f.kind == K::velocity)), y);
      break;
    case K::acceleration:
    case K::acceleration_local:
      forward_kinematics(model, data, in[0], in[1], in[2]);
      detail::assign_motion(frame_classical_acceleration(
                                model, data, f.frame, detail::axes_of(f.kind == K::acceleration)),
                            y);
      break;
    case K::jacobian_dot:
    case K::jacobian_dot_local:
      y = frame_jacobian_time_variation(model, data, in[0], in[1], f.frame,
                                        detail::axes_of(f.kind == K::jacobian_dot));
      break;
    case K::center_of_mass_velocity: {
      const Vec3<Scalar> vcom = center_of_mass_velocity(model, data, in[0], in[1]);
      y.assign({vcom[0], vcom[1], vcom[2]});
      break;
    }
    case K::center_of_mass_jacobian:
      y = center_of_mass_jacobian(model, data, in[0]);
      break;
    case K::centroidal_momentum: {
      const Force<Scalar> h = centroidal_momentum(model, data, in[0], in[1]);
      y.assign({h.lin[0], h.lin[1], h.lin[2], h.ang[0], h.ang[1], h.ang[2]});
      break;
    }
    case K::centroidal_momentum_matrix:
      y = centroidal_momentum_matrix(model, data, in[0]);
      break;
    case K::centroidal_momentum_matrix_dot:
      y = centroidal_momentum_matrix_dot(model, data, in[0], in[1]);
      break;
    case K::inverse_dynamics_fext_frames:
    case K::forward_dynamics_fext_frames: {
      const Vector<Scalar>& f_bodies =
          body_wrenches_of_frame_wrenches(model, data, in[0], options.fext_frames, in[3]);
      y = f.kind == K::inverse_dynamics_fext_frames
              ? rnea(model, data, in[0], in[1], in[2], &f_bodies)
              : aba(model, data, in[0], in[1], tau, &f_bodies);
      if (friction && !forward) add_joint_friction(data, in[1], 1.0, y);
      break;
    }
    case K::forward_dynamics_contact:
      y = forward_dynamics_contact(model, data, in[0], in[1], tau, options.contacts);
      out[1] = data.lambda_c;
      break;
    case K::impulse_dynamics:
      y = impulse_dynamics(model, data, in[0], in[1], options.contacts);
      out[1] = data.lambda_c;
      break;
    case K::regressor:
    case K::kinetic_energy_regressor:
    case K::potential_energy_regressor:
      detail::identified_regressor(model, data, f.kind, in, options.parameters, y);
      break;
    case K::base_regressor:
      detail::base_regressor(model, data, in, options.parameters, y);
      break;
    case K::pseudo_inertia:
    case K::inertial_parameters_from_log_cholesky:
      detail::per_body_parameters(model, f.kind, in[0], y);
      break;
    case K::passive_forces:
      y = passive_forces(model, data, in[0], in[1]);
      break;
  }
}

}  // namespace casadyn

#include "casadyn/catalogue/mimic.hxx"  // detail::evaluate_mimic

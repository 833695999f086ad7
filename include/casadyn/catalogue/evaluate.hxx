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

// The regressors of pi with the blocks it holds besides the bodies (identification.hxx).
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

// One evaluation, as a table entry's evaluate sees it: the inputs in the row's order, the
// outputs sized for it, and what several rows share.
template <class Scalar>
struct Call {
  const Model& model;
  Data<Scalar>& data;
  const FunctionName& f;
  const std::vector<Vector<Scalar>>& in;
  std::vector<Vector<Scalar>>& out;
  const FunctionOptions& options;

  Vector<Scalar>& y() { return out[0]; }
  void scalar(const Scalar& x) { out[0].assign(1, x); }
  // f_ext (input 3) on the algorithms' bodies (Model::public_bodies)
  const Vector<Scalar>* f_ext() { return body_wrenches_of_public_wrenches(model, data, in[3]); }
  // f_frames (input 3, at options.fext_frames) as body wrenches
  const Vector<Scalar>* f_frames() {
    return &body_wrenches_of_frame_wrenches(model, data, in[0], options.fext_frames, in[3]);
  }
  // forward dynamics' tau (input 2), less the joint friction with --friction-parameters: what
  // forward dynamics leaves the bodies
  const Vector<Scalar>& tau() {
    if (!options.parameters.friction) return in[2];
    tau_bodies = detail::tau_without_friction(data, in[1], in[2]);
    return tau_bodies;
  }
  // inverse dynamics' y plus the joint friction with --friction-parameters
  void add_friction() {
    if (options.parameters.friction) add_joint_friction(data, in[1], 1.0, out[0]);
  }
  // a frame function's axes: world for the unsuffixed kinds (LOCAL_WORLD_ALIGNED), the frame's
  // for the _local ones
  JacobianFrame axes(FunctionKind world_kind) const {
    return f.kind == world_kind ? JacobianFrame::world : JacobianFrame::local;
  }

  Vector<Scalar> tau_bodies;  // tau()'s, with friction
};

template <class Scalar>
void evaluate(const Model& model, Data<Scalar>& data, const FunctionName& f,
              const std::vector<Vector<Scalar>>& in, std::vector<Vector<Scalar>>& out,
              const FunctionOptions& options) {
  const CatalogueEntry<Scalar>& entry =
      catalogue_entries<Scalar>().at(static_cast<std::size_t>(f.kind));
  const FunctionSpec& s = entry.spec;
  detail::check_size("inputs", in.size(), int(s.inputs.size()));
  check_options(f, options);
  if (s.needs_forward_dynamics) model.require_forward_dynamics();
  if (model.mimic) return detail::evaluate_mimic(model, data, f, in, out, options);
  out.resize(s.outputs.size());
  // --friction-parameters: joint friction and armature, the URDF's values unless a caller
  // (symbolic parameters) has set them
  if (options.parameters.friction && data.viscous.empty())
    set_friction_parameters<Scalar>(model, data, nullptr, 0);
  Call<Scalar> call{model, data, f, in, out, options, {}};
  entry.evaluate(call);
}

}  // namespace casadyn

#include "casadyn/catalogue/mimic.hxx"  // detail::evaluate_mimic
#include "casadyn/catalogue/table.hxx"  // catalogue_entries

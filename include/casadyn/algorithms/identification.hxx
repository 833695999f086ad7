// The identified parameters beyond the bodies' (docs/identification.md):
// payloads (a rigid body's 10 parameters at a frame) and joint friction (viscous fv, Coulomb
// fc, armature Ia), with pi = [bodies; payloads; fv; fc; Ia] (base_parameters.hpp), in the
// dynamics and in the regressors, so that tau = Y pi still holds exactly.
#pragma once

#include <array>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/algorithms/inertial_parameters.hxx"

namespace casadyn {

// The Coulomb model: fc tanh(v / eps) instead of fc sign(v), smooth for gradient-based
// optimisers and CasADi's AD; within 4.2e-9 fc of sign(v) for |v| >= 10 eps.
inline constexpr double kCoulombVelocity = 0.01;  // eps, rad/s or m/s

template <class Scalar>
Scalar coulomb_sign(const Scalar& v) {
  return ScalarTraits<Scalar>::tanh(v * Scalar(1.0 / kCoulombVelocity));
}

// T (10 x 10, column-major): the parameters in a body's frame about its origin of a payload
// whose parameters are given in the frame X_body_frame about that frame's origin; linear,
// pi_body = T pi_payload.
inline std::array<double, 100> payload_map(const Transform<double>& X_body_frame) {
  std::array<double, 100> T{};
  for (int c = 0; c < 10; ++c) {
    double unit[10] = {};
    unit[c] = 1.0;
    parameters_of_inertia(X_body_frame.act(inertia_of_parameters(unit)), T.data() + 10 * c);
  }
  return T;
}

// The joint parameters into data (per v index; zero where a dof has none): viscous, coulomb
// and armature from pi's friction blocks (after `offset` entries), or the URDF's values
// (identified_parameters) where pi is null.
template <class Scalar>
void set_friction_parameters(const Model& model, Data<Scalar>& data, const Scalar* pi, int offset) {
  const std::size_t nv = std::size_t(model.nv), nd = friction_dofs(model).size();
  data.viscous.assign(nv, Scalar(0.0)), data.coulomb.assign(nv, Scalar(0.0));
  data.armature.clear();  // the model's, where pi does not give it
  for (const double x : model.dof_armature()) data.armature.push_back(Scalar(x));
  std::size_t k = 0;  // the friction dof (friction_dofs' order: the 1-dof joints in q order)
  for (const Body& body : model.bodies) {
    if (body.joint.nv != 1) continue;
    const std::size_t i = std::size_t(body.joint.idx_v);
    if (pi) {
      const Scalar* p = pi + offset;
      data.viscous[i] = p[k], data.coulomb[i] = p[nd + k], data.armature[i] = p[2 * nd + k];
    } else {
      data.viscous[i] = Scalar(body.joint.damping), data.coulomb[i] = Scalar(body.joint.friction);
    }
    ++k;
  }
}

// The body inertias (and with friction the joint parameters) made of pi: each body its block,
// plus every payload's block moved into the body of its frame.
template <class Scalar>
void set_identified_parameters(const Model& model, Data<Scalar>& data,
                               const ParameterOptions& options, const Scalar* pi) {
  const int nb = model.n_public_bodies();
  if (model.public_bodies.empty()) {
    for (int i = 0; i < nb; ++i) data.I[std::size_t(i)] = inertia_of_parameters(pi + 10 * i);
  } else {  // MJCF: each MuJoCo body's block moved into the algorithms' body it moves with
    for (Inertia<Scalar>& I : data.I) I = Inertia<Scalar>();
    for (int b = 0; b < nb; ++b) {
      const PublicBody& pub = model.public_bodies[std::size_t(b)];
      if (pub.body < 0) continue;
      data.I[std::size_t(pub.body)] +=
          Transform<Scalar>::cast(pub.X_body_public).act(inertia_of_parameters(pi + 10 * b));
    }
  }
  for (std::size_t p = 0; p < options.payloads.size(); ++p) {
    const Frame& frame = model.frames[std::size_t(options.payloads[p])];
    const Inertia<Scalar> Y = inertia_of_parameters(pi + 10 * (nb + int(p)));
    data.I[std::size_t(frame.body)] += data.X_body_frame[std::size_t(options.payloads[p])].act(Y);
  }
  if (options.friction)
    set_friction_parameters(model, data, pi, 10 * (nb + int(options.payloads.size())));
}

// tau += fv v + fc tanh(v / eps) (sign = 1), or tau -= fv v + fc tanh(v / eps) (sign = -1:
// the torque forward dynamics has left for the bodies). The armature's Ia a is rnea's.
template <class Scalar>
void add_joint_friction(const Data<Scalar>& data, const Vector<Scalar>& v, double sign,
                        Vector<Scalar>& tau) {
  for (std::size_t i = 0; i < tau.size(); ++i) {
    const Scalar t = data.viscous[i] * v[i] + data.coulomb[i] * coulomb_sign(v[i]);
    tau[i] = tau[i] + Scalar(sign) * t;
  }
}

// The regressor of the extended pi (rows x parameter_count, column-major) from the bodies'
// (rows x 10 nb, `Y`): payload p's columns are its body's times payload_map, then per friction
// dof the columns `viscous`, `coulomb`, `armature` of its row (nullptr: zero; `rows` 1 for the
// energy regressors, whose friction columns are row 0).
template <class Scalar>
void extend_regressor(const Model& model, const ParameterOptions& options, int rows,
                      const Vector<Scalar>& Y, const Vector<Scalar>* viscous,
                      const Vector<Scalar>* coulomb, const Vector<Scalar>* armature,
                      Vector<Scalar>& Y_ext) {
  const std::size_t r = std::size_t(rows), nb = std::size_t(model.n_public_bodies());
  const std::vector<int> dofs = options.friction ? friction_dofs(model) : std::vector<int>{};
  const std::size_t np = options.payloads.size(), nd = dofs.size();
  Y_ext.assign(r * std::size_t(parameter_count(model, options)), Scalar(0.0));
  // the columns of a rigid body at X_body_frame in `body`: that body's times payload_map
  auto moved = [&](int body, const Transform<double>& X_body_frame, std::size_t block) {
    const std::array<double, 100> T = payload_map(X_body_frame);
    const Scalar* Yb = Y.data() + r * 10 * std::size_t(body);
    Scalar* out = Y_ext.data() + r * 10 * block;
    for (std::size_t c = 0; c < 10; ++c)
      for (std::size_t k = 0; k < 10; ++k) {
        if (T[10 * c + k] == 0.0) continue;
        for (std::size_t i = 0; i < r; ++i)
          out[r * c + i] = out[r * c + i] + Scalar(T[10 * c + k]) * Yb[r * k + i];
      }
  };
  if (model.public_bodies.empty()) {
    std::copy(Y.begin(), Y.begin() + std::ptrdiff_t(r * 10 * nb), Y_ext.begin());
  } else {  // MJCF: each MuJoCo body as a rigid body in the algorithms' body it moves with
    for (std::size_t b = 0; b < nb; ++b) {
      const PublicBody& pub = model.public_bodies[b];
      if (pub.body >= 0) moved(pub.body, pub.X_body_public, b);
    }
  }
  for (std::size_t p = 0; p < np; ++p) {
    const Frame& frame = model.frames[std::size_t(options.payloads[p])];
    moved(frame.body, frame.X_body_frame, nb + p);
  }
  Scalar* friction = Y_ext.data() + r * 10 * (nb + np);
  const std::array<const Vector<Scalar>*, 3> columns{viscous, coulomb, armature};
  for (std::size_t b = 0; b < 3; ++b)
    for (std::size_t k = 0; k < nd; ++k) {
      const std::size_t i = std::size_t(dofs[k]);
      if (columns[b]) friction[r * (b * nd + k) + (rows == 1 ? 0 : i)] = (*columns[b])[i];
    }
}

}  // namespace casadyn

// The function catalogue's table (docs/catalogue.md): one row per function, with everything
// the library decides by function — its name, inputs and outputs in the model's terms, what it
// needs and what enters it, its instruction estimate, and its evaluation on any scalar (double:
// eval, the bench, Python; casadi::SX: SymbolicDynamics). Adding a function is one algorithm
// file and one row here (docs/design.md "Adding a function"). Included by evaluate.hxx;
// compiled for double in src/catalogue/instantiate.cpp and for casadi::SX in
// src/symbolic/instantiate_sx.cpp.
#pragma once

#include "casadyn/algorithms/nonlinear_effects.hxx"
#include "casadyn/catalogue/evaluate.hxx"

namespace casadyn {

namespace table {

constexpr Dim k1{Dim::constant, 1}, k3{Dim::constant, 3}, k4{Dim::constant, 4},
    k6{Dim::constant, 6}, kNq{Dim::nq, 0}, kNv{Dim::nv, 0}, kNb{Dim::nb, 0}, kNf{Dim::frames, 0},
    kNc{Dim::contact_rows, 0}, k4Nb{Dim::per_body, 4}, k10Nb{Dim::per_body, 10},
    kPi{Dim::parameters, 0}, kBase{Dim::base, 0};

// The arguments that several functions share (a and tau are inputs of some, outputs of others).
constexpr ArgumentSpec q{"q", kNq, k1, true}, v{"v", kNv, k1}, a{"a", kNv, k1}, tau{"tau", kNv, k1},
    f_ext{"f_ext", k6, kNb}, twist{"twist", k6, k1}, acceleration{"acceleration", k6, k1},
    f_frames{"f_frames", k6, kNf}, pi{"pi", k10Nb, k1};

// A row's properties, or-ed: FunctionSpec's flags.
enum : unsigned {
  kNone = 0,
  kFrame = 1u << 0,    // per_frame
  kDefault = 1u << 1,  // in_default_set
  kForward = 1u << 2,  // needs_forward_dynamics
  kInertia = 1u << 3,  // depends_on_inertia
  kGravity = 1u << 4,  // depends_on_gravity
  kNoMimic = 1u << 5,  // refused under --mimic
  kDynamics = kDefault | kInertia | kGravity,
};

inline FunctionSpec spec(FunctionKind kind, const char* name, std::vector<ArgumentSpec> inputs,
                         std::vector<ArgumentSpec> outputs, unsigned flags,
                         EstimateTerms (*estimate)(const TreeSize&, const FunctionName&),
                         double (*analytical)(const TreeSize&, double, bool) = nullptr) {
  return {kind,
          name,
          (flags & kFrame) != 0,
          std::move(inputs),
          std::move(outputs),
          (flags & kForward) != 0,
          (flags & kDefault) != 0,
          (flags & kInertia) != 0,
          (flags & kGravity) != 0,
          (flags & kNoMimic) == 0,
          estimate,
          analytical};
}

// The estimates' shared terms, coefficients fitted on UR5, Panda, chains and Talos
// (docs/generate.md "Resource limits"): inverse dynamics; forward dynamics; CRBA with its
// factor; the analytical derivatives (catalogue/derivatives.hxx, fitted on the 30- and 60-DOF
// chains): RNEA's derivatives, f_ext's columns, and forward dynamics' -M^-1 solves, per column
// of q, v, tau (and f_ext), one column's with a solve kernel.
inline double id_cost(const TreeSize& t) { return 140 * t.nv; }
inline double fd_cost(const TreeSize& t) { return 220 * t.nv + 6.3 * t.sum_depth; }
inline double crba_cost(const TreeSize& t) { return id_cost(t) + 20 * t.sum_depth + t.sum_depth2; }
inline double rnea_derivatives_cost(const TreeSize& t) { return 1120 * t.nv + 59 * t.mass_entries; }
inline double wrench_cost(const TreeSize& t) { return 72 * t.sum_depth; }
inline double solve_cost(const TreeSize& t, bool kernel, double columns) {
  return 4 * t.sum_depth * (kernel ? 1 : columns);
}
inline double frame_depth(const TreeSize& t, const FunctionName& f) {
  return t.frame_depth.at(std::size_t(f.frame));
}

// The frame kinds of the two axes (world for the unsuffixed kind, named in `World`, the frame's
// for the _local one): one estimate and one evaluation for both rows of each pair. Forward
// kinematics to the frame's body and, for J-dot, a few times a Jacobian (not fitted).
inline EstimateTerms frame_motion_estimate(const TreeSize& t, const FunctionName& f) {
  return {20 + 90 * frame_depth(t, f), 2 * frame_depth(t, f), 1.3};
}
inline EstimateTerms jacobian_dot_estimate(const TreeSize& t, const FunctionName& f) {
  return {20 + 200 * frame_depth(t, f), 2 * frame_depth(t, f), 1.3};
}

template <class Scalar, FunctionKind World>
void frame_velocity_row(Call<Scalar>& c) {
  forward_kinematics(c.model, c.data, c.in[0], c.in[1]);
  detail::assign_motion(frame_velocity(c.model, c.data, c.f.frame, c.axes(World)), c.y());
}

template <class Scalar, FunctionKind World>
void frame_acceleration_row(Call<Scalar>& c) {
  forward_kinematics(c.model, c.data, c.in[0], c.in[1], c.in[2]);
  detail::assign_motion(frame_classical_acceleration(c.model, c.data, c.f.frame, c.axes(World)),
                        c.y());
}

template <class Scalar, FunctionKind World>
void jacobian_dot_row(Call<Scalar>& c) {
  c.y() =
      frame_jacobian_time_variation(c.model, c.data, c.in[0], c.in[1], c.f.frame, c.axes(World));
}

}  // namespace table

template <class Scalar>
const std::vector<CatalogueEntry<Scalar>>& catalogue_entries() {
  using namespace table;
  using K = FunctionKind;
  using C = Call<Scalar>;
  using T = const TreeSize&;
  using F = const FunctionName&;
  // spec(kind, name, inputs, outputs, flags, estimate[, analytical estimate]), evaluate
  static const std::vector<CatalogueEntry<Scalar>> rows = {
      {spec(K::inverse_dynamics, "inverse_dynamics", {q, v, a}, {tau}, kDynamics,
            [](T t, F) { return EstimateTerms{id_cost(t), 3 * t.coupling(), 0.43}; },
            [](T t, double, bool) { return rnea_derivatives_cost(t); }),
       [](C& c) {
         c.y() = rnea(c.model, c.data, c.in[0], c.in[1], c.in[2]);
         c.add_friction();
       }},
      {spec(K::inverse_dynamics_fext, "inverse_dynamics_fext", {q, v, a, f_ext}, {tau}, kDynamics,
            [](T t, F) { return EstimateTerms{id_cost(t) + 10 * t.nb, 3 * t.coupling(), 0.43}; },
            [](T t, double, bool) { return rnea_derivatives_cost(t) + wrench_cost(t); }),
       [](C& c) {
         c.y() = rnea(c.model, c.data, c.in[0], c.in[1], c.in[2], c.f_ext());
         c.add_friction();
       }},
      {spec(K::forward_dynamics, "forward_dynamics", {q, v, tau}, {a}, kDynamics | kForward,
            [](T t, F) { return EstimateTerms{fd_cost(t), 3 * t.coupling(), 0.35}; },
            [](T t, double f, bool kernel) {
              return f + rnea_derivatives_cost(t) + solve_cost(t, kernel, 3 * t.nv);
            }),
       [](C& c) { c.y() = aba(c.model, c.data, c.in[0], c.in[1], c.tau()); }},
      {spec(K::forward_dynamics_fext, "forward_dynamics_fext", {q, v, tau, f_ext}, {a},
            kDynamics | kForward,
            [](T t, F) { return EstimateTerms{fd_cost(t) + 10 * t.nb, 3 * t.coupling(), 0.4}; },
            [](T t, double f, bool kernel) {
              return f + rnea_derivatives_cost(t) + wrench_cost(t) +
                     solve_cost(t, kernel, 3 * t.nv + 6 * t.nb);
            }),
       [](C& c) {
         const Vector<Scalar>* f_ext = c.f_ext();
         c.y() = aba(c.model, c.data, c.in[0], c.in[1], c.tau(), f_ext);
       }},
      {spec(K::forward_dynamics_crba, "forward_dynamics_crba", {q, v, tau}, {a},
            kDynamics | kForward,
            [](T t, F) { return EstimateTerms{crba_cost(t), 3 * t.coupling(), 0.39}; },
            [](T t, double f, bool kernel) {
              return f + rnea_derivatives_cost(t) + solve_cost(t, kernel, 3 * t.nv);
            }),
       [](C& c) { c.y() = forward_dynamics_crba(c.model, c.data, c.in[0], c.in[1], c.tau()); }},
      {spec(K::mass_matrix, "mass_matrix", {q}, {{"M", kNv, kNv}}, kDefault | kInertia,
            [](T t, F) {
              return EstimateTerms{20 * t.sum_depth + t.mass_entries, t.coupling(), 0.5};
            }),
       [](C& c) { c.y() = crba(c.model, c.data, c.in[0]); }},
      {spec(K::coriolis, "coriolis", {q, v}, {{"c", kNv, k1}}, kDefault | kInertia,
            [](T t, F) { return EstimateTerms{id_cost(t), 2 * t.coupling(), 0.65}; },
            [](T t, double, bool) { return 0.75 * rnea_derivatives_cost(t); }),
       [](C& c) { c.y() = coriolis(c.model, c.data, c.in[0], c.in[1]); }},
      {spec(K::gravity, "gravity", {q}, {{"g", kNv, k1}}, kDynamics,
            [](T t, F) {
              return EstimateTerms{12 * t.nv + 0.7 * t.sum_depth, t.coupling(), 0.45};
            },
            [](T t, double, bool) { return 0.12 * rnea_derivatives_cost(t); }),
       [](C& c) { c.y() = gravity(c.model, c.data, c.in[0]); }},
      {spec(K::coriolis_matrix, "coriolis_matrix", {q, v}, {{"C", kNv, kNv}}, kDefault | kInertia,
            [](T t, F) {
              return EstimateTerms{316 * t.nv + 42.6 * t.sum_depth, 2 * t.coupling(), 0.8};
            }),
       [](C& c) { c.y() = coriolis_matrix(c.model, c.data, c.in[0], c.in[1]); }},
      // Scalar and 3-vector outputs: their derivatives are a small multiple of the function.
      {spec(K::kinetic_energy, "kinetic_energy", {q, v}, {{"T", k1, k1}}, kDefault | kInertia,
            [](T t, F) { return EstimateTerms{50 * t.nv, 1, 1}; }),
       [](C& c) { c.scalar(kinetic_energy(c.model, c.data, c.in[0], c.in[1])); }},
      {spec(K::potential_energy, "potential_energy", {q}, {{"U", k1, k1}}, kDynamics,
            [](T t, F) { return EstimateTerms{16 * t.nv, 1, 0.6}; }),
       [](C& c) { c.scalar(potential_energy(c.model, c.data, c.in[0])); }},
      {spec(K::center_of_mass, "center_of_mass", {q}, {{"com", k3, k1}}, kDefault | kInertia,
            [](T t, F) { return EstimateTerms{40 * t.nv, 1, 0.8}; }),
       [](C& c) {
         const Vec3<Scalar> com = center_of_mass(c.model, c.data, c.in[0]);
         c.y().assign({com[0], com[1], com[2]});
       }},
      // per floating joint about 150 instructions, per other joint 1 to 20
      {spec(K::integrate, "integrate", {q, {"dv", kNv, k1}}, {{"q_next", kNq, k1, true}},
            kDefault, [](T t, F) { return EstimateTerms{2 * t.nq + 150 * t.ball_joints, 1, 1}; }),
       [](C& c) { c.y() = integrate(c.model, c.data, c.in[0], c.in[1]); }},
      {spec(K::difference, "difference", {{"q0", kNq, k1, true}, {"q1", kNq, k1, true}},
            {{"dv", kNv, k1}}, kDefault,
            [](T t, F) { return EstimateTerms{2 * t.nq + 150 * t.ball_joints, 1, 1}; }),
       [](C& c) { c.y() = difference(c.model, c.data, c.in[0], c.in[1]); }},
      {spec(K::pose, "pose", {q}, {{"T", k4, k4}}, kFrame | kDefault,
            [](T t, F f) {
              return EstimateTerms{20 + 30 * frame_depth(t, f), frame_depth(t, f), 0.55};
            }),
       [](C& c) {
         forward_kinematics(c.model, c.data, c.in[0]);
         detail::assign_pose(frame_pose(c.model, c.data, c.f.frame), c.y());
       }},
      {spec(K::jacobian, "jacobian", {q}, {{"J", k6, kNv}}, kFrame | kDefault,
            [](T t, F f) {
              return EstimateTerms{20 + 45 * frame_depth(t, f), frame_depth(t, f), 1.0};
            }),
       [](C& c) {
         c.y() = frame_jacobian(c.model, c.data, c.in[0], c.f.frame, JacobianFrame::world);
       }},
      {spec(K::jacobian_local, "jacobian_local", {q}, {{"J", k6, kNv}}, kFrame | kDefault,
            [](T t, F f) {
              return EstimateTerms{20 + 70 * frame_depth(t, f), frame_depth(t, f), 1.3};
            }),
       [](C& c) {
         c.y() = frame_jacobian(c.model, c.data, c.in[0], c.f.frame, JacobianFrame::local);
       }},
      // Generated only when named (not fitted); the centroidal functions walk the whole tree.
      {spec(K::velocity, "velocity", {q, v}, {twist}, kFrame, frame_motion_estimate),
       frame_velocity_row<Scalar, K::velocity>},
      {spec(K::velocity_local, "velocity_local", {q, v}, {twist}, kFrame, frame_motion_estimate),
       frame_velocity_row<Scalar, K::velocity>},
      {spec(K::acceleration, "acceleration", {q, v, a}, {acceleration}, kFrame,
            frame_motion_estimate),
       frame_acceleration_row<Scalar, K::acceleration>},
      {spec(K::acceleration_local, "acceleration_local", {q, v, a}, {acceleration}, kFrame,
            frame_motion_estimate),
       frame_acceleration_row<Scalar, K::acceleration>},
      {spec(K::jacobian_dot, "jacobian_dot", {q, v}, {{"dJ", k6, kNv}}, kFrame,
            jacobian_dot_estimate),
       jacobian_dot_row<Scalar, K::jacobian_dot>},
      {spec(K::jacobian_dot_local, "jacobian_dot_local", {q, v}, {{"dJ", k6, kNv}}, kFrame,
            jacobian_dot_estimate),
       jacobian_dot_row<Scalar, K::jacobian_dot>},
      {spec(K::center_of_mass_velocity, "center_of_mass_velocity", {q, v}, {{"vcom", k3, k1}},
            kInertia, [](T t, F) { return EstimateTerms{80 * t.nv, 2, 1}; }),
       [](C& c) {
         const Vec3<Scalar> vcom = center_of_mass_velocity(c.model, c.data, c.in[0], c.in[1]);
         c.y().assign({vcom[0], vcom[1], vcom[2]});
       }},
      {spec(K::center_of_mass_jacobian, "center_of_mass_jacobian", {q}, {{"Jcom", k3, kNv}},
            kInertia,
            [](T t, F) {
              return EstimateTerms{150 * t.nv + 20 * t.sum_depth, t.coupling(), 1.3};
            }),
       [](C& c) { c.y() = center_of_mass_jacobian(c.model, c.data, c.in[0]); }},
      {spec(K::centroidal_momentum, "centroidal_momentum", {q, v}, {{"h", k6, k1}}, kInertia,
            [](T t, F) { return EstimateTerms{80 * t.nv, 2, 1}; }),
       [](C& c) {
         const Force<Scalar> h = centroidal_momentum(c.model, c.data, c.in[0], c.in[1]);
         c.y().assign({h.lin[0], h.lin[1], h.lin[2], h.ang[0], h.ang[1], h.ang[2]});
       }},
      {spec(K::centroidal_momentum_matrix, "centroidal_momentum_matrix", {q}, {{"Ag", k6, kNv}},
            kInertia,
            [](T t, F) {
              return EstimateTerms{150 * t.nv + 20 * t.sum_depth, t.coupling(), 1.3};
            }),
       [](C& c) { c.y() = centroidal_momentum_matrix(c.model, c.data, c.in[0]); }},
      {spec(K::centroidal_momentum_matrix_dot, "centroidal_momentum_matrix_dot", {q, v},
            {{"dAg", k6, kNv}}, kInertia,
            [](T t, F) {
              return EstimateTerms{400 * t.nv + 20 * t.sum_depth, t.coupling(), 1.3};
            }),
       [](C& c) { c.y() = centroidal_momentum_matrix_dot(c.model, c.data, c.in[0], c.in[1]); }},
      {spec(K::inverse_dynamics_fext_frames, "inverse_dynamics_fext_frames", {q, v, a, f_frames},
            {tau}, kInertia | kGravity,
            [](T t, F) { return EstimateTerms{id_cost(t) + 40 * t.nb, 3 * t.coupling(), 0.43}; }),
       [](C& c) {
         const Vector<Scalar>* f_bodies = c.f_frames();
         c.y() = rnea(c.model, c.data, c.in[0], c.in[1], c.in[2], f_bodies);
         c.add_friction();
       }},
      {spec(K::forward_dynamics_fext_frames, "forward_dynamics_fext_frames",
            {q, v, tau, f_frames}, {a}, kInertia | kGravity | kForward,
            [](T t, F) { return EstimateTerms{fd_cost(t) + 10 * t.nb, 3 * t.coupling(), 0.4}; }),
       [](C& c) {
         const Vector<Scalar>& tau_bodies = c.tau();
         const Vector<Scalar>* f_bodies = c.f_frames();
         c.y() = aba(c.model, c.data, c.in[0], c.in[1], tau_bodies, f_bodies);
       }},
      // CRBA, L^T D L, and per contact row a Jacobian and a solve
      {spec(K::forward_dynamics_contact, "forward_dynamics_contact", {q, v, tau},
            {a, {"lambda", kNc, k1}}, kInertia | kGravity | kForward | kNoMimic,
            [](T t, F) {
              return EstimateTerms{crba_cost(t) + 6 * (200 * t.nv + 2 * t.sum_depth),
                                   3 * t.coupling(), 0.6};
            }),
       [](C& c) {
         c.y() = forward_dynamics_contact(c.model, c.data, c.in[0], c.in[1], c.tau(),
                                          c.options.contacts);
         c.out[1] = c.data.lambda_c;
       }},
      {spec(K::impulse_dynamics, "impulse_dynamics", {q, v},
            {{"v_plus", kNv, k1}, {"impulse", kNc, k1}}, kInertia | kForward | kNoMimic,
            [](T t, F) {
              return EstimateTerms{crba_cost(t) + 6 * (200 * t.nv + 2 * t.sum_depth),
                                   3 * t.coupling(), 0.6};
            }),
       [](C& c) {
         c.y() = impulse_dynamics(c.model, c.data, c.in[0], c.in[1], c.options.contacts);
         c.out[1] = c.data.lambda_c;
       }},
      // System identification (algorithms/regressor.hxx, inertial_parameters.hxx,
      // base_parameters.hpp). The regressors: 10 forces carried from each body to each
      // ancestor, fitted on the 30-DOF chain (over on the robots with short limbs).
      {spec(K::regressor, "regressor", {q, v, a}, {{"Y", kNv, kPi}}, kGravity,
            [](T t, F) {
              return EstimateTerms{50 * t.nv + 280 * t.sum_depth, 3 * t.coupling(), 0.5};
            }),
       [](C& c) {
         detail::identified_regressor(c.model, c.data, c.f.kind, c.in, c.options.parameters,
                                      c.y());
       }},
      {spec(K::kinetic_energy_regressor, "kinetic_energy_regressor", {q, v}, {{"Y", k1, kPi}},
            kNone, [](T t, F) { return EstimateTerms{125 * t.nv, 1, 1}; }),
       [](C& c) {
         detail::identified_regressor(c.model, c.data, c.f.kind, c.in, c.options.parameters,
                                      c.y());
       }},
      {spec(K::potential_energy_regressor, "potential_energy_regressor", {q}, {{"Y", k1, kPi}},
            kGravity, [](T t, F) { return EstimateTerms{125 * t.nv, 1, 1}; }),
       [](C& c) {
         detail::identified_regressor(c.model, c.data, c.f.kind, c.in, c.options.parameters,
                                      c.y());
       }},
      {spec(K::base_regressor, "base_regressor", {q, v, a}, {{"Y_b", kNv, kBase}},
            kGravity | kNoMimic,
            [](T t, F) {
              return EstimateTerms{50 * t.nv + 280 * t.sum_depth, 3 * t.coupling(), 0.5};
            }),
       [](C& c) { detail::base_regressor(c.model, c.data, c.in, c.options.parameters, c.y()); }},
      {spec(K::pseudo_inertia, "pseudo_inertia", {pi}, {{"J", k4, k4Nb}}, kNone,
            [](T t, F) { return EstimateTerms{40 * t.nb, 1, 1}; }),
       [](C& c) { detail::per_body_parameters(c.model, c.f.kind, c.in[0], c.y()); }},
      {spec(K::inertial_parameters_from_log_cholesky, "inertial_parameters_from_log_cholesky",
            {{"theta", k10Nb, k1}}, {pi}, kNone,
            [](T t, F) { return EstimateTerms{40 * t.nb, 1, 1}; }),
       [](C& c) { detail::per_body_parameters(c.model, c.f.kind, c.in[0], c.y()); }},
      // per dof a spring and a damper, a quaternion's log per ball joint
      {spec(K::passive_forces, "passive_forces", {q, v}, {{"tau_passive", kNv, k1}}, kNone,
            [](T t, F) { return EstimateTerms{4 * t.nv + 150 * t.ball_joints, 1, 1}; }),
       [](C& c) { c.y() = passive_forces(c.model, c.data, c.in[0], c.in[1]); }},
      {spec(K::nonlinear_effects, "nonlinear_effects", {q, v}, {{"nle", kNv, k1}},
            kInertia | kGravity,
            [](T t, F) { return EstimateTerms{id_cost(t), 2 * t.coupling(), 0.65}; }),
       [](C& c) {
         nonlinear_effects(c.model, c.data, c.in[0], c.in[1], c.y());
         c.add_friction();
       }},
  };
  return rows;
}

}  // namespace casadyn

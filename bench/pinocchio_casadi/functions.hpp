// casadyn-bench-pinocchio-casadi: Pinocchio's algorithms instantiated on casadi::SX (what
// pinocchio.casadi and casadi_kin_dyn do), one translation unit per algorithm so that the
// template-heavy compile runs in parallel. Each builder takes the parsed model on double and
// returns a casadi::Function with casadyn's name, inputs and outputs (CSE on).
#pragma once

#include <casadi/casadi.hpp>
#include <pinocchio/multibody/model.hpp>

#include <vector>

namespace casadyn::bench::pinocchio_casadi {

// inverse_dynamics(q, v, a) -> tau                        rnea
casadi::Function inverse_dynamics(const pinocchio::Model& model);
// forward_dynamics(q, v, tau) -> a                        aba
casadi::Function forward_dynamics(const pinocchio::Model& model);
// mass_matrix(q) -> M (both triangles)                    crba
casadi::Function mass_matrix(const pinocchio::Model& model);
// inverse_dynamics_derivatives(q, v, a) -> dtau_dq, dtau_dv, dtau_da   computeRNEADerivatives
casadi::Function inverse_dynamics_derivatives(const pinocchio::Model& model);
// forward_dynamics_derivatives(q, v, tau) -> da_dq, da_dv, da_dtau     computeABADerivatives
casadi::Function forward_dynamics_derivatives(const pinocchio::Model& model);

// The five functions in this order, each with its builder where this build has it
// (offered_all.cpp; offered_smoke.cpp, CASADYN_BENCH_PINOCCHIO_CASADI=SMOKE: inverse_dynamics
// only, the others nullptr: the worker reports them in "not_built").
struct Offered {
  const char* name;
  casadi::Function (*build)(const pinocchio::Model& model);
};
const std::vector<Offered>& offered();

}  // namespace casadyn::bench::pinocchio_casadi

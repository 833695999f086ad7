// The base parameters: the combinations of the inertial parameters pi that inverse dynamics
// depends on (Gautier 1990; Khalil & Dombre, "Modeling, identification and control of robots",
// ch. 12), found numerically: the regressor stacked on random samples (fixed seed), QR with
// column pivoting, rank at |R_kk| <= tolerance |R_00|. Double only, computed once per model.
#pragma once

#include <vector>

#include "casadyn/model/model.hpp"

namespace casadyn {

// What the identified parameters pi hold besides the bodies' 10 nb (docs/identification.md): pi =
// [bodies (10 nb); payloads (10 each); fv; fc; Ia (one per 1-dof joint each, friction)].
// any_gravity: base parameters valid for every gravity vector (symbolic gravity), not only the
// model's.
struct ParameterOptions {
  std::vector<int> payloads;  // frames (indices in Model::frames) of a payload's 10-block
  bool friction = false;      // viscous fv, Coulomb fc and armature Ia per 1-dof joint
  bool any_gravity = false;
  bool operator==(const ParameterOptions& o) const {
    return payloads == o.payloads && friction == o.friction && any_gravity == o.any_gravity;
  }
};

// The v indices of the dofs of friction parameters: every revolute, continuous or prismatic
// joint's, in q order (floating and planar joints have none).
std::vector<int> friction_dofs(const Model& model);
// The length of pi: 10 nb (nb the interface's bodies) + 10 payloads + 3 friction dofs.
int parameter_count(const Model& model, const ParameterOptions& options);
// The model's values of that pi: the bodies' (inertial_parameters(model)), 0 for payloads, and
// fv = damping, fc = friction (URDF's <dynamics>; MJCF's damping, frictionloss), Ia = the
// joint's armature (MJCF's; 0 for URDF).
std::vector<double> identified_parameters(const Model& model, const ParameterOptions& options);
// Throws ModelError where a payload's frame is fixed to the world (no effect on any torque).
void check_payloads(const Model& model, const std::vector<int>& frames);

struct BaseParameters {
  int count = 0;               // the number of base parameters
  int parameters = 0;          // the length of pi (parameter_count)
  double tolerance = 0;        // the rank cut, relative to |R_00|
  int samples = 0;             // (q, v, a) samples stacked
  double smallest_kept = 0;    // min |R_kk| / |R_00| over the kept columns
  double largest_dropped = 0;  // max |R_kk| / |R_00| over the others (0 where none)
  std::vector<int> columns;    // the regressor columns kept (indices into pi), increasing
  std::vector<double> matrix;  // count x parameters, row-major: pi_b = matrix pi
};

// The rank cut of compute_base_parameters, and the largest model it takes.
inline constexpr double kBaseParameterTolerance = 1e-8;
inline constexpr int kBaseParameterMaxBodies = 100;

// Computes them (no cache). Throws ModelError for a model of more than
// kBaseParameterMaxBodies bodies.
// With options, of the extended pi (identified_regressor); any_gravity: each sample with its
// own random gravity vector of the model's magnitude.
BaseParameters compute_base_parameters(const Model& model, const ParameterOptions& options = {});

// The model's base parameters for these options, computed on first use and kept with the model
// (one result per options asked, thread-safe; the reference lives as long as the model).
const BaseParameters& base_parameters(const Model& model, const ParameterOptions& options = {});

}  // namespace casadyn

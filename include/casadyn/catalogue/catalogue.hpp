// The function catalogue (docs/catalogue.md), in one place: each function's
// name, inputs and outputs with their shapes, what it needs of the model, and one templated
// evaluation that serves the numeric path (double: eval, the bench, Python) and the symbolic
// one (casadi::SX: SymbolicDynamics). Every user of function names goes through this header and
// catalogue/names.hpp.
//
//   const casadyn::FunctionNames names(model);
//   const casadyn::FunctionName f = names.parse("jacobian_local:tool0");
//   casadyn::Data<double> data(model);
//   std::vector<std::vector<double>> out;
//   casadyn::evaluate(model, data, f, {q}, out);  // out[0]: the 6 x nv Jacobian, column-major
#pragma once

#include <string>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/catalogue/options.hpp"

namespace casadyn {

// Every kind of catalogue function. Frame kinds take a frame (pose_<frame>, ...).
enum class FunctionKind {
  inverse_dynamics,
  inverse_dynamics_fext,
  forward_dynamics,
  forward_dynamics_fext,
  forward_dynamics_crba,
  mass_matrix,
  coriolis,
  gravity,
  coriolis_matrix,
  kinetic_energy,
  potential_energy,
  center_of_mass,
  integrate,
  difference,
  pose,
  jacobian,
  jacobian_local,
  velocity,
  velocity_local,
  acceleration,
  acceleration_local,
  jacobian_dot,
  jacobian_dot_local,
  center_of_mass_velocity,
  center_of_mass_jacobian,
  centroidal_momentum,
  centroidal_momentum_matrix,
  centroidal_momentum_matrix_dot,
  inverse_dynamics_fext_frames,
  forward_dynamics_fext_frames,
  forward_dynamics_contact,
  impulse_dynamics,
  // system identification (algorithms/regressor.hxx, inertial_parameters.hxx, base_parameters.hpp)
  regressor,
  kinetic_energy_regressor,
  potential_energy_regressor,
  base_regressor,
  pseudo_inertia,
  inertial_parameters_from_log_cholesky,
  passive_forces,
  nonlinear_effects,
};

// A size in terms of the model: a constant, nq, nv, nb, the number of fext frames, the
// contact rows, value x nb (per_body), the length of pi (parameter_count), or the number of
// base parameters (0 where the model is too large for them, base_parameters.hpp).
struct Dim {
  enum Of { constant, nq, nv, nb, frames, contact_rows, per_body, parameters, base } of = constant;
  int value = 1;  // for constant and per_body
  int resolve(const Model& model, const FunctionOptions& options = {}) const;
};

// An input or output of a catalogue function, its shape in the model's terms.
struct ArgumentSpec {
  const char* name;
  Dim rows, cols;
  bool configuration = false;  // a point of the configuration space (q, q0, q1, q_next)
};

// An input or output for a given model: name, rows, cols (column-major storage), and what it
// is whatever the model's sizes (a 6 x nv Jacobian stays a matrix where nv = 1).
struct Argument {
  enum Shape { scalar, vector, matrix };
  std::string name;
  int rows = 1, cols = 1;
  Shape shape = matrix;
  bool configuration = false;
  int numel() const { return rows * cols; }
};

// The model's size as the instruction estimates use it (FunctionSpec::estimate; the resource
// limit of docs/generate.md): depth[i] is the number of velocity coordinates on the path from
// the world to body i, own joint included.
struct TreeSize {
  explicit TreeSize(const Model& model);
  double nv = 0, nq = 0, nb = 0;
  double sum_depth = 0;     // sum over bodies of depth (mass_matrix, coriolis_matrix work)
  double mass_entries = 0;  // structural non-zeros of the mass matrix
  double sum_depth2 = 0;    // sum of depth^2 (the factorisation of forward_dynamics_crba)
  double ball_joints = 0;   // floating and spherical joints (a quaternion each)
  std::vector<double> depth;
  std::vector<double> frame_depth;  // per frame, its body's depth (0 on the world)
  // the input entries a derivative effectively depends on, as vectors of nv: each output entry
  // depends on its body's ancestors and descendants, mass_entries / nv of them on average
  double coupling() const { return nv > 0 ? mass_entries / nv : 0; }
};

// A function's n_instructions (with CSE) from the model's size alone, and what CasADi's AD
// makes of it: its derivative is about f + ratio f inputs instructions.
struct EstimateTerms {
  double f = 0, inputs = 0, ratio = 0;
};

struct FunctionName;
template <class Scalar>
struct Call;  // catalogue/evaluate.hxx: one evaluation's model, data, inputs and outputs

// A catalogue entry: one row of the table (catalogue/table.hxx) holds all that the library
// knows of a function.
struct FunctionSpec {
  FunctionKind kind;
  const char* name;  // "inverse_dynamics", "jacobian_local", ...
  bool per_frame;    // takes a frame: the plain name is name + "_" + the frame's identifier
  std::vector<ArgumentSpec> inputs, outputs;
  bool needs_forward_dynamics;  // refused (ModelError) where the model is structurally singular
  bool in_default_set;          // generate's default set (frame kinds: for each frame of --frames)
  // pi enters it (FunctionOptions::takes_pi): the dynamics, energies, centre of mass
  // and centroidal quantities, not kinematics, integrate, difference, the regressors or the
  // parameter functions
  bool depends_on_inertia;
  bool depends_on_gravity;  // gravity enters it (FunctionOptions::takes_gravity_vector)
  bool with_mimic;          // composed under --mimic (catalogue/mimic.hxx), else refused
  EstimateTerms (*estimate)(const TreeSize&, const FunctionName&);
  // Its analytical derivatives' n_instructions (catalogue/derivatives.hxx) from the function's
  // estimate f, their solves by kernel or written out; null: it has none (CasADi's AD).
  double (*analytical_estimate)(const TreeSize&, double f, bool kernel);
};

// What a table entry evaluates on one scalar type: the function's outputs from its inputs.
template <class Scalar>
struct CatalogueEntry {
  FunctionSpec spec;
  void (*evaluate)(Call<Scalar>& call);
};
// The table (catalogue/table.hxx) on double or casadi::SX, in FunctionKind's order.
template <class Scalar>
const std::vector<CatalogueEntry<Scalar>>& catalogue_entries();

// The whole catalogue, in the order of docs/design.md (catalogue_entries' specs).
const std::vector<FunctionSpec>& catalogue();
const FunctionSpec& spec(FunctionKind kind);

// Which derivative a name asks for: none, "_derivatives" (q in the tangent space: nv columns)
// or "_derivatives_raw" (q's raw nq entries).
enum class DerivativeForm { none, tangent, raw };

// A parsed function name (catalogue/names.hpp makes and prints them).
struct FunctionName {
  FunctionKind kind = FunctionKind::inverse_dynamics;
  int frame = -1;  // index in Model::frames for frame kinds, else -1
  DerivativeForm derivative = DerivativeForm::none;

  const FunctionSpec& spec() const { return casadyn::spec(kind); }
  FunctionName base() const { return {kind, frame, DerivativeForm::none}; }
  friend bool operator==(const FunctionName& a, const FunctionName& b) {
    return a.kind == b.kind && a.frame == b.frame && a.derivative == b.derivative;
  }
};

// The frame-less functions of generate's default set, in catalogue order.
std::vector<FunctionName> default_dynamics_functions();

// The function's inputs and outputs for a model. A derivative has the base's inputs and one
// output per (output, input) pair, outputs outer, named d<out>_d<in>, rows = the output's
// entries, columns = the input's entries; in the tangent form nv for a configuration (columns
// for q, q0, q1, rows for q_next).
std::vector<Argument> inputs(const Model& model, const FunctionName& f,
                             const FunctionOptions& options = {});
std::vector<Argument> outputs(const Model& model, const FunctionName& f,
                              const FunctionOptions& options = {});

// Evaluates the base function (f.derivative is ignored): `in` holds the inputs in catalogue
// order, each column-major of its size; `out` receives the outputs likewise (resized; on double
// it allocates only on the first call with a given `out`). Throws std::invalid_argument for an
// input of the wrong size and ModelError where the function needs forward dynamics and the
// model is singular.
template <class Scalar>
void evaluate(const Model& model, Data<Scalar>& data, const FunctionName& f,
              const std::vector<Vector<Scalar>>& in, std::vector<Vector<Scalar>>& out,
              const FunctionOptions& options = {});

extern template void evaluate(const Model&, Data<double>&, const FunctionName&,
                              const std::vector<Vector<double>>&, std::vector<Vector<double>>&,
                              const FunctionOptions&);

// Whether a kind has analytical derivatives (catalogue/derivatives.hxx): inverse and forward
// dynamics (and _fext), coriolis, gravity. Others are differentiated by CasADi's AD.
inline bool has_analytical_derivatives(FunctionKind kind) {
  return spec(kind).analytical_estimate != nullptr;
}
inline bool depends_on_inertia(FunctionKind kind) { return spec(kind).depends_on_inertia; }
inline bool depends_on_gravity(FunctionKind kind) { return spec(kind).depends_on_gravity; }

// Whether the derivative f is one of the analytical ones on this model: its kind has them and
// it is the tangent form, or the raw one where every joint is additive (the two are one then).
bool has_analytical_derivatives(const Model& model, const FunctionName& f);
// What --mimic composes (catalogue/mimic.hxx): every kind but forward_dynamics_contact,
// impulse_dynamics and base_regressor (FunctionNames::parse refuses those).
inline bool available_with_mimic(FunctionKind kind) { return spec(kind).with_mimic; }

// The tangent-space derivatives of f by the analytical algorithms, as outputs(model, f) with
// f.derivative = tangent; `in` as evaluate's. Throws std::invalid_argument for a kind
// without analytical derivatives.
template <class Scalar>
void evaluate_derivatives(const Model& model, Data<Scalar>& data, const FunctionName& f,
                          const std::vector<Vector<Scalar>>& in, std::vector<Vector<Scalar>>& out);

// Forward dynamics' derivatives before M^-1 (derivatives.hxx): the columns dID/dx at a = FD.
template <class Scalar>
void forward_dynamics_derivative_columns(const Model& model, Data<Scalar>& data,
                                         const FunctionName& f,
                                         const std::vector<Vector<Scalar>>& in,
                                         std::vector<Vector<Scalar>>& columns);

extern template void evaluate_derivatives(const Model&, Data<double>&, const FunctionName&,
                                          const std::vector<Vector<double>>&,
                                          std::vector<Vector<double>>&);

}  // namespace casadyn

// The function options (docs/catalogue.md "Function options"): what some functions take
// besides the model, the same for every function of a run. CallOptions is how they are given —
// the CLI's flags, the Python package's keywords, GenerateOptions::call — with one table of
// them (call_option_table: the CLI, Python, the manifest and generate's cache key loop over
// it), one parser and validation (CallOptions::resolve) and one serialisation (its fields by
// name). FunctionOptions is what the catalogue evaluates with: the same options resolved for
// one model.
#pragma once

#include <string>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/base_parameters.hpp"

namespace casadyn {

enum class FunctionKind;  // catalogue/catalogue.hpp
struct FunctionName;

// The options resolved for a model: frames as indices, contacts parsed.
struct FunctionOptions {
  // The frames (indices in Model::frames) of f_frames' columns, in order (--fext-frames).
  std::vector<int> fext_frames;
  // The contacts of forward_dynamics_contact and impulse_dynamics, in order (--contacts).
  std::vector<Contact> contacts;
  int contact_rows() const;  // m: 3 per 3d contact, 6 per 6d one
  // What pi holds besides the bodies (--payload, --friction-parameters; any_gravity with
  // --symbolic-gravity): the regressors' columns, the base parameters, and with friction
  // the joint friction and armature in the dynamics (algorithms/identification.hxx).
  ParameterOptions parameters;
  // pi (10 per body, then the payloads and friction parameters) as the last input of every
  // function that depends on inertia (FunctionSpec::depends_on_inertia; SymbolicDynamics); the
  // gravity vector after it where parameters.any_gravity (--symbolic-gravity)
  bool symbolic_parameters = false;
  // Whether a kind takes pi, gravity_vector, either as inputs beyond its row's.
  bool takes_pi(FunctionKind kind) const;
  bool takes_gravity_vector(FunctionKind kind) const;
  bool adds_inputs(FunctionKind kind) const { return takes_pi(kind) || takes_gravity_vector(kind); }
};

// The options as given, by name.
struct CallOptions {
  std::vector<std::string> fext_frames;  // link names
  std::vector<std::string> contacts;     // LINK:3d or LINK:6d
  std::vector<std::string> payloads;     // link names
  bool friction_parameters = false, symbolic_parameters = false, symbolic_gravity = false;

  // The options for `model`. Throws FunctionNameError for an unknown link, a bad contact,
  // rank-deficient contacts, a payload on a link fixed to the world, or friction parameters
  // under --mimic.
  FunctionOptions resolve(const Model& model) const;
};

// One option: its name (the Python keyword, the manifest's and the cache key's field), its
// CLI flag (without "--"), its help, and its field: a list of names (comma-separated on the
// command line, repeatable) or a flag.
struct CallOption {
  const char* name;
  const char* flag;
  const char* help;
  std::vector<std::string> CallOptions::*list = nullptr;
  bool CallOptions::*on = nullptr;
};
const std::vector<CallOption>& call_option_table();

// Throws std::invalid_argument where f needs an option that `options` lacks (its wrenches'
// frames, contacts).
void check_options(const FunctionName& f, const FunctionOptions& options);

// Throws std::invalid_argument where the contacts' rows are dependent for the model (two 6d
// contacts on one body, a contact on a link fixed to the world, ...): J M^-1 J^T is singular
// at a generic configuration.
void check_contacts(const Model& model, const std::vector<Contact>& contacts);

}  // namespace casadyn

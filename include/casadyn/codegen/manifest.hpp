// The model fields of manifest.json and of `casadyn info --json` (docs/design.md
// "manifest.json"), made from the model by the library for every caller.
#pragma once

#include <casadi/casadi.hpp>
#include <nlohmann/json.hpp>

#include <string>

#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/catalogue/options.hpp"
#include "casadyn/model/model.hpp"

namespace casadyn {

using Json = nlohmann::ordered_json;

// The model options a model was built with (manifest model_options): {"lock": {joint: value}}
// in the order given, "mimic": bool, and under --mimic "mimic_joints": [{joint, target,
// multiplier, offset}].
Json model_options_json(const Model& model);
// The function options by name (call_option_table): manifest.json's fields and the cache key's.
Json call_options_json(const CallOptions& options);

// {robot, floating_base, gravity, model_options, nq, nv, joints, bodies, frames, warnings}: joints
// in q order, bodies with their parent index, frames with their body, placement and C identifier
// (catalogue/names.hpp), warnings as "FILE:LINE: warning: message"; inertial_parameters
// and base_parameters of the pi of `parameters` (the bodies' and the blocks the options add;
// base_parameters null under --mimic).
Json model_manifest(const Model& model, const ParameterOptions& parameters = {});

// The catalogue for this model (`info --json`'s "catalogue"): per kind its name, whether it
// takes a frame, its inputs and outputs with their shapes, whether it needs forward dynamics,
// is in generate's default set and has analytical derivatives.
Json catalogue_manifest(const Model& model);

// The functions[] entry of a generated function: name (the catalogue's plain name), symbol,
// inputs and outputs with their shapes, n_instructions and n_nodes.
Json function_manifest(const std::string& name, const casadi::Function& f);

}  // namespace casadyn

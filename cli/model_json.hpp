// The model fields of manifest.json (DESIGN.md "manifest.json"), shared by `info --json`
// and `generate`.
#pragma once

#include <nlohmann/json.hpp>

#include "casadyn/model/model.hpp"

namespace casadyn::cli {

// robot, floating_base, gravity, nq, nv, joints (moving joints in q order), bodies, frames
// (every link, placed in its body's frame) and warnings ("FILE:LINE: warning: message").
nlohmann::json model_json(const Model& model);

}  // namespace casadyn::cli

// What the URDF and MJCF model builders share (src/model/model.cpp, src/model/mjcf.cpp).
#pragma once

#include <string>
#include <vector>

#include "casadyn/model/model.hpp"

namespace casadyn::detail {

// The joints where forward dynamics is structurally singular (d = S^T IA S + armature vanishes
// at every configuration), each as "joint 'NAME': why".
std::vector<std::string> singular_joints(const Model& model);

// A model warning at `line` of `file`: thrown as urdf::ParseError where strict, else kept in
// model.warnings.
void warn(Model& model, bool strict, const std::string& file, int line, std::string element,
          std::string message);

}  // namespace casadyn::detail

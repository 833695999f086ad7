// What the URDF and MJCF model builders share (src/model/model.cpp, src/model/mjcf.cpp).
#pragma once

#include <string>
#include <vector>

#include "casadyn/model/model.hpp"

namespace casadyn::detail {

// The joints where forward dynamics is structurally singular (d = S^T IA S + armature vanishes
// at every configuration), each as "joint 'NAME': why".
std::vector<std::string> singular_joints(const Model& model);

}  // namespace casadyn::detail

#pragma once

#include <string>

// casadyn::version, version_major, version_minor, version_patch (generated from the project's
// version by CMake).
#include "casadyn/version.hpp"

namespace casadyn {

// The version of the CasADi library casadyn is linked with.
std::string casadi_version();

}  // namespace casadyn

#pragma once

#include <string>

namespace casadyn {

inline constexpr const char* version = "0.1.0";

// The version of the CasADi library casadyn is linked with.
std::string casadi_version();

}  // namespace casadyn

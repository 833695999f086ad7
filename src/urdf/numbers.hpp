// Locale-independent number parsing and printing for the URDF reader (internal header).
#pragma once

#include <string>
#include <string_view>

#include "casadyn/urdf/urdf.hpp"

namespace casadyn::urdf::detail {

// Parses `text` (surrounding whitespace allowed) as one finite decimal number, the same in
// every locale. Returns an empty string on success, else why it failed ("'1,5' is not a
// number"); `value` is only written on success.
std::string parse_number(std::string_view text, double& value);

// Parses exactly three whitespace-separated finite numbers.
std::string parse_vec3(std::string_view text, Vec3& value);

// Shortest round-trip text of `value`, independent of the locale.
std::string format_number(double value);
// `value` to `digits` significant digits ("%g" style), independent of the locale.
std::string format_number(double value, int digits);

}  // namespace casadyn::urdf::detail

#include "numbers.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace casadyn::urdf::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

}  // namespace

std::string parse_number(std::string_view text, double& value) {
  const std::string_view token = trim(text);
  if (token.empty()) return "empty value, expected a number";
  // std::from_chars ignores the locale (strtod and streams do not) but rejects a leading
  // '+', which strtod and every URDF writer accept.
  std::string_view digits = token;
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  double parsed = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), parsed);
  if (ec == std::errc::result_out_of_range) return quoted(token) + " is out of range";
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    return quoted(token) + " is not a number";
  }
  if (!std::isfinite(parsed)) return quoted(token) + " is not a finite number";
  value = parsed;
  return {};
}

std::string parse_vec3(std::string_view text, Vec3& value) {
  Vec3 parsed{};
  std::size_t count = 0;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i == text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j])) ++j;
    if (count < 3) {
      const std::string why = parse_number(text.substr(i, j - i), parsed[count]);
      if (!why.empty()) return why;
    }
    ++count;
    i = j;
  }
  if (count != 3) {
    return "expected 3 numbers, got " + std::to_string(count) + " (" + quoted(trim(text)) + ")";
  }
  value = parsed;
  return {};
}

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_number(double value, int digits) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

}  // namespace casadyn::urdf::detail

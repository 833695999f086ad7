// Argument checks at the entry of the algorithms (std::invalid_argument naming the argument).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace casadyn::detail {

inline void check_size(const char* what, std::size_t size, int expected) {
  if (size != static_cast<std::size_t>(expected))
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(size) +
                                " entries, expected " + std::to_string(expected));
}

}  // namespace casadyn::detail

#include <casadi/casadi.hpp>

#include "casadyn/symbolic/version.hpp"

namespace casadyn {

std::string casadi_version() { return casadi::CasadiMeta::version(); }

}  // namespace casadyn

// Physical-consistency check of an inertia tensor: principal moments from the closed form.
#include <algorithm>
#include <array>
#include <cmath>

#include "jacobi.hpp"
#include "numbers.hpp"
#include "reader.hpp"

namespace casadyn::urdf::detail {
namespace {

// The principal moments, ascending (jacobi.hpp).
std::array<double, 3> symmetric_eigenvalues(const Inertial& i) {
  double a[3][3] = {{i.ixx, i.ixy, i.ixz}, {i.ixy, i.iyy, i.iyz}, {i.ixz, i.iyz, i.izz}}, v[3][3];
  symmetric_eigen3(a, v);
  std::array<double, 3> eig{a[0][0], a[1][1], a[2][2]};
  std::sort(eig.begin(), eig.end());
  return eig;
}

}  // namespace

std::string inertia_problem(const Inertial& inertial) {
  const std::array<double, 3> m = symmetric_eigenvalues(inertial);
  const double tolerance = 1e-9 * std::max(1.0, m[0] + m[1] + m[2]);
  const std::string moments =
      format_number(m[0], 6) + ", " + format_number(m[1], 6) + ", " + format_number(m[2], 6);
  if (m[0] < -tolerance)
    return "inertia is not positive semi-definite (principal moments " + moments + ")";
  if (m[0] + m[1] < m[2] - tolerance) {
    return "inertia breaks the triangle inequality (principal moments " + moments +
           ": the two smaller sum to less than the largest)";
  }
  return {};
}

}  // namespace casadyn::urdf::detail

// Physical-consistency check of an inertia tensor: principal moments from the closed form.
#include <algorithm>
#include <array>
#include <cmath>

#include "numbers.hpp"
#include "reader.hpp"

namespace casadyn::urdf::detail {
namespace {

// Eigenvalues of a symmetric 3x3 matrix, ascending, by cyclic Jacobi rotations: accurate to
// rounding also for repeated eigenvalues (a rod, a sphere), where the closed form loses half
// the digits (Golub and Van Loan, Matrix Computations, 8.5).
std::array<double, 3> symmetric_eigenvalues(const Inertial& i) {
  double a[3][3] = {{i.ixx, i.ixy, i.ixz}, {i.ixy, i.iyy, i.iyz}, {i.ixz, i.iyz, i.izz}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off == 0 || off < 1e-36 * diag) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        // Rotation in the (p, q) plane that zeroes a[p][q].
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        const double apq = a[p][q];
        a[p][p] -= t * apq;
        a[q][q] += t * apq;
        a[p][q] = a[q][p] = 0;
        const int r = 3 - p - q;
        const double arp = a[r][p], arq = a[r][q];
        a[r][p] = a[p][r] = c * arp - s * arq;
        a[r][q] = a[q][r] = s * arp + c * arq;
      }
    }
  }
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

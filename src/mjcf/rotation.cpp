#include "rotation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include "../urdf/jacobi.hpp"

namespace casadyn::mjcf::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The quaternion of the rotation matrix with columns x, y, z, from its largest component
// (Shepperd's method, stable for every rotation).
Quat from_axes(const Vec3& x, const Vec3& y, const Vec3& z) {
  const double trace = x[0] + y[1] + z[2];
  Quat q;
  if (trace > 0) {
    q[0] = 0.5 * std::sqrt(1 + trace);
    q[1] = 0.25 * (y[2] - z[1]) / q[0];
    q[2] = 0.25 * (z[0] - x[2]) / q[0];
    q[3] = 0.25 * (x[1] - y[0]) / q[0];
  } else if (x[0] > y[1] && x[0] > z[2]) {
    q[1] = 0.5 * std::sqrt(1 + x[0] - y[1] - z[2]);
    q[0] = 0.25 * (y[2] - z[1]) / q[1];
    q[2] = 0.25 * (y[0] + x[1]) / q[1];
    q[3] = 0.25 * (z[0] + x[2]) / q[1];
  } else if (y[1] > z[2]) {
    q[2] = 0.5 * std::sqrt(1 - x[0] + y[1] - z[2]);
    q[0] = 0.25 * (z[0] - x[2]) / q[2];
    q[1] = 0.25 * (y[0] + x[1]) / q[2];
    q[3] = 0.25 * (z[1] + y[2]) / q[2];
  } else {
    q[3] = 0.5 * std::sqrt(1 - x[0] - y[1] + z[2]);
    q[0] = 0.25 * (x[1] - y[0]) / q[3];
    q[1] = 0.25 * (z[0] + x[2]) / q[3];
    q[2] = 0.25 * (z[1] + y[2]) / q[3];
  }
  normalize(q.data(), 4);
  return q;
}

Quat axis_angle(const Vec3& axis, double angle) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * axis[0], s * axis[1], s * axis[2]};
}

}  // namespace

double normalize(double* v, int n) {
  double squared = 0;
  for (int i = 0; i < n; ++i) squared += v[i] * v[i];
  if (squared < kEps) return 0;
  const double norm = std::sqrt(squared);
  if (std::abs(norm - 1) > kEps) {
    for (int i = 0; i < n; ++i) v[i] /= norm;
  }
  return norm;
}

Quat multiply(const Quat& a, const Quat& b) {
  Quat q{a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
         a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
         a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
         a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
  normalize(q.data(), 4);
  return q;
}

Mat3 to_matrix(const Quat& q) {
  const double ww = q[0] * q[0], xx = q[1] * q[1], yy = q[2] * q[2], zz = q[3] * q[3];
  const double wx = q[0] * q[1], wy = q[0] * q[2], wz = q[0] * q[3];
  const double xy = q[1] * q[2], xz = q[1] * q[3], yz = q[2] * q[3];
  return {ww + xx - yy - zz, 2 * (xy - wz), 2 * (xz + wy), 2 * (xy + wz),    ww - xx + yy - zz,
          2 * (yz - wx),     2 * (xz - wy), 2 * (yz + wx), ww - xx - yy + zz};
}

Vec3 rotate(const Quat& q, const Vec3& v) {
  const Mat3 r = to_matrix(q);
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}

Quat z_to_quat(const Vec3& v) {
  Vec3 axis = cross({0, 0, 1}, v);
  const double s = normalize(axis.data(), 3);
  // v along +z or -z: any axis perpendicular to z will do; MuJoCo takes x.
  if (s < 1e-10) axis = {1, 0, 0};
  return axis_angle(axis, std::atan2(s, v[2]));
}

Pose compose(const Pose& parent, const Pose& child) {
  const Vec3 offset = rotate(parent.quat, child.pos);
  return {{parent.pos[0] + offset[0], parent.pos[1] + offset[1], parent.pos[2] + offset[2]},
          multiply(parent.quat, child.quat)};
}

std::string resolve(const Orientation& o, bool degree, const std::string& eulerseq, Quat& quat) {
  const double to_radians = degree ? kPi / 180 : 1;
  const auto& v = o.values;
  switch (o.kind) {
    case Orientation::Kind::quat: {
      quat = o.quat;
      normalize(quat.data(), 4);
      return {};
    }
    case Orientation::Kind::axisangle: {
      Vec3 axis{v[0], v[1], v[2]};
      if (normalize(axis.data(), 3) < kEps) return "axisangle too small";
      quat = axis_angle(axis, v[3] * to_radians);
      return {};
    }
    case Orientation::Kind::xyaxes: {
      Vec3 x{v[0], v[1], v[2]}, y{v[3], v[4], v[5]};
      if (normalize(x.data(), 3) < kEps) return "xaxis too small";
      // y made orthogonal to x (Gram-Schmidt), then z = x cross y
      const double d = dot(x, y);
      for (int i = 0; i < 3; ++i) y[i] -= x[i] * d;
      if (normalize(y.data(), 3) < kEps) return "yaxis too small";
      Vec3 z = cross(x, y);
      if (normalize(z.data(), 3) < kEps) return "cross(xaxis, yaxis) too small";
      quat = from_axes(x, y, z);
      return {};
    }
    case Orientation::Kind::zaxis: {
      Vec3 z{v[0], v[1], v[2]};
      if (normalize(z.data(), 3) < kEps) return "zaxis too small";
      quat = z_to_quat(z);
      return {};
    }
    case Orientation::Kind::euler: {
      Quat q{1, 0, 0, 0};
      for (int i = 0; i < 3; ++i) {
        const char axis = eulerseq[static_cast<std::size_t>(i)];
        const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(axis)));
        const Vec3 unit{lower == 'x' ? 1.0 : 0.0, lower == 'y' ? 1.0 : 0.0,
                        lower == 'z' ? 1.0 : 0.0};
        const Quat step = axis_angle(unit, v[static_cast<std::size_t>(i)] * to_radians);
        // lowercase: about the rotating axes (post-multiply); uppercase: fixed (pre-multiply)
        q = axis == lower ? multiply(q, step) : multiply(step, q);
      }
      normalize(q.data(), 4);
      quat = q;
      return {};
    }
  }
  return "unknown orientation";
}

bool principal_axes(const Sym3& inertia, Vec3& moments, Quat& quat) {
  double a[3][3] = {{inertia[0], inertia[3], inertia[4]},
                    {inertia[3], inertia[1], inertia[5]},
                    {inertia[4], inertia[5], inertia[2]}};
  double v[3][3];  // columns: the eigenvectors
  urdf::detail::symmetric_eigen3(a, v);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&a](int i, int j) { return a[i][i] > a[j][j]; });
  Vec3 axes[3];
  for (int c = 0; c < 3; ++c) {
    moments[static_cast<std::size_t>(c)] = a[order[c]][order[c]];
    axes[c] = {v[0][order[c]], v[1][order[c]], v[2][order[c]]};
  }
  // a rotation, not a reflection
  if (dot(cross(axes[0], axes[1]), axes[2]) < 0) {
    for (double& x : axes[2]) x = -x;
  }
  quat = from_axes(axes[0], axes[1], axes[2]);
  return moments[2] >= kEps;
}

void mesh_principal_axes(const Sym3& inertia, Vec3& moments, Quat& quat) {
  // Each step zeroes the largest off-diagonal entry of D = R^T A R by a rotation about the
  // third axis, accumulated in quat; it stops where that entry is at most 1e-7 of A's largest.
  const Mat3 a{inertia[0], inertia[3], inertia[4], inertia[3], inertia[1],
               inertia[5], inertia[4], inertia[5], inertia[2]};
  double largest = 0;
  for (double x : a) largest = std::max(largest, std::abs(x));
  const double tolerance = 1e-7 * largest;
  quat = {1, 0, 0, 0};
  for (int iteration = 0; iteration < 500; ++iteration) {
    const Mat3 r = to_matrix(quat);
    Mat3 rt_a{}, d{};  // R^T A, then D = (R^T A) R
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        rt_a[3 * i + j] = r[i] * a[j] + r[3 + i] * a[3 + j] + r[6 + i] * a[6 + j];
      }
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        d[3 * i + j] = rt_a[3 * i] * r[j] + rt_a[3 * i + 1] * r[3 + j] + rt_a[3 * i + 2] * r[6 + j];
      }
    }
    moments = {d[0], d[4], d[8]};
    int row = 1, column = 2, axis = 0;
    if (std::abs(d[1]) > std::abs(d[2]) && std::abs(d[1]) > std::abs(d[5])) {
      row = 0, column = 1, axis = 2;
    } else if (std::abs(d[2]) > std::abs(d[5])) {
      row = 0, column = 2, axis = 1;
    }
    const double off = d[3 * row + column];
    if (std::abs(off) <= tolerance) break;
    // the 2x2 symmetric Schur decomposition (Golub and Van Loan, Matrix Computations, 8.4.2):
    // t = tan(angle), then the half angle's tangent, cosine and sine for the quaternion
    const double tau = (d[4 * column] - d[4 * row]) / (2 * off);
    const double t =
        tau >= 0 ? 1 / (tau + std::sqrt(1 + tau * tau)) : -1 / (std::sqrt(1 + tau * tau) - tau);
    const double half = t / (1 + std::sqrt(1 + t * t));
    const double c = 1 / std::sqrt(1 + half * half);
    Quat step{c, 0, 0, 0};
    step[static_cast<std::size_t>(axis) + 1] = (axis == 1 ? half : -half) * c;
    quat = multiply(quat, step);
    normalize(quat.data(), 4);
  }
  // decreasing order (moments within the tolerance count as equal): a bubble sort over (0, 1),
  // (1, 2), (0, 1), each swap a quarter turn of the frame about the third axis
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k % 2);
    if (moments[i] + tolerance < moments[i + 1]) {
      std::swap(moments[i], moments[i + 1]);
      Quat quarter{0.707106781186548, 0, 0, 0};  // cos(pi / 4) = sin(pi / 4), as MuJoCo rounds it
      quarter[(i + 2) % 3 + 1] = quarter[0];
      quat = multiply(quat, quarter);
      normalize(quat.data(), 4);
    }
  }
}

Sym3 tensor(const Vec3& moments, const Quat& quat) {
  const Mat3 r = to_matrix(quat);
  auto entry = [&](int i, int j) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) sum += r[3 * i + k] * moments[k] * r[3 * j + k];
    return sum;
  };
  return {entry(0, 0), entry(1, 1), entry(2, 2), entry(0, 1), entry(0, 2), entry(1, 2)};
}

}  // namespace casadyn::mjcf::detail

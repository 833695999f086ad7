// Rotations and inertia for the MJCF compiler (internal header): quaternions in MuJoCo's
// (w, x, y, z) order, MuJoCo's alternative orientations, frames, principal axes.
#pragma once

#include <array>
#include <string>

#include "casadyn/mjcf/mjcf.hpp"

namespace casadyn::mjcf::detail {

using Mat3 = std::array<double, 9>;  // row-major
// A symmetric 3x3 tensor as MuJoCo stores one: xx, yy, zz, xy, xz, yz.
using Sym3 = std::array<double, 6>;

// MuJoCo's mjEPS and mjMINVAL, the thresholds its compiler tests against.
constexpr double kEps = 1e-14;
constexpr double kMinVal = 1e-15;

// Normalises the n-vector v in place as MuJoCo does: left alone when its squared norm is below
// kEps (returns 0 then) or its norm is within kEps of 1; returns the norm before.
double normalize(double* v, int n);

Quat multiply(const Quat& a, const Quat& b);  // a * b, normalised
Mat3 to_matrix(const Quat& q);
Vec3 rotate(const Quat& q, const Vec3& v);
// The rotation taking (0, 0, 1) to the direction v (not normalised).
Quat z_to_quat(const Vec3& v);

// A frame (position and orientation) in its parent's.
struct Pose {
  Vec3 pos{0, 0, 0};
  Quat quat{1, 0, 0, 0};
};
// The child pose expressed in the frame `parent` is expressed in.
Pose compose(const Pose& parent, const Pose& child);

// An orientation as MJCF gives it: quat, or one of the alternatives, which override it.
struct Orientation {
  enum class Kind { quat, axisangle, xyaxes, zaxis, euler };
  Kind kind = Kind::quat;
  Quat quat{1, 0, 0, 0};
  std::array<double, 6> values{};  // axisangle (4), xyaxes (6), zaxis (3) or euler (3)
};

// The unit quaternion of `orientation` (angles in degrees where `degree`; euler axes in
// `eulerseq`, lowercase about the rotating axes, uppercase about the fixed ones), or the
// reason it has none ("zaxis too small").
std::string resolve(const Orientation& orientation, bool degree, const std::string& eulerseq,
                    Quat& quat);

// Principal axes of `inertia`: moments in decreasing order and the rotation whose columns are
// the axes. Returns false where the smallest moment is below kEps (MuJoCo's test).
bool principal_axes(const Sym3& inertia, Vec3& moments, Quat& quat);

// Principal axes of a mesh's inertia as MuJoCo 4.0.0's compiler finds them (mjuu_eig3 with the
// tolerance its mesh code gives, 1e-7): Jacobi rotations that stop where the off-diagonal
// entries are at most 1e-7 of the largest entry, what remains of them dropped, as in MuJoCo.
// Moments in decreasing order (to that tolerance), `quat` the rotation whose columns are the
// axes.
void mesh_principal_axes(const Sym3& inertia, Vec3& moments, Quat& quat);

// R diag(moments) R^T with R = to_matrix(quat).
Sym3 tensor(const Vec3& moments, const Quat& quat);

}  // namespace casadyn::mjcf::detail

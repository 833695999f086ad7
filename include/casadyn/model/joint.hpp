// Layer 3: the joint models, and in one place everything that depends on the joint kind: the
// q/v sizes and the motion subspace S (here), the joint transform X_J(q) (model/jcalc.hxx).
#pragma once

#include <string>

#include "casadyn/spatial/spatial.hpp"
#include "casadyn/urdf/urdf.hpp"

namespace casadyn {

// The model's closed set of joint kinds (continuous is revolute without limits). floating is
// URDF's (q = [x y z qx qy qz qw], v in the child frame); MJCF's ball joint is spherical (q =
// [qw qx qy qz], v the child frame's angular velocity) and its free joint a translation (q = the
// position, v its rate, in the parent's axes) followed by a spherical joint (model/mjcf.cpp).
enum class JointKind { revolute, prismatic, floating, planar, spherical, translation };

struct JointModel {
  std::string name;
  JointKind kind = JointKind::revolute;
  std::string type;                  // as the file names it: URDF's type, or MJCF's
  Vec3<double> axis{1.0, 0.0, 0.0};  // unit; the plane normal for planar joints
  // The point a revolute or spherical joint turns about, in the child frame (MJCF's joint pos;
  // 0 for URDF, whose joint frame is the child frame): X_J = T(anchor) R T(-anchor).
  Vec3<double> anchor{0.0, 0.0, 0.0};
  Vec3<double> e1, e2;  // planar: in-plane basis (docs/conventions.md)
  int idx_q = 0, nq = 1, idx_v = 0, nv = 1;
  // Motion subspace S (6 x nv) in the child frame; constant for every joint kind here.
  Motion<double> S[6];
  urdf::Limit limit;
  double damping = 0, friction = 0;
  // Joint-space inertia added to M's diagonal on each of the joint's dofs (MJCF's armature;
  // URDF has none), and the stiffness of passive forces (about Model::q_spring).
  double armature = 0, stiffness = 0;
};

// The joint model of a moving URDF joint (not fixed), its q and v slices starting at idx_q
// and idx_v: kind, nq, nv and S (RBDA table 4.1).
JointModel make_joint(const urdf::Joint& joint, int idx_q, int idx_v);

// The joint model of one joint kind with that axis and anchor (S from them; planar: see
// make_joint), its slices starting at idx_q and idx_v.
JointModel make_joint(JointKind kind, const Vec3<double>& axis, const Vec3<double>& anchor,
                      int idx_q, int idx_v);

}  // namespace casadyn

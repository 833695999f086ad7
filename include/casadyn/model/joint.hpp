// Layer 3: the joint models, and in one place everything that depends on the joint kind: the
// q/v sizes and the motion subspace S (here), the joint transform X_J(q) (model/jcalc.hxx).
#pragma once

#include <string>

#include "casadyn/spatial/spatial.hpp"
#include "casadyn/urdf/urdf.hpp"

namespace casadyn {

// The model's closed set of joint kinds (continuous is revolute without limits).
enum class JointKind { revolute, prismatic, floating, planar };

struct JointModel {
  std::string name;
  JointKind kind = JointKind::revolute;
  urdf::JointType urdf_type = urdf::JointType::revolute;
  Vec3<double> axis{1.0, 0.0, 0.0};  // unit; the plane normal for planar joints
  Vec3<double> e1, e2;               // planar: in-plane basis (docs/design.md "Conventions")
  int idx_q = 0, nq = 1, idx_v = 0, nv = 1;
  // Motion subspace S (6 x nv) in the child frame; constant for every joint kind here.
  Motion<double> S[6];
  urdf::Limit limit;
  double damping = 0, friction = 0;
};

// The joint model of a moving URDF joint (not fixed), its q and v slices starting at idx_q
// and idx_v: kind, nq, nv and S (RBDA table 4.1).
JointModel make_joint(const urdf::Joint& joint, int idx_q, int idx_v);

}  // namespace casadyn

#include "casadyn/model/joint.hpp"

#include <cmath>
#include <stdexcept>

namespace casadyn {

namespace {
JointKind kind_of(urdf::JointType type) {
  switch (type) {
    case urdf::JointType::revolute:
    case urdf::JointType::continuous:
      return JointKind::revolute;
    case urdf::JointType::prismatic:
      return JointKind::prismatic;
    case urdf::JointType::floating:
      return JointKind::floating;
    case urdf::JointType::planar:
      return JointKind::planar;
    case urdf::JointType::fixed:
      break;
  }
  throw std::invalid_argument("make_joint: a fixed joint has no joint model");
}
}  // namespace

JointModel make_joint(const urdf::Joint& joint, int idx_q, int idx_v) {
  if (joint.type == urdf::JointType::fixed)
    throw std::invalid_argument("make_joint: joint '" + joint.name + "' is fixed");
  JointModel jm = make_joint(kind_of(joint.type), {joint.axis[0], joint.axis[1], joint.axis[2]},
                             {0.0, 0.0, 0.0}, idx_q, idx_v);
  jm.name = joint.name;
  jm.type = urdf::to_string(joint.type);
  jm.limit = joint.limit;
  jm.damping = joint.damping;
  jm.friction = joint.friction;
  return jm;
}

JointModel make_joint(JointKind kind, const Vec3<double>& axis, const Vec3<double>& anchor,
                      int idx_q, int idx_v) {
  JointModel jm;
  jm.kind = kind;
  jm.axis = axis;
  jm.anchor = anchor;
  jm.idx_q = idx_q;
  jm.idx_v = idx_v;
  switch (kind) {
    case JointKind::revolute:
      // turning about the axis through the anchor moves the origin at anchor x axis
      jm.nq = jm.nv = 1;
      jm.S[0].ang = axis, jm.S[0].lin = cross(anchor, axis);
      break;
    case JointKind::prismatic:
      jm.nq = jm.nv = 1;
      jm.S[0].lin = axis;
      break;
    case JointKind::floating:
      // v = [v_linear, v_angular] in the child frame
      jm.nq = 7, jm.nv = 6;
      for (int k = 0; k < 6; ++k) jm.S[k][k] = 1.0;
      break;
    case JointKind::spherical:
      jm.nq = 4, jm.nv = 3;
      for (int k = 0; k < 3; ++k) {
        Vec3<double> e{0.0, 0.0, 0.0};
        e[k] = 1.0;
        jm.S[k].ang = e, jm.S[k].lin = cross(anchor, e);
      }
      break;
    case JointKind::translation:
      jm.nq = jm.nv = 3;
      for (int k = 0; k < 3; ++k) jm.S[k].lin[k] = 1.0;
      break;
    case JointKind::planar: {
      jm.nq = jm.nv = 3;
      const Vec3<double>& n = jm.axis;
      // e1: the joint frame's x axis projected onto the plane (its y axis if x is parallel to n)
      Vec3<double> x{1.0, 0.0, 0.0};
      Vec3<double> e1 = x - dot(x, n) * n;
      if (std::sqrt(dot(e1, e1)) < 1e-9) {
        x = {0.0, 1.0, 0.0};
        e1 = x - dot(x, n) * n;
      }
      jm.e1 = (1.0 / std::sqrt(dot(e1, e1))) * e1;
      jm.e2 = cross(n, jm.e1);
      jm.S[0].lin = jm.e1, jm.S[1].lin = jm.e2, jm.S[2].ang = n;
      break;
    }
  }
  return jm;
}

}  // namespace casadyn

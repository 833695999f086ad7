#include "casadyn/model/joint.hpp"

#include <cmath>

namespace casadyn {

JointModel make_joint(const urdf::Joint& joint, int idx_q, int idx_v) {
  JointModel jm;
  jm.name = joint.name;
  jm.urdf_type = joint.type;
  jm.axis = {joint.axis[0], joint.axis[1], joint.axis[2]};
  jm.limit = joint.limit;
  jm.damping = joint.damping;
  jm.friction = joint.friction;
  jm.idx_q = idx_q;
  jm.idx_v = idx_v;
  switch (joint.type) {
    case urdf::JointType::revolute:
    case urdf::JointType::continuous:
      jm.kind = JointKind::revolute, jm.nq = jm.nv = 1;
      jm.S[0].ang = jm.axis;
      break;
    case urdf::JointType::prismatic:
      jm.kind = JointKind::prismatic, jm.nq = jm.nv = 1;
      jm.S[0].lin = jm.axis;
      break;
    case urdf::JointType::floating:
      // v = [v_linear, v_angular] in the child frame
      jm.kind = JointKind::floating, jm.nq = 7, jm.nv = 6;
      for (int k = 0; k < 6; ++k) jm.S[k][k] = 1.0;
      break;
    case urdf::JointType::planar: {
      jm.kind = JointKind::planar, jm.nq = jm.nv = 3;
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
    case urdf::JointType::fixed:
      throw std::invalid_argument("make_joint: joint '" + joint.name + "' is fixed");
  }
  return jm;
}

}  // namespace casadyn

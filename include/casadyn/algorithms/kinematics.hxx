// Forward kinematics, frame poses, frame Jacobians and the centre of mass.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

template <class Scalar>
void forward_kinematics(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q) {
  detail::check_size("q", q.size(), model.nq);
  for (int i = 0; i < model.nb(); ++i) {
    const int parent = model.bodies[i].parent;
    // liMi = X_parent_joint X_J(q); oMi = oM_parent liMi
    data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(model.bodies[i].joint, q);
    data.X_world_body[i] =
        parent < 0 ? data.X_parent_body[i] : data.X_world_body[parent] * data.X_parent_body[i];
  }
}

template <class Scalar>
Transform<Scalar> frame_pose(const Model& model, const Data<Scalar>& data, int frame) {
  const int body = model.frames.at(frame).body;
  const Transform<Scalar>& X_body_frame = data.X_body_frame[frame];
  return body < 0 ? X_body_frame : data.X_world_body[body] * X_body_frame;
}

template <class Scalar>
const Vector<Scalar>& frame_jacobian(const Model& model, Data<Scalar>& data,
                                     const Vector<Scalar>& q, int frame, JacobianFrame axes) {
  forward_kinematics(model, data, q);
  const Transform<Scalar> X_world_frame = frame_pose(model, data, frame);
  std::fill(data.J.begin(), data.J.end(), Scalar(0.0));
  for (int j = model.frames.at(frame).body; j >= 0; j = model.bodies[j].parent) {
    const JointModel& joint = model.bodies[j].joint;
    for (int k = 0; k < joint.nv; ++k) {
      // the joint's axis in the world, at the world origin, then at the frame origin
      const Motion<Scalar> s = data.X_world_body[j].act(data.S[j][k]);
      Vec3<Scalar> lin = s.lin + cross(s.ang, X_world_frame.p);
      Vec3<Scalar> ang = s.ang;
      if (axes == JacobianFrame::local) {
        lin = X_world_frame.R.transpose_times(lin);
        ang = X_world_frame.R.transpose_times(ang);
      }
      Scalar* column = data.J.data() + 6 * (joint.idx_v + k);
      for (int r = 0; r < 3; ++r) column[r] = lin[r], column[3 + r] = ang[r];
    }
  }
  return data.J;
}

// The sum of the moving bodies' world inertias: com = h / m.
template <class Scalar>
Inertia<Scalar> world_inertia_sum(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q) {
  forward_kinematics(model, data, q);
  Inertia<Scalar> sum;
  for (int i = 0; i < model.nb(); ++i) sum += data.X_world_body[i].act(data.I[i]);
  return sum;
}

template <class Scalar>
Vec3<Scalar> center_of_mass(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q) {
  const Inertia<Scalar> sum = world_inertia_sum(model, data, q);
  return (Scalar(1.0) / sum.mass) * sum.h;
}

}  // namespace casadyn

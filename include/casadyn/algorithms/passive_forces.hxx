// The joints' passive forces: springs and dampers (MuJoCo's qfrc_spring + qfrc_damper).
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

// tau = -stiffness (q (-) q_spring) - damping v, joint by joint: q (-) q_spring is the joint's
// difference (a quaternion's is log(conj(q_spring) q), MuJoCo's mju_subQuat); no spring where
// the model has no q_spring (URDF: -damping v from <dynamics>).
template <class Scalar>
const Vector<Scalar>& passive_forces(const Model& model, Data<Scalar>& data,
                                     const Vector<Scalar>& q, const Vector<Scalar>& v) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("v", v.size(), model.nv);
  data.tau_passive.assign(std::size_t(model.nv), Scalar(0.0));
  Vector<Scalar> spring, stretch(std::size_t(model.nv), Scalar(0.0));
  for (const double x : model.q_spring) spring.push_back(Scalar(x));
  for (const Body& body : model.bodies) {
    const JointModel& joint = body.joint;
    if (!spring.empty() && joint.stiffness != 0.0) joint_difference(joint, spring, q, stretch);
    for (int k = 0; k < joint.nv; ++k) {
      const std::size_t i = std::size_t(joint.idx_v + k);
      Scalar t = Scalar(-joint.damping) * v[i];
      if (!spring.empty() && joint.stiffness != 0.0) t = t - Scalar(joint.stiffness) * stretch[i];
      data.tau_passive[i] = t;
    }
  }
  return data.tau_passive;
}

}  // namespace casadyn

// The joints' passive forces: springs and dampers (MuJoCo's qfrc_spring + qfrc_damper).
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/algorithms/configuration.hxx"

namespace casadyn {

// tau = -stiffness (q (-) q_spring) - damping v, joint by joint: q (-) q_spring is `difference`
// (a quaternion's log(conj(q_spring) q), MuJoCo's mju_subQuat); no spring where the model has no
// q_spring (URDF: -damping v from <dynamics>).
template <class Scalar>
const Vector<Scalar>& passive_forces(const Model& model, Data<Scalar>& data,
                                     const Vector<Scalar>& q, const Vector<Scalar>& v) {
  detail::check_size("v", v.size(), model.nv);
  const Vector<Scalar>* stretch =
      data.q_spring.empty() ? nullptr : &difference(model, data, data.q_spring, q);
  data.tau_passive.resize(std::size_t(model.nv));
  for (const Body& body : model.bodies) {
    const JointModel& joint = body.joint;
    for (int k = 0; k < joint.nv; ++k) {
      const std::size_t i = std::size_t(joint.idx_v + k);
      data.tau_passive[i] = Scalar(-joint.damping) * v[i];
      if (stretch && joint.stiffness != 0.0)
        data.tau_passive[i] = data.tau_passive[i] - Scalar(joint.stiffness) * (*stretch)[i];
    }
  }
  return data.tau_passive;
}

}  // namespace casadyn

// The kinetic and potential energies.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/algorithms/kinematics.hxx"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

// T = 1/2 sum_i v_i . I_i v_i + 1/2 Ia v^2 (the armature's, as M + Ia)
template <class Scalar>
Scalar kinetic_energy(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                      const Vector<Scalar>& v) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("v", v.size(), model.nv);
  Scalar twice_T(0.0);
  for (int i = 0; i < model.nb(); ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    const Motion<Scalar> vJ = joint_motion(joint, data.S[i], v.data() + joint.idx_v);
    data.v[i] = parent < 0 ? vJ : X.act_inv(data.v[parent]) + vJ;
    twice_T = twice_T + dot(data.v[i], data.I[i] * data.v[i]);
  }
  for (std::size_t k = 0; k < data.armature.size(); ++k)
    twice_T = twice_T + data.armature[k] * v[k] * v[k];
  return Scalar(0.5) * twice_T;
}

template <class Scalar>
Scalar potential_energy(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q) {
  // U = -m g . com = -g . h
  const Inertia<Scalar> sum = world_inertia_sum(model, data, q);
  return dot(data.a_gravity.lin, sum.h);  // -g . (m com), g = -a_gravity
}

}  // namespace casadyn

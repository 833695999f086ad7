// The nonlinear effects: the joint torques at zero acceleration (Pinocchio's nonLinearEffects).
#pragma once

#include "casadyn/algorithms/rnea.hxx"

namespace casadyn {

// out = C(q, v) v + g(q), inverse dynamics at a = 0: what a controller cancels to make the
// joint accelerations M^-1 tau. One RNEA without the acceleration terms.
template <class Scalar>
void nonlinear_effects(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                       const Vector<Scalar>& v, Vector<Scalar>& out) {
  out.resize(std::size_t(model.nv));  // allocates on the first call only
  detail::rnea<Scalar>(model, data, q, &v, nullptr, nullptr, data.a_gravity, out);
}

}  // namespace casadyn

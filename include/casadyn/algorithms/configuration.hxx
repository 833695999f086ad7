// Integrate and difference on the configuration space (docs/conventions.md),
// joint by joint (model/jcalc.hxx).
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/model/jcalc.hxx"

namespace casadyn {

template <class Scalar>
const Vector<Scalar>& integrate(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                                const Vector<Scalar>& dv) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("dv", dv.size(), model.nv);
  for (const Body& body : model.bodies) joint_integrate(body.joint, q, dv, data.q_next);
  return data.q_next;
}

template <class Scalar>
const Vector<Scalar>& difference(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q0,
                                 const Vector<Scalar>& q1) {
  detail::check_size("q0", q0.size(), model.nq);
  detail::check_size("q1", q1.size(), model.nq);
  for (const Body& body : model.bodies) joint_difference(body.joint, q0, q1, data.dv);
  return data.dv;
}

}  // namespace casadyn

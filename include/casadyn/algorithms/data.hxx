#pragma once

#include <algorithm>

#include "casadyn/algorithms/data.hpp"

namespace casadyn {

template <class Scalar>
Data<Scalar>::Data(const Model& model) {
  const int nb = model.nb(), nv = model.nv;
  X_parent_joint.reserve(nb), I.reserve(nb), S.resize(nb);
  parent_dof.assign(nv, -1);
  for (int i = 0; i < nb; ++i) {
    const Body& body = model.bodies[i];
    X_parent_joint.push_back(Transform<Scalar>::cast(body.X_parent_joint));
    I.push_back(Inertia<Scalar>::cast(body.inertia));
    for (int k = 0; k < body.joint.nv; ++k) S[i][k] = Motion<Scalar>::cast(body.joint.S[k]);
    if (body.joint.nv == 0) continue;  // a mimic joint of a --mimic model (never run on)
    // lambda: within a joint the previous dof; the first dof's is the parent joint's last
    const int first = body.joint.idx_v;
    parent_dof[first] = body.parent < 0 ? -1
                                        : model.bodies[body.parent].joint.idx_v +
                                              model.bodies[body.parent].joint.nv - 1;
    for (int k = 1; k < body.joint.nv; ++k) parent_dof[first + k] = first + k - 1;
  }
  path_first.resize(nv), subtree_end.resize(nv);
  for (int i = 0; i < nv; ++i) {
    path_first[i] = parent_dof[i] < 0 ? i : path_first[parent_dof[i]];
    subtree_end[i] = i + 1;
  }
  for (int i = nv - 1; i >= 0; --i)
    if (parent_dof[i] >= 0)
      subtree_end[parent_dof[i]] = std::max(subtree_end[parent_dof[i]], subtree_end[i]);
  for (const Frame& frame : model.frames)
    X_body_frame.push_back(Transform<Scalar>::cast(frame.X_body_frame));
  a_gravity.lin = Scalar(-1.0) * Vec3<Scalar>::cast(model.gravity);
  // the model's own armature (MJCF's; URDF has none): always on, as in MuJoCo
  const std::vector<double> Ia = model.dof_armature();
  if (std::any_of(Ia.begin(), Ia.end(), [](double x) { return x != 0.0; }))
    for (const double x : Ia) armature.push_back(Scalar(x));
  for (const double x : model.q_spring) q_spring.push_back(Scalar(x));

  X_parent_body.resize(nb), X_world_body.resize(nb), v.resize(nb), a.resize(nb);
  f.resize(nb), subtree_mass.assign(nb, Scalar(0.0)), subtree_first_moment.resize(nb);
  IA.resize(nb), pA.resize(nb), c.resize(nb), U.resize(nb);
  Dinv.resize(nb), u.resize(nb);
  for (auto& d : Dinv) d.fill(Scalar(0.0));
  for (auto& x : u) x.fill(Scalar(0.0));
  IC.resize(nb);
  S_world.resize(nv), v_world.resize(nb), a_world.resize(nb);
  IC_world.resize(nb), dIC_world.resize(nb), dS_world.resize(nv), hC_world.resize(nb);
  X_o_body.resize(nb), ov.resize(nb), oa.resize(nb), oF.resize(nb), oYcrb.resize(nb);
  doYcrb.resize(nb), oJ.resize(nv), dVdq.resize(nv), dAdq.resize(nv), dAdv.resize(nv);
  tau.assign(nv, Scalar(0.0)), Cv.assign(nv, Scalar(0.0)), g.assign(nv, Scalar(0.0));
  ddq.assign(nv, Scalar(0.0)), ddq_contact.assign(nv, Scalar(0.0)), bias.assign(nv, Scalar(0.0));
  // M and C (nv x nv) are sized by their first use (crba, coriolis_matrix): a 20 000-dof
  // chain's 3 GB each must not come with every Data, e.g. for inverse dynamics alone.
  J.assign(std::size_t(6) * nv, Scalar(0.0));
  q_next.assign(std::size_t(model.nq), Scalar(0.0)), dv.assign(std::size_t(nv), Scalar(0.0));
}

}  // namespace casadyn

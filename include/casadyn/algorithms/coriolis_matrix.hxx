// The Coriolis matrix, in world coordinates.
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/jcalc.hxx"

namespace casadyn {

namespace detail {

// B(I, v) m = 1/2 (v x* (I m) - I (v x m) + m x* (I v)), as a 6x6 matrix (column-major).
// B + B^T = dI/dt and B v = v x* I v; with it C = sum_i J_i^T (I_i dJ_i + B_i J_i) is the
// matrix of the Christoffel symbols (Echeandia & Wensing 2021).
template <class Scalar>
void add_coriolis_map(const Inertia<Scalar>& I, const Motion<Scalar>& v, std::array<Scalar, 36>& B) {
  const Force<Scalar> h = I * v;
  for (int k = 0; k < 6; ++k) {
    Motion<Scalar> e;
    e[k] = Scalar(1.0);
    const Force<Scalar> col = Scalar(0.5) * (cross_force(v, I * e) - I * cross_motion(v, e) + cross_force(e, h));
    for (int r = 0; r < 6; ++r) B[k * 6 + r] = B[k * 6 + r] + col[r];
  }
}

template <class Scalar>
Force<Scalar> times(const std::array<Scalar, 36>& B, const Motion<Scalar>& m) {
  Force<Scalar> f;
  for (int r = 0; r < 6; ++r) {
    Scalar s = B[r] * m[0];
    for (int c = 1; c < 6; ++c) s = s + B[c * 6 + r] * m[c];
    f[r] = s;
  }
  return f;
}

template <class Scalar>
Force<Scalar> transpose_times(const std::array<Scalar, 36>& B, const Motion<Scalar>& m) {
  Force<Scalar> f;
  for (int c = 0; c < 6; ++c) {
    Scalar s = B[c * 6] * m[0];
    for (int r = 1; r < 6; ++r) s = s + B[c * 6 + r] * m[r];
    f[c] = s;
  }
  return f;
}

}  // namespace detail

// With world-frame joint axes J_r, their rates dJ_r = v_body x J_r, and composite world
// inertias IC_i and maps BC_i of each subtree, for dof c of body i and r of i or an ancestor:
// C(r, c) = J_r . (IC_i dJ_c + BC_i J_c), C(c, r) = dJ_r . IC_i J_c + J_r . BC_i^T J_c.
template <class Scalar>
const Vector<Scalar>& coriolis_matrix(const Model& model, Data<Scalar>& data,
                                      const Vector<Scalar>& q, const Vector<Scalar>& v) {
  detail::check_size("q", q.size(), model.nq);
  detail::check_size("v", v.size(), model.nv);
  const int nb = model.nb(), nv = model.nv;
  for (int i = 0; i < nb; ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    const Transform<Scalar>& X = data.X_parent_body[i] = data.X_parent_joint[i] * jcalc(joint, q);
    data.X_world_body[i] = parent < 0 ? X : data.X_world_body[parent] * X;
    const Transform<Scalar>& X_world = data.X_world_body[i];
    const Motion<Scalar> vJ = joint_motion(joint, data.S[i], v.data() + joint.idx_v);
    data.v[i] = parent < 0 ? vJ : X.act_inv(data.v[parent]) + vJ;
    const Motion<Scalar> v_world = X_world.act(data.v[i]);
    for (int k = 0; k < joint.nv; ++k) {
      data.Jw[joint.idx_v + k] = X_world.act(data.S[i][k]);
      data.dJw[joint.idx_v + k] = cross_motion(v_world, data.Jw[joint.idx_v + k]);
    }
    data.Ic[i] = X_world.act(data.I[i]);
    data.Bc[i].fill(Scalar(0.0));
    detail::add_coriolis_map(data.Ic[i], v_world, data.Bc[i]);
  }
  data.C.assign(std::size_t(nv) * nv, Scalar(0.0));  // allocates on the first call only
  auto C = [&](int r, int c) -> Scalar& { return data.C[std::size_t(c) * nv + r]; };
  for (int i = nb - 1; i >= 0; --i) {
    const JointModel& joint = model.bodies[i].joint;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      const Force<Scalar> F = data.Ic[i] * data.dJw[c] + detail::times(data.Bc[i], data.Jw[c]);
      const Force<Scalar> G = data.Ic[i] * data.Jw[c];
      const Force<Scalar> H = detail::transpose_times(data.Bc[i], data.Jw[c]);
      for (int l = 0; l < joint.nv; ++l) C(joint.idx_v + l, c) = dot(data.Jw[joint.idx_v + l], F);
      for (int j = model.bodies[i].parent; j >= 0; j = model.bodies[j].parent) {
        const JointModel& up = model.bodies[j].joint;
        for (int l = 0; l < up.nv; ++l) {
          const int r = up.idx_v + l;
          C(r, c) = dot(data.Jw[r], F);
          C(c, r) = dot(data.dJw[r], G) + dot(data.Jw[r], H);
        }
      }
    }
    const int parent = model.bodies[i].parent;
    if (parent >= 0) {
      data.Ic[parent] += data.Ic[i];
      for (int e = 0; e < 36; ++e) data.Bc[parent][e] = data.Bc[parent][e] + data.Bc[i][e];
    }
  }
  return data.C;
}

// T = 1/2 sum_i v_i . I_i v_i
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
  return Scalar(0.5) * twice_T;
}

}  // namespace casadyn

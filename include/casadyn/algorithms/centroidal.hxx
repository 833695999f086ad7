// The centre of mass's velocity and Jacobian, and the centroidal momentum, its matrix Ag (CCRBA,
// Orin, Goswami & Lee 2013) and Ag's time variation, Pinocchio's centerOfMass(q, v),
// jacobianCenterOfMass, computeCentroidalMomentum, computeCentroidalMap and
// computeCentroidalMapTimeVariation. Moving bodies only (as center_of_mass), world frame: the
// column of dof c of body j is the momentum IC_world_j S_world_c of j's subtree moving along
// the world joint axis S_world_c, about the world origin, then moved to the CoM.
#pragma once

#include "casadyn/algorithms/frame_kinematics.hxx"

namespace casadyn {

namespace detail {

// A momentum about the world origin, about the point c instead: n_c = n_o - c x f.
template <class Scalar>
Force<Scalar> about(const Force<Scalar>& f, const Vec3<Scalar>& c) {
  return {f.lin, f.ang - cross(c, f.lin)};
}

// The world joint axes data.S_world (after forward_kinematics(q)).
template <class Scalar>
void world_axes(const Model& model, Data<Scalar>& data) {
  for (int i = 0; i < model.nb(); ++i)
    for (int k = 0; k < model.bodies[i].joint.nv; ++k)
      data.S_world[model.bodies[i].joint.idx_v + k] = data.X_world_body[i].act(data.S[i][k]);
}

// The subtrees' composite inertias in the world, data.IC_world, and their sum over the roots:
// the whole (moving) robot's. With `rates` (after forward_kinematics(q, v)) also their time
// derivatives, data.dIC_world: d/dt I_world = v_world x* I_world - I_world v_world x, six
// force columns each.
template <class Scalar>
Inertia<Scalar> composite_world_inertias(const Model& model, Data<Scalar>& data, bool rates) {
  const int nb = model.nb();
  for (int i = 0; i < nb; ++i) {
    const Inertia<Scalar> I_world = data.X_world_body[i].act(data.I[i]);
    data.IC_world[i] = I_world;
    if (!rates) continue;
    for (int e = 0; e < 6; ++e) {
      Motion<Scalar> u;
      u[e] = Scalar(1.0);
      data.dIC_world[i][std::size_t(e)] =
          cross_force(data.v_world[i], I_world * u) - I_world * cross_motion(data.v_world[i], u);
    }
  }
  Inertia<Scalar> total;
  for (int i = nb - 1; i >= 0; --i) {
    const int parent = model.bodies[i].parent;
    if (parent < 0) {
      total += data.IC_world[i];
      continue;
    }
    data.IC_world[parent] += data.IC_world[i];
    if (rates)
      for (std::size_t e = 0; e < 6; ++e) data.dIC_world[parent][e] += data.dIC_world[i][e];
  }
  return total;
}

// The world momentum of the moving bodies, about the world origin, and their total inertia
// (after forward_kinematics(q, v)).
template <class Scalar>
Force<Scalar> world_momentum(const Model& model, const Data<Scalar>& data, Inertia<Scalar>& total) {
  Force<Scalar> h;
  total = Inertia<Scalar>();
  for (int i = 0; i < model.nb(); ++i) {
    const Inertia<Scalar> I_world = data.X_world_body[i].act(data.I[i]);
    total += I_world;
    h += I_world * data.v_world[i];
  }
  return h;
}

}  // namespace detail

template <class Scalar>
Vec3<Scalar> center_of_mass_velocity(const Model& model, Data<Scalar>& data,
                                     const Vector<Scalar>& q, const Vector<Scalar>& v) {
  forward_kinematics(model, data, q, v);
  Inertia<Scalar> total;
  const Force<Scalar> h = detail::world_momentum(model, data, total);
  return (Scalar(1.0) / total.mass) * h.lin;  // vcom = linear momentum / m
}

template <class Scalar>
Force<Scalar> centroidal_momentum(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                                  const Vector<Scalar>& v) {
  forward_kinematics(model, data, q, v);
  Inertia<Scalar> total;
  const Force<Scalar> h = detail::world_momentum(model, data, total);
  return detail::about(h, (Scalar(1.0) / total.mass) * total.h);
}

template <class Scalar>
const Vector<Scalar>& center_of_mass_jacobian(const Model& model, Data<Scalar>& data,
                                              const Vector<Scalar>& q) {
  forward_kinematics(model, data, q);
  detail::world_axes(model, data);
  const Inertia<Scalar> total = detail::composite_world_inertias(model, data, false);
  const Scalar inv_mass = Scalar(1.0) / total.mass;
  data.Jcom.assign(std::size_t(3) * model.nv, Scalar(0.0));
  for (int j = 0; j < model.nb(); ++j) {
    const JointModel& joint = model.bodies[j].joint;
    const Inertia<Scalar>& Y = data.IC_world[j];
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      const Motion<Scalar>& s = data.S_world[c];
      // the subtree's linear momentum along S_world_c, over the total mass: m (s.lin + s.ang x c)
      const Vec3<Scalar> lin = inv_mass * (Y.mass * s.lin - cross(Y.h, s.ang));
      for (int r = 0; r < 3; ++r) data.Jcom[std::size_t(3 * c + r)] = lin[r];
    }
  }
  return data.Jcom;
}

template <class Scalar>
const Vector<Scalar>& centroidal_momentum_matrix(const Model& model, Data<Scalar>& data,
                                                 const Vector<Scalar>& q) {
  forward_kinematics(model, data, q);
  detail::world_axes(model, data);
  const Inertia<Scalar> total = detail::composite_world_inertias(model, data, false);
  const Vec3<Scalar> com = (Scalar(1.0) / total.mass) * total.h;
  data.Ag.assign(std::size_t(6) * model.nv, Scalar(0.0));
  for (int j = 0; j < model.nb(); ++j) {
    const JointModel& joint = model.bodies[j].joint;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      // Ag_c = the subtree's momentum IC_world_j S_world_c about the CoM
      const Force<Scalar> F = detail::about(data.IC_world[j] * data.S_world[c], com);
      for (int r = 0; r < 6; ++r) data.Ag[std::size_t(6 * c + r)] = F[r];
    }
  }
  return data.Ag;
}

template <class Scalar>
const Vector<Scalar>& centroidal_momentum_matrix_dot(const Model& model, Data<Scalar>& data,
                                                     const Vector<Scalar>& q,
                                                     const Vector<Scalar>& v) {
  forward_kinematics(model, data, q, v);
  const Inertia<Scalar> total = detail::composite_world_inertias(model, data, true);
  const Scalar inv_mass = Scalar(1.0) / total.mass;
  const Vec3<Scalar> com = inv_mass * total.h;
  Inertia<Scalar> unused;
  const Vec3<Scalar> vcom = inv_mass * detail::world_momentum(model, data, unused).lin;
  data.dAg.assign(std::size_t(6) * model.nv, Scalar(0.0));
  for (int j = 0; j < model.nb(); ++j) {
    const JointModel& joint = model.bodies[j].joint;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      const Motion<Scalar>& s = data.S_world[c];
      // F = IC s about the world origin (IC = IC_world_j, s = S_world_c); dF/dt = (d/dt IC) s +
      // IC (v_world_j x s); about the moving CoM: d/dt (F.ang - com x F.lin) = dF.ang -
      // com x dF.lin - vcom x F.lin
      const Force<Scalar> F = data.IC_world[j] * s;
      Force<Scalar> dF = data.IC_world[j] * cross_motion(data.v_world[j], s);
      for (int e = 0; e < 6; ++e) dF += s[e] * data.dIC_world[j][std::size_t(e)];
      dF = detail::about(dF, com);
      dF.ang -= cross(vcom, F.lin);
      for (int r = 0; r < 6; ++r) data.dAg[std::size_t(6 * c + r)] = dF[r];
    }
  }
  return data.dAg;
}

}  // namespace casadyn

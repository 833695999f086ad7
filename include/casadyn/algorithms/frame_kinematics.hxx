// Forward kinematics to second order and the frame quantities built on it: frame velocities,
// classical accelerations and Jacobian time variations (Pinocchio's getFrameVelocity,
// getFrameClassicalAcceleration, getFrameJacobianTimeVariation), in world axes at the frame
// origin (LOCAL_WORLD_ALIGNED) or in the frame's axes (LOCAL). Everything is computed in the
// world frame, where a joint axis moves as d/dt S_world = v_world x S_world (S is constant in
// the child frame for every joint kind, model/jcalc.hxx).
#pragma once

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/algorithms/checks.hpp"
#include "casadyn/algorithms/kinematics.hxx"

namespace casadyn {

namespace detail {

// a may be null: velocities only.
template <class Scalar>
void forward_kinematics(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                        const Vector<Scalar>& v, const Vector<Scalar>* a) {
  casadyn::forward_kinematics(model, data, q);
  detail::check_size("v", v.size(), model.nv);
  if (a) detail::check_size("a", a->size(), model.nv);
  for (int i = 0; i < model.nb(); ++i) {
    const JointModel& joint = model.bodies[i].joint;
    const int parent = model.bodies[i].parent;
    // v_world_i = v_world_parent + S_world qd, S_world = 0X_i S
    Motion<Scalar>& v_world = data.v_world[i] =
        parent < 0 ? Motion<Scalar>() : data.v_world[parent];
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      data.S_world[c] = data.X_world_body[i].act(data.S[i][k]);
      v_world += v[c] * data.S_world[c];
    }
    if (!a) continue;
    // a_world_i = a_world_parent + S_world qdd + (v_world_i x S_world) qd
    Motion<Scalar>& a_world = data.a_world[i] =
        parent < 0 ? Motion<Scalar>() : data.a_world[parent];
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      a_world += (*a)[c] * data.S_world[c] + v[c] * cross_motion(v_world, data.S_world[c]);
    }
  }
}

// A 3-vector pair in world axes, in the frame's axes where asked.
template <class Scalar>
Motion<Scalar> in_axes(const Motion<Scalar>& m, const Mat3<Scalar>& R_world_frame,
                       JacobianFrame axes) {
  if (axes == JacobianFrame::world) return m;
  return {R_world_frame.transpose_times(m.lin), R_world_frame.transpose_times(m.ang)};
}

// The velocity of the frame origin p and the angular velocity, world axes.
template <class Scalar>
Motion<Scalar> point_velocity(const Motion<Scalar>& v_world, const Vec3<Scalar>& p) {
  return {v_world.lin + cross(v_world.ang, p), v_world.ang};
}

}  // namespace detail

template <class Scalar>
void forward_kinematics(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                        const Vector<Scalar>& v) {
  detail::forward_kinematics(model, data, q, v, static_cast<const Vector<Scalar>*>(nullptr));
}

template <class Scalar>
void forward_kinematics(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                        const Vector<Scalar>& v, const Vector<Scalar>& a) {
  detail::forward_kinematics(model, data, q, v, &a);
}

template <class Scalar>
Motion<Scalar> frame_velocity(const Model& model, const Data<Scalar>& data, int frame,
                              JacobianFrame axes) {
  const int body = model.frames.at(frame).body;
  if (body < 0) return {};
  const Transform<Scalar> X = frame_pose(model, data, frame);
  return detail::in_axes(detail::point_velocity(data.v_world[body], X.p), X.R, axes);
}

template <class Scalar>
Motion<Scalar> frame_classical_acceleration(const Model& model, const Data<Scalar>& data, int frame,
                                            JacobianFrame axes) {
  const int body = model.frames.at(frame).body;
  if (body < 0) return {};
  const Transform<Scalar> X = frame_pose(model, data, frame);
  const Motion<Scalar>& v = data.v_world[body];
  const Motion<Scalar>& a = data.a_world[body];
  // d/dt (v.lin + v.ang x p) = a.lin + a.ang x p + v.ang x pdot
  const Vec3<Scalar> pdot = v.lin + cross(v.ang, X.p);
  const Motion<Scalar> classical{a.lin + cross(a.ang, X.p) + cross(v.ang, pdot), a.ang};
  return detail::in_axes(classical, X.R, axes);
}

template <class Scalar>
const Vector<Scalar>& frame_jacobian_time_variation(const Model& model, Data<Scalar>& data,
                                                    const Vector<Scalar>& q,
                                                    const Vector<Scalar>& v, int frame,
                                                    JacobianFrame axes) {
  forward_kinematics(model, data, q, v);
  data.dJ.assign(std::size_t(6) * model.nv, Scalar(0.0));
  const int body = model.frames.at(frame).body;
  if (body < 0) return data.dJ;
  const Transform<Scalar> X = frame_pose(model, data, frame);
  const Vec3<Scalar>& p = X.p;
  const Vec3<Scalar>& w = data.v_world[body].ang;  // the frame's angular velocity
  const Vec3<Scalar> pdot = data.v_world[body].lin + cross(w, p);
  for (int j = body; j >= 0; j = model.bodies[j].parent) {
    const JointModel& joint = model.bodies[j].joint;
    for (int k = 0; k < joint.nv; ++k) {
      const int c = joint.idx_v + k;
      const Motion<Scalar>& s = data.S_world[c];
      const Motion<Scalar> ds =
          cross_motion(data.v_world[j], s);  // d/dt S_world = v_world_j x S_world
      // the world-axes column [s.lin + s.ang x p; s.ang] and its rate
      const Motion<Scalar> J{s.lin + cross(s.ang, p), s.ang};
      Motion<Scalar> dJ{ds.lin + cross(ds.ang, p) + cross(s.ang, pdot), ds.ang};
      // frame axes: d/dt (R^T x) = R^T (dx/dt - w x x)
      if (axes == JacobianFrame::local)
        dJ = detail::in_axes(Motion<Scalar>{dJ.lin - cross(w, J.lin), dJ.ang - cross(w, J.ang)},
                             X.R, axes);
      Scalar* column = data.dJ.data() + 6 * c;
      for (int r = 0; r < 6; ++r) column[r] = dJ[r];
    }
  }
  return data.dJ;
}

template <class Scalar>
const Vector<Scalar>& body_wrenches_of_frame_wrenches(const Model& model, Data<Scalar>& data,
                                                      const Vector<Scalar>& q,
                                                      const std::vector<int>& frames,
                                                      const Vector<Scalar>& f_frames) {
  detail::check_size("f_frames", f_frames.size(), 6 * int(frames.size()));
  forward_kinematics(model, data, q);
  data.f_ext_of_frames.assign(std::size_t(6) * model.nb(), Scalar(0.0));
  for (std::size_t j = 0; j < frames.size(); ++j) {
    const int body = model.frames.at(frames[j]).body;
    if (body < 0) continue;  // on a link fixed to the world: no joint feels it
    const Scalar* w = f_frames.data() + 6 * j;
    // [f; n] at the frame origin p, world axes: about the world origin n + p x f, then in the
    // body's frame about its origin
    const Vec3<Scalar> f{w[0], w[1], w[2]};
    const Vec3<Scalar> n =
        Vec3<Scalar>{w[3], w[4], w[5]} + cross(frame_pose(model, data, frames[j]).p, f);
    const Force<Scalar> f_body = data.X_world_body[body].act_inv(Force<Scalar>{f, n});
    Scalar* column = data.f_ext_of_frames.data() + 6 * body;
    for (int r = 0; r < 6; ++r) column[r] = column[r] + f_body[r];
  }
  return data.f_ext_of_frames;
}

// f_ext as the interface gives it (6 x Model::n_public_bodies(), column b the wrench on public
// body b in its frame about its origin) on the algorithms' bodies (6 x nb): the same vector
// where the bodies are the interface's (URDF), else each public body's wrench moved into the
// body it moves with (one on a body welded to the world acts on nothing), into
// data.f_ext_of_public.
template <class Scalar>
const Vector<Scalar>* body_wrenches_of_public_wrenches(const Model& model, Data<Scalar>& data,
                                                       const Vector<Scalar>& f) {
  if (model.public_bodies.empty()) return &f;
  Vector<Scalar>& storage = data.f_ext_of_public;
  detail::check_size("f_ext", f.size(), 6 * model.n_public_bodies());
  storage.assign(std::size_t(6) * model.nb(), Scalar(0.0));
  for (std::size_t b = 0; b < model.public_bodies.size(); ++b) {
    const PublicBody& pub = model.public_bodies[b];
    if (pub.body < 0) continue;
    const Scalar* w = f.data() + 6 * b;
    const Force<Scalar> moved = Transform<Scalar>::cast(pub.X_body_public)
                                    .act(Force<Scalar>{{w[0], w[1], w[2]}, {w[3], w[4], w[5]}});
    Scalar* out = storage.data() + 6 * pub.body;
    for (int k = 0; k < 3; ++k) {
      out[k] = out[k] + moved.lin[k];
      out[3 + k] = out[3 + k] + moved.ang[k];
    }
  }
  return &storage;
}

}  // namespace casadyn

// The mutable workspace of the algorithms (Pinocchio's Data): everything an algorithm
// writes, sized once for a model so that the numeric path allocates nothing per call (the
// dense nv x nv M, its factor and C on the first call that needs them).
#pragma once

#include <array>
#include <vector>

#include "casadyn/model/model.hpp"
#include "casadyn/spatial/scalar.hpp"

namespace casadyn {

template <class Scalar>
struct Data {
  explicit Data(const Model& model);

  // The model's constants in the algorithms' scalar (built once).
  std::vector<Transform<Scalar>> X_parent_joint;
  std::vector<Inertia<Scalar>> I;                // body inertias, body frame
  std::vector<std::array<Motion<Scalar>, 6>> S;  // motion subspace columns, body frame
  std::vector<Transform<Scalar>> X_body_frame;   // frame placements
  std::vector<int> parent_dof;  // lambda(i): the dof before i on the path to the root, or -1
  // the first dof on i's path (its root's), and one past the last dof of i's subtree (i and
  // the dofs with i on their path all lie in [i, subtree_end(i)): lambda(i) < i)
  std::vector<int> path_first, subtree_end;
  Motion<Scalar> a_gravity;  // the world's fictitious acceleration, -g
  // Joint parameters per v index (empty: none): armature Ia, the model's (MJCF) or pi's
  // (algorithms/identification.hxx), added to M's diagonal (crba), ABA's D, ID's Ia a (rnea)
  // and the kinetic energy; viscous fv and Coulomb fc friction, which the catalogue's
  // evaluation adds to inverse dynamics (and takes from forward dynamics' tau)
  std::vector<Scalar> armature, viscous, coulomb;
  std::vector<Scalar> q_spring;  // Model::q_spring (passive_forces' springs rest there)

  // Kinematics, written by every algorithm that walks the tree
  std::vector<Transform<Scalar>> X_parent_body;  // ^{lambda(i)}X_i: body i in its parent (liMi)
  std::vector<Transform<Scalar>> X_world_body;   // ^0X_i: body i in the world (oMi)
  std::vector<Motion<Scalar>> v, a;              // v_i, a_i: body velocities, accelerations
  std::vector<Force<Scalar>> f;                  // f_i: body forces (RNEA), body frame

  // Articulated-body algorithm (RBDA table 7.1)
  std::vector<ArticulatedInertia<Scalar>> IA;   // I^A_i: articulated-body inertia
  std::vector<Force<Scalar>> pA;                // p^A_i: articulated bias force
  std::vector<Motion<Scalar>> c;                // c_i = v_i x vJ_i: velocity-product acceleration
  std::vector<std::array<Force<Scalar>, 6>> U;  // U_i = I^A_i S_i, one force per dof
  std::vector<std::array<Scalar, 36>> Dinv;     // D_i^-1 = (S_i^T U_i)^-1, nv x nv, column-major
  std::vector<std::array<Scalar, 6>> u;         // u_i = tau_i - S_i^T p^A_i

  // Composite rigid-body algorithm (RBDA table 6.2) and the Coriolis matrix
  std::vector<Inertia<Scalar>> Ic;         // I^c_i: composite inertia of the subtree at i
  std::vector<std::array<Scalar, 36>> Bc;  // coriolis_matrix: world-frame 6x6 per body
  std::vector<Motion<Scalar>> Jw, dJw;     // coriolis_matrix: world joint axes and their rates

  // RNEA derivatives (Carpentier & Mansard 2018), in the frame o of rnea_derivatives.hxx
  // (the world, or body 0's where it is the only root; X_world_body is then ^oX_i): per body
  // the velocity ov, acceleration oa (gravity included), subtree force oF, composite inertia
  // oYcrb and its variation doYcrb (six force columns); per dof the axis oJ and the effects of
  // a change of that dof on its subtree's motion: dVdq, dAdq, dAdv
  std::vector<Motion<Scalar>> ov, oa;
  std::vector<Force<Scalar>> oF;
  std::vector<Inertia<Scalar>> oYcrb;
  std::vector<std::array<Force<Scalar>, 6>> doYcrb;
  std::vector<Motion<Scalar>> oJ, dVdq, dAdq, dAdv;

  // Frame kinematics and centroidal dynamics (frame_kinematics.hxx, centroidal.hxx), world
  // frame: per body the acceleration without gravity (forward_kinematics to second order;
  // ov and oJ above are the velocities and axes) and the rate of the composite inertia oYcrb
  std::vector<Motion<Scalar>> oa_kinematic;
  std::vector<std::array<Force<Scalar>, 6>> oYcrb_dot;

  // Outputs, one meaning each: vectors of size nv, matrices nv x nv column-major.
  std::vector<Scalar> tau;          // rnea, coriolis, gravity
  std::vector<Scalar> tau_passive;  // passive_forces
  std::vector<Scalar> ddq;          // aba, forward_dynamics_crba
  std::vector<Scalar> bias;         // forward_dynamics_crba: C(q, v) v + g(q)
  std::vector<Scalar> M;            // crba: H, the joint-space inertia matrix
  std::vector<Scalar> ltdl;         // ltdl_factor: M = L^T D L (RBDA table 6.3), read by ltdl_solve
  std::vector<Scalar> C;            // coriolis_matrix
  std::vector<Scalar> J;            // frame_jacobian: 6 x nv
  std::vector<Scalar> dJ;           // frame_jacobian_time_variation: 6 x nv
  std::vector<Scalar> Jcom;         // center_of_mass_jacobian: 3 x nv
  std::vector<Scalar> Ag;           // centroidal_momentum_matrix: 6 x nv
  std::vector<Scalar> dAg;          // centroidal_momentum_matrix_dot: 6 x nv
  std::vector<Scalar> f_ext_of_frames;  // body_wrenches_of_frame_wrenches: 6 x nb, as f_ext
  // body_wrenches_of_public_wrenches (MJCF): f_ext on the algorithms' bodies, 6 x nb
  std::vector<Scalar> f_ext_of_public;
  // Contacts (contact.hxx): the contact rows J (m x nv) and drift J-dot v (m), Y = M^-1 J^T
  // (nv x m), the L D L^T factor of G = J Y (m x m), the contact forces or impulses (m), and
  // impulse_dynamics' velocity after the impact (nv)
  std::vector<Scalar> Jc, gamma, Yc, Gc, lambda_c, v_plus;
  std::vector<Scalar> q_next;            // integrate: nq
  std::vector<Scalar> dv;                // difference: nv
  std::vector<Scalar> dtau_dq, dtau_dv;  // rnea_derivatives: nv x nv (tangent space)
  // forward-dynamics derivatives on numbers: their right-hand sides as rows, nv x (3 nv + 6 nb)
  std::vector<Scalar> solve_rows;
  std::vector<Scalar> Y;  // the regressors: nv x 10 nb or 1 x 10 nb (sized by their first use)
};

}  // namespace casadyn

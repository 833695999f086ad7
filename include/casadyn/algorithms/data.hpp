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

  // Each buffer below holds one quantity, in the frame its name or comment gives: body i's
  // own frame where neither says otherwise, "_world" the world's, a leading "o" the frame o
  // of rnea_derivatives. Per body (nb) unless marked per dof (nv).

  // Body kinematics, written by every algorithm that walks the tree
  std::vector<Transform<Scalar>> X_parent_body;  // ^{lambda(i)}X_i: body i in its parent (liMi)
  // ^0X_i: body i in the world (oMi): forward_kinematics, coriolis_matrix
  std::vector<Transform<Scalar>> X_world_body;
  std::vector<Motion<Scalar>> v;  // v_i: body velocity (rnea, aba, coriolis_matrix, energies)
  // a_i: body acceleration from the pass's base acceleration: -g (rnea, aba, gravity, the
  // regressor), 0 (coriolis)
  std::vector<Motion<Scalar>> a;

  // Recursive Newton-Euler (RBDA table 5.1): f_i, the net force I_i a_i + v_i x* I_i v_i -
  // f_ext_i after the forward pass, the force across joint i (f_i plus the children's) after
  // the backward one
  std::vector<Force<Scalar>> f;
  // gravity: the mass and first moment of mass (about body i's origin) of the subtree at i
  std::vector<Scalar> subtree_mass;
  std::vector<Vec3<Scalar>> subtree_first_moment;

  // Articulated-body algorithm (RBDA table 7.1)
  std::vector<ArticulatedInertia<Scalar>> IA;   // I^A_i: articulated-body inertia
  std::vector<Force<Scalar>> pA;                // p^A_i: articulated bias force
  std::vector<Motion<Scalar>> c;                // c_i = v_i x vJ_i: velocity-product acceleration
  std::vector<std::array<Force<Scalar>, 6>> U;  // U_i = I^A_i S_i, one force per dof
  std::vector<std::array<Scalar, 36>> Dinv;     // D_i^-1 = (S_i^T U_i)^-1, nv x nv, column-major
  std::vector<std::array<Scalar, 6>> u;         // u_i = tau_i - S_i^T p^A_i

  // Composite rigid-body algorithm (RBDA table 6.2)
  std::vector<Inertia<Scalar>> IC;  // I^C_i: composite inertia of the subtree at i

  // World-frame kinematics, about the world origin: forward_kinematics(q, v[, a])
  // (frame_kinematics.hxx), centroidal.hxx and coriolis_matrix
  std::vector<Motion<Scalar>> S_world;  // per dof: the joint axis ^0X_i S_i (Pinocchio's J)
  std::vector<Motion<Scalar>> v_world;  // ^0X_i v_i: body velocity (Pinocchio's ov)
  std::vector<Motion<Scalar>> a_world;  // body acceleration, gravity left out (Pinocchio's oa)
  // composite inertia of the subtree at i and its time derivative, six force columns
  // (d/dt I_world = v_world x* I_world - I_world v_world x, summed over the subtree)
  std::vector<Inertia<Scalar>> IC_world;
  std::vector<std::array<Force<Scalar>, 6>> dIC_world;
  // coriolis_matrix: per dof the joint axes' rates d/dt S_world = v_world x S_world of the
  // joint's body, and per body the momentum IC_world v_world of the subtree at i
  std::vector<Motion<Scalar>> dS_world;
  std::vector<Force<Scalar>> hC_world;

  // RNEA derivatives (Carpentier & Mansard 2018), in the frame o of rnea_derivatives.hxx
  // (the world, or body 0's at this q where it is the only root): per body the placement
  // X_o_body (^oX_i), velocity ov, acceleration oa (gravity included), force oF (as f above),
  // composite inertia oYcrb and its variation doYcrb (six force columns,
  // detail::inertia_variation); per dof the axis oJ and the effects of a change of that dof on
  // its subtree's motion: dVdq, dAdq, dAdv
  std::vector<Transform<Scalar>> X_o_body;
  std::vector<Motion<Scalar>> ov, oa;
  std::vector<Force<Scalar>> oF;
  std::vector<Inertia<Scalar>> oYcrb;
  std::vector<std::array<Force<Scalar>, 6>> doYcrb;
  std::vector<Motion<Scalar>> oJ, dVdq, dAdq, dAdv;

  // Outputs, one meaning each: vectors of size nv, matrices nv x nv column-major.
  std::vector<Scalar> tau;          // rnea, and rnea_derivatives at its arguments: ID(q, v, a)
  std::vector<Scalar> Cv;           // coriolis: C(q, v) v
  std::vector<Scalar> g;            // gravity: g(q)
  std::vector<Scalar> tau_passive;  // passive_forces
  std::vector<Scalar> ddq;          // aba, forward_dynamics_crba: FD(q, v, tau)
  std::vector<Scalar> ddq_contact;  // forward_dynamics_contact: a under the contacts
  std::vector<Scalar> bias;         // forward_dynamics_crba, _contact: C(q, v) v + g(q)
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
  // (nv x m), the L D L^T factor of G = J Y (m x m), the multipliers of the contact
  // constraint (m: forward_dynamics_contact's forces, impulse_dynamics' impulses), and
  // impulse_dynamics' velocity after the impact (nv)
  std::vector<Scalar> Jc, gamma, Yc, Gc, lambda_c, v_plus;
  std::vector<Scalar> q_next;  // integrate: nq
  std::vector<Scalar> dv;      // difference: nv
  // rnea_derivatives: dID/dq, dID/dv at its arguments, nv x nv (tangent space)
  std::vector<Scalar> dtau_dq, dtau_dv;
  // forward-dynamics derivatives on numbers: their right-hand sides as rows, nv x (3 nv + 6 nb)
  std::vector<Scalar> solve_rows;
  // the regressors (sized by their first use): joint_torque_regressor's Y (nv x 10 nb),
  // kinetic_energy_regressor's Y_T and potential_energy_regressor's Y_U (1 x 10 nb)
  std::vector<Scalar> Y, Y_kinetic, Y_potential;
};

}  // namespace casadyn

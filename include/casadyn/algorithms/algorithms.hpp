// Layer 4: the rigid-body algorithms, templated on the scalar (double, casadi::SX).
// Each writes its result into `data` and returns a reference to it. Vectors are std::vector
// of size nq or nv; matrices are column-major; f_ext is 6 x nb column-major (column j is the
// wrench [f; n] on body j, in body j's frame about its origin), or null for none.
// Sizes are checked at entry (std::invalid_argument naming the argument).
#pragma once

#include <vector>

#include "casadyn/algorithms/data.hpp"

namespace casadyn {

template <class Scalar>
using Vector = std::vector<Scalar>;

// Poses of every body: data.X_parent_body, data.X_world_body.
template <class Scalar>
void forward_kinematics(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q);

// Inverse dynamics by RNEA (RBDA table 5.1): tau = M(q) a + C(q, v) v + g(q) - sum_j J_j^T f_j.
template <class Scalar>
const Vector<Scalar>& rnea(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                           const Vector<Scalar>& v, const Vector<Scalar>& a,
                           const Vector<Scalar>* f_ext = nullptr);

// C(q, v) v: RNEA with a = 0 and gravity off; data.Cv.
template <class Scalar>
const Vector<Scalar>& coriolis(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                               const Vector<Scalar>& v);

// g(q): RNEA with v = a = 0; data.g.
template <class Scalar>
const Vector<Scalar>& gravity(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q);

// The joint-space inertia matrix M(q) by CRBA (RBDA table 6.2), dense and symmetric.
template <class Scalar>
const Vector<Scalar>& crba(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q);

// Forward dynamics by ABA (RBDA table 7.1): a = M^-1 (tau - C v - g + sum J^T f_ext).
// On double, throws NumericError naming the joint where a pivot d = S^T IA S is not positive.
template <class Scalar>
const Vector<Scalar>& aba(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                          const Vector<Scalar>& v, const Vector<Scalar>& tau,
                          const Vector<Scalar>* f_ext = nullptr);

// Forward dynamics by CRBA and the tree-sparse L^T D L factorisation (RBDA table 6.3).
template <class Scalar>
const Vector<Scalar>& forward_dynamics_crba(const Model& model, Data<Scalar>& data,
                                            const Vector<Scalar>& q, const Vector<Scalar>& v,
                                            const Vector<Scalar>& tau);

// The tree-sparse factorisation M = L^T D L of data.M (after crba) into data.ltdl, and the solve
// x <- M^-1 x with it (RBDA table 6.3). On double, a pivot that is not positive throws.
template <class Scalar>
void ltdl_factor(const Model& model, Data<Scalar>& data);
template <class Scalar>
void ltdl_solve(const Model& model, const Data<Scalar>& data, Scalar* x);

// The Coriolis matrix with dM/dt = C + C^T and C v = coriolis(q, v) (Christoffel symbols
// for a fixed base), as Pinocchio's computeCoriolisMatrix.
template <class Scalar>
const Vector<Scalar>& coriolis_matrix(const Model& model, Data<Scalar>& data,
                                      const Vector<Scalar>& q, const Vector<Scalar>& v);

// 1/2 v^T M v
template <class Scalar>
Scalar kinetic_energy(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                      const Vector<Scalar>& v);

// -m_total g^T com (moving bodies only)
template <class Scalar>
Scalar potential_energy(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q);

// The centre of mass of the moving bodies, world frame.
template <class Scalar>
Vec3<Scalar> center_of_mass(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q);

// The pose of a frame in the world (after forward_kinematics).
template <class Scalar>
Transform<Scalar> frame_pose(const Model& model, const Data<Scalar>& data, int frame);

// The derivatives of inverse dynamics in the tangent space (Carpentier & Mansard 2018):
// data.dtau_dq and data.dtau_dv (nv x nv, column-major), and data.tau; dtau/da is M (crba).
template <class Scalar>
void rnea_derivatives(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                      const Vector<Scalar>& v, const Vector<Scalar>& a,
                      const Vector<Scalar>* f_ext = nullptr);

// q (+) dv (nq): per joint additive, SE(3) exponential for floating joints (dv in the child
// frame), SE(2) for planar ones; Pinocchio's integrate. data.q_next.
template <class Scalar>
const Vector<Scalar>& integrate(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                                const Vector<Scalar>& dv);

// q1 (-) q0 (nv), with q0 (+) (q1 (-) q0) = q1; Pinocchio's difference. data.dv.
template <class Scalar>
const Vector<Scalar>& difference(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q0,
                                 const Vector<Scalar>& q1);

enum class JacobianFrame { world, local };

// The 6 x nv frame Jacobian, rows [linear; angular], at the frame origin, in world axes or in
// the frame's axes: data.J (column-major). Runs forward_kinematics.
template <class Scalar>
const Vector<Scalar>& frame_jacobian(const Model& model, Data<Scalar>& data,
                                     const Vector<Scalar>& q, int frame, JacobianFrame axes);

// Forward kinematics to second order (frame_kinematics.hxx): the poses, and per body the world
// velocity data.v_world and (with a) the world acceleration without gravity data.a_world,
// spatial, about the world origin; data.S_world the world joint axes.
template <class Scalar>
void forward_kinematics(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                        const Vector<Scalar>& v);
template <class Scalar>
void forward_kinematics(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                        const Vector<Scalar>& v, const Vector<Scalar>& a);

// The frame's twist [linear velocity of its origin; angular velocity], world axes (Pinocchio's
// LOCAL_WORLD_ALIGNED) or frame axes (LOCAL). After forward_kinematics(q, v, ...).
template <class Scalar>
Motion<Scalar> frame_velocity(const Model& model, const Data<Scalar>& data, int frame,
                              JacobianFrame axes);

// The frame's classical acceleration [acceleration of its origin; angular acceleration],
// axes as frame_velocity. After forward_kinematics(q, v, &a).
template <class Scalar>
Motion<Scalar> frame_classical_acceleration(const Model& model, const Data<Scalar>& data, int frame,
                                            JacobianFrame axes);

// dJ/dt along v of frame_jacobian(q, frame, axes): data.dJ (6 x nv, column-major). With J,
// J a + dJ v is the classical acceleration (world axes) or the spatial one (frame axes).
template <class Scalar>
const Vector<Scalar>& frame_jacobian_time_variation(const Model& model, Data<Scalar>& data,
                                                    const Vector<Scalar>& q,
                                                    const Vector<Scalar>& v, int frame,
                                                    JacobianFrame axes);

// The velocity of the centre of mass (moving bodies), world frame.
template <class Scalar>
Vec3<Scalar> center_of_mass_velocity(const Model& model, Data<Scalar>& data,
                                     const Vector<Scalar>& q, const Vector<Scalar>& v);

// d com / dq (3 x nv, tangent space): data.Jcom.
template <class Scalar>
const Vector<Scalar>& center_of_mass_jacobian(const Model& model, Data<Scalar>& data,
                                              const Vector<Scalar>& q);

// The centroidal momentum [linear; angular] about the CoM, world axes: Ag(q) v.
template <class Scalar>
Force<Scalar> centroidal_momentum(const Model& model, Data<Scalar>& data, const Vector<Scalar>& q,
                                  const Vector<Scalar>& v);

// The centroidal momentum matrix Ag (6 x nv): data.Ag.
template <class Scalar>
const Vector<Scalar>& centroidal_momentum_matrix(const Model& model, Data<Scalar>& data,
                                                 const Vector<Scalar>& q);

// dAg/dt along v (6 x nv), Pinocchio's dccrba / computeCentroidalMapTimeVariation: data.dAg;
// d/dt (Ag v) = Ag a + dAg v.
template <class Scalar>
const Vector<Scalar>& centroidal_momentum_matrix_dot(const Model& model, Data<Scalar>& data,
                                                     const Vector<Scalar>& q,
                                                     const Vector<Scalar>& v);

// A contact (forward_dynamics_contact, impulse_dynamics): dim 3 holds the frame origin's
// linear motion, dim 6 the whole frame's (world axes).
struct Contact {
  int frame = 0;
  int dim = 3;
};

// Contact-constrained forward dynamics (contact.hxx): a (data.ddq_contact) and the contact forces
// data.lambda_c (m, the contacts' rows in order, world axes; a 6d one [f; n], n about the frame
// origin) with J a + J-dot v = 0 and M a + b = tau + J^T lambda. On double, contact rows that
// are dependent at q throw NumericError.
template <class Scalar>
const Vector<Scalar>& forward_dynamics_contact(const Model& model, Data<Scalar>& data,
                                               const Vector<Scalar>& q, const Vector<Scalar>& v,
                                               const Vector<Scalar>& tau,
                                               const std::vector<Contact>& contacts);

// Impulse dynamics at an impact (restitution 0): v_plus (data.v_plus) and the impulses
// data.lambda_c with J v_plus = 0 and M (v_plus - v) = J^T impulse.
template <class Scalar>
const Vector<Scalar>& impulse_dynamics(const Model& model, Data<Scalar>& data,
                                       const Vector<Scalar>& q, const Vector<Scalar>& v,
                                       const std::vector<Contact>& contacts);

// Wrenches at frames as f_ext: column j of f_frames (6 x k) is the wrench [f; n] at frame
// frames[j], world axes, n about the frame origin; the result (data.f_ext_of_frames, 6 x nb)
// holds each body's sum of them in its frame about its origin. Runs forward_kinematics(q).
template <class Scalar>
const Vector<Scalar>& body_wrenches_of_frame_wrenches(const Model& model, Data<Scalar>& data,
                                                      const Vector<Scalar>& q,
                                                      const std::vector<int>& frames,
                                                      const Vector<Scalar>& f_frames);

// The inertial-parameter regressors (algorithms/regressor.hxx), pi as inertial_parameters():
// tau = Y pi (nv x 10 nb), T = Y_T pi and U = Y_U pi (1 x 10 nb); data.Y, data.Y_kinetic and
// data.Y_potential, column-major.
template <class Scalar>
const Vector<Scalar>& joint_torque_regressor(const Model& model, Data<Scalar>& data,
                                             const Vector<Scalar>& q, const Vector<Scalar>& v,
                                             const Vector<Scalar>& a);
template <class Scalar>
const Vector<Scalar>& kinetic_energy_regressor(const Model& model, Data<Scalar>& data,
                                               const Vector<Scalar>& q, const Vector<Scalar>& v);
template <class Scalar>
const Vector<Scalar>& potential_energy_regressor(const Model& model, Data<Scalar>& data,
                                                 const Vector<Scalar>& q);

// The model's (the URDF's) inertial parameters pi, 10 per body in Model::bodies order.
std::vector<double> inertial_parameters(const Model& model);

}  // namespace casadyn

#include "casadyn/algorithms/instantiate.hpp"

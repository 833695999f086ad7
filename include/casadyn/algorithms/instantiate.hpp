// The algorithms are compiled once for double (src/algorithms/instantiate.cpp); other scalars
// include the .hxx definitions (see algorithms_impl.hpp) and instantiate them where used.
#pragma once

#define CASADYN_ALGORITHMS(EXTERN, Scalar)                                                         \
  EXTERN template struct Data<Scalar>;                                                             \
  EXTERN template void forward_kinematics(const Model&, Data<Scalar>&, const Vector<Scalar>&);     \
  EXTERN template const Vector<Scalar>& rnea(const Model&, Data<Scalar>&, const Vector<Scalar>&,   \
                                             const Vector<Scalar>&, const Vector<Scalar>&,         \
                                             const Vector<Scalar>*);                               \
  EXTERN template const Vector<Scalar>& coriolis(const Model&, Data<Scalar>&,                      \
                                                 const Vector<Scalar>&, const Vector<Scalar>&);    \
  EXTERN template const Vector<Scalar>& gravity(const Model&, Data<Scalar>&,                       \
                                                const Vector<Scalar>&);                            \
  EXTERN template const Vector<Scalar>& crba(const Model&, Data<Scalar>&, const Vector<Scalar>&);  \
  EXTERN template const Vector<Scalar>& aba(const Model&, Data<Scalar>&, const Vector<Scalar>&,    \
                                            const Vector<Scalar>&, const Vector<Scalar>&,          \
                                            const Vector<Scalar>*);                                \
  EXTERN template const Vector<Scalar>& forward_dynamics_crba(                                     \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&,                   \
      const Vector<Scalar>&);                                                                      \
  EXTERN template void ltdl_factor(const Model&, Data<Scalar>&);                                   \
  EXTERN template void ltdl_solve(const Model&, const Data<Scalar>&, Scalar*);                     \
  EXTERN template const Vector<Scalar>& coriolis_matrix(                                           \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&);                  \
  EXTERN template Scalar kinetic_energy(const Model&, Data<Scalar>&, const Vector<Scalar>&,        \
                                        const Vector<Scalar>&);                                    \
  EXTERN template Scalar potential_energy(const Model&, Data<Scalar>&, const Vector<Scalar>&);     \
  EXTERN template Vec3<Scalar> center_of_mass(const Model&, Data<Scalar>&, const Vector<Scalar>&); \
  EXTERN template void rnea_derivatives(const Model&, Data<Scalar>&, const Vector<Scalar>&,        \
                                        const Vector<Scalar>&, const Vector<Scalar>&,              \
                                        const Vector<Scalar>*);                                    \
  EXTERN template const Vector<Scalar>& integrate(const Model&, Data<Scalar>&,                     \
                                                  const Vector<Scalar>&, const Vector<Scalar>&);   \
  EXTERN template const Vector<Scalar>& difference(const Model&, Data<Scalar>&,                    \
                                                   const Vector<Scalar>&, const Vector<Scalar>&);  \
  EXTERN template Transform<Scalar> frame_pose(const Model&, const Data<Scalar>&, int);            \
  EXTERN template const Vector<Scalar>& frame_jacobian(const Model&, Data<Scalar>&,                \
                                                       const Vector<Scalar>&, int, JacobianFrame); \
  EXTERN template void forward_kinematics(const Model&, Data<Scalar>&, const Vector<Scalar>&,      \
                                          const Vector<Scalar>&);                                  \
  EXTERN template void forward_kinematics(const Model&, Data<Scalar>&, const Vector<Scalar>&,      \
                                          const Vector<Scalar>&, const Vector<Scalar>&);           \
  EXTERN template Motion<Scalar> frame_velocity(const Model&, const Data<Scalar>&, int,            \
                                                JacobianFrame);                                    \
  EXTERN template Motion<Scalar> frame_classical_acceleration(const Model&, const Data<Scalar>&,   \
                                                              int, JacobianFrame);                 \
  EXTERN template const Vector<Scalar>& frame_jacobian_time_variation(                             \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&, int,              \
      JacobianFrame);                                                                              \
  EXTERN template Vec3<Scalar> center_of_mass_velocity(                                            \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&);                  \
  EXTERN template const Vector<Scalar>& center_of_mass_jacobian(const Model&, Data<Scalar>&,       \
                                                                const Vector<Scalar>&);            \
  EXTERN template Force<Scalar> centroidal_momentum(const Model&, Data<Scalar>&,                   \
                                                    const Vector<Scalar>&, const Vector<Scalar>&); \
  EXTERN template const Vector<Scalar>& centroidal_momentum_matrix(const Model&, Data<Scalar>&,    \
                                                                   const Vector<Scalar>&);         \
  EXTERN template const Vector<Scalar>& centroidal_momentum_matrix_dot(                            \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&);                  \
  EXTERN template const Vector<Scalar>& body_wrenches_of_frame_wrenches(                           \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const std::vector<int>&,                 \
      const Vector<Scalar>&);                                                                      \
  EXTERN template const Vector<Scalar>& forward_dynamics_contact(                                  \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&,                   \
      const Vector<Scalar>&, const std::vector<Contact>&);                                         \
  EXTERN template const Vector<Scalar>& impulse_dynamics(                                          \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&,                   \
      const std::vector<Contact>&);                                                                \
  EXTERN template const Vector<Scalar>& joint_torque_regressor(                                    \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&,                   \
      const Vector<Scalar>&);                                                                      \
  EXTERN template const Vector<Scalar>& kinetic_energy_regressor(                                  \
      const Model&, Data<Scalar>&, const Vector<Scalar>&, const Vector<Scalar>&);                  \
  EXTERN template const Vector<Scalar>& potential_energy_regressor(const Model&, Data<Scalar>&,    \
                                                                   const Vector<Scalar>&);

namespace casadyn {
CASADYN_ALGORITHMS(extern, double)
}  // namespace casadyn

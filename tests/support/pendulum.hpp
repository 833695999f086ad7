// A single pendulum with a closed form, for the peers' link proofs: one revolute joint about y
// at the world origin, the link's centre of mass at (0, 0, -l) in the joint frame, mass m,
// inertia Iyy about the centre of mass; gravity (0, 0, -g). Its centre of mass is at
// (-l sin q, 0, -l cos q), so U = -m g l cos q and, with no Coriolis term for one joint,
//   tau = (Iyy + m l^2) a + m g l sin(q)
// whatever v is. Header-only and free of casadyn: Pinocchio's test may not link casadyn_core.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace casadyn::test {

struct Pendulum {
  static constexpr double m = 1.3, l = 0.45, Iyy = 0.02, g = 9.81;

  static double tau(double q, double a) { return (Iyy + m * l * l) * a + m * g * l * std::sin(q); }

  static std::string urdf() {
    std::ostringstream s;
    s.precision(17);
    s << "<robot name='pendulum'><link name='base'/>"
      << "<joint name='swing' type='revolute'><parent link='base'/><child link='bob'/>"
      << "<axis xyz='0 1 0'/><limit lower='-3.1' upper='3.1' effort='100' velocity='10'/></joint>"
      << "<link name='bob'><inertial><origin xyz='0 0 " << -l << "'/><mass value='" << m << "'/>"
      << "<inertia ixx='0.01' ixy='0' ixz='0' iyy='" << Iyy << "' iyz='0' izz='0.03'/>"
      << "</inertial></link></robot>";
    return s.str();
  }
};

// (q, v, a) at which the pendulum is checked.
struct PendulumState {
  double q, v, a;
};
inline constexpr PendulumState kPendulumStates[] = {
    {0.0, 0.0, 0.0}, {0.3, 0.5, -0.2}, {-2.1, 1.0, 0.7}, {1.2, -3.0, 2.0}, {3.0, 0.0, -1.5}};

}  // namespace casadyn::test

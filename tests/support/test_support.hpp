// Shared helpers of the C++ tests: model paths, the test robots, the seeded sampler
// (sampler.hpp), q-velocity maps, vector norms.
#pragma once

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/model/jcalc.hxx"
#include "sampler.hpp"

namespace casadyn::test {

inline std::string source_path(const std::string& rel) {
  return std::string(CASADYN_SOURCE_DIR) + "/" + rel;
}

inline std::string binary_path(const std::string& rel) {
  return std::string(CASADYN_BINARY_DIR) + "/" + rel;
}

// example-robot-data's robots/ folder (installed by setup.sh in the project's Python
// environment): CMake's CASADYN_ROBOT_DATA, cmake/CasadynPeers.cmake.
inline std::string robot_data(const std::string& rel) {
  return std::string(CASADYN_ROBOT_DATA) + "/" + rel;
}

struct RobotCase {
  std::string label, path;
  bool floating = false;
};

// The model of a test robot, with its floating base where the case has one.
inline Model load(const RobotCase& robot) {
  ModelOptions options;
  options.floating_base = robot.floating;
  return Model::from_file(robot.path, options);
}

// How GoogleTest (and so ctest's test list) shows a robot parameter: by its label.
inline void PrintTo(const RobotCase& robot, std::ostream* os) { *os << robot.label; }

// The robots the issue names (plus casadyn's own mixed-joint tree and generated chains).
inline std::vector<RobotCase> robot_cases() {
  return {
      {"pantilt", source_path("models/paper/pantilt.urdf")},
      {"ur5_mod", source_path("models/paper/ur5_mod.urdf")},
      {"snake", source_path("models/paper/snake_robot.urdf")},
      {"ur5", robot_data("ur_description/urdf/ur5_robot.urdf")},
      {"panda", robot_data("panda_description/urdf/panda.urdf")},
      {"talos", robot_data("talos_data/robots/talos_reduced.urdf"), true},
      {"baxter", robot_data("baxter_description/urdf/baxter.urdf")},
      {"double_pendulum", robot_data("double_pendulum_description/urdf/double_pendulum.urdf")},
      {"solo12", robot_data("solo_description/robots/solo12.urdf"), true},
      {"anymal", robot_data("anymal_b_simple_description/robots/anymal.urdf"), true},
      {"mixed_joints", source_path("tests/models/mixed_joints.urdf")},
      {"mixed_joints_floating", source_path("tests/models/mixed_joints.urdf"), true},
      {"chain7", binary_path("models/chains/chain_7dof.urdf")},
      {"chain30", binary_path("models/chains/chain_30dof.urdf")},
  };
}

// dq/dt for velocity v (v is not qdot for floating and planar joints).
inline std::vector<double> q_rate(const Model& model, const std::vector<double>& q,
                                  const std::vector<double>& v) {
  std::vector<double> qd(model.nq);
  for (const Body& b : model.bodies) {
    const JointModel& j = b.joint;
    const double* x = q.data() + j.idx_q;
    const double* w = v.data() + j.idx_v;
    double* d = qd.data() + j.idx_q;
    if (j.kind == JointKind::floating) {
      // position rate R v_lin; quaternion rate 1/2 quat (x) (omega, 0)
      const Vec3<double> vl{w[0], w[1], w[2]};
      const Mat3<double> R = detail::rotation_of_quaternion(x[3], x[4], x[5], x[6]);
      const Vec3<double> pd = R * vl;
      for (int k = 0; k < 3; ++k) d[k] = pd[k];
      const double qx = x[3], qy = x[4], qz = x[5], qw = x[6], ox = w[3], oy = w[4], oz = w[5];
      d[3] = 0.5 * (qw * ox + qy * oz - qz * oy);
      d[4] = 0.5 * (qw * oy + qz * ox - qx * oz);
      d[5] = 0.5 * (qw * oz + qx * oy - qy * ox);
      d[6] = -0.5 * (qx * ox + qy * oy + qz * oz);
    } else if (j.kind == JointKind::planar) {
      const double c = std::cos(x[2]), s = std::sin(x[2]);
      d[0] = c * w[0] - s * w[1], d[1] = s * w[0] + c * w[1], d[2] = w[2];
    } else {
      d[0] = w[0];
    }
  }
  return qd;
}

inline std::vector<double> axpy(const std::vector<double>& x, double h,
                                const std::vector<double>& d) {
  std::vector<double> r(x);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] += h * d[i];
  return r;
}

inline double max_abs(const std::vector<double>& x) {
  double m = 0;
  for (double e : x) m = std::max(m, std::abs(e));
  return m;
}

inline double max_diff(const std::vector<double>& x, const std::vector<double>& y) {
  double m = 0;
  for (std::size_t i = 0; i < x.size(); ++i) m = std::max(m, std::abs(x[i] - y[i]));
  return m;
}

}  // namespace casadyn::test

// The random states of the C++ tests, one sampler for all of them: seeded explicitly, and the
// same numbers on every platform (std::mt19937_64 is specified bit for bit; the real numbers
// are made from its output here, not by the standard library's distributions, whose
// algorithms are implementation-defined).
//
//   q()              a configuration in casadyn's layout: every 1-DOF joint within its limits
//                    (where it has lower < upper; else an angle or displacement in [-pi, pi]),
//                    planar joints (x, y) in [-1, 1] and theta in [-pi, pi], floating joints a
//                    position in [-1, 1]^3 and a unit quaternion (uniform on the 3-sphere)
//   v(), a(), tau()  nv entries in [-1, 1]
//   vector(n)        n entries in [-1, 1] (f_ext: 6 nb of them)
// Each takes an optional scale s: entries in [-s, s] instead.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "casadyn/model/model.hpp"

namespace casadyn::test {

class Sampler {
 public:
  Sampler(const Model& model, std::uint64_t seed) : model_(model), rng_(seed) {}

  std::vector<double> q() {
    std::vector<double> q(model_.nq, 0.0);
    for (const Body& b : model_.bodies) {
      const JointModel& j = b.joint;
      double* x = q.data() + j.idx_q;
      switch (j.kind) {
        case JointKind::floating: {
          for (int k = 0; k < 3; ++k) x[k] = uniform(-1, 1);
          unit_quaternion(x + 3);
          break;
        }
        case JointKind::planar:
          x[0] = uniform(-1, 1), x[1] = uniform(-1, 1), x[2] = uniform(-kPi, kPi);
          break;
        case JointKind::translation:
          for (int k = 0; k < 3; ++k) x[k] = uniform(-1, 1);
          break;
        case JointKind::spherical: {  // w x y z: the unit quaternion of x y z w, rotated
          double xyzw[4];
          unit_quaternion(xyzw);
          x[0] = xyzw[3], x[1] = xyzw[0], x[2] = xyzw[1], x[3] = xyzw[2];
          break;
        }
        case JointKind::revolute:
        case JointKind::prismatic: {
          const bool limited = j.limit.lower && j.limit.upper && *j.limit.lower < *j.limit.upper;
          x[0] = limited ? uniform(*j.limit.lower, *j.limit.upper) : uniform(-kPi, kPi);
          break;
        }
      }
    }
    return q;
  }
  std::vector<double> v(double scale = 1) { return vector(model_.nv, scale); }
  std::vector<double> a(double scale = 1) { return vector(model_.nv, scale); }
  std::vector<double> tau(double scale = 1) { return vector(model_.nv, scale); }
  std::vector<double> vector(int n, double scale = 1) {
    std::vector<double> x(n);
    for (double& e : x) e = uniform(-scale, scale);
    return x;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;

  // [0, 1) from the top 53 bits of one draw.
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // (x, y, z, w), uniform on the unit 3-sphere: a point drawn uniformly in the unit 4-ball
  // (by rejection from the cube; not too close to 0) and normalised.
  void unit_quaternion(double* x) {
    for (;;) {
      double n2 = 0;
      for (int k = 0; k < 4; ++k) x[k] = uniform(-1, 1), n2 += x[k] * x[k];
      if (n2 > 1e-4 && n2 <= 1) {
        const double n = std::sqrt(n2);
        for (int k = 0; k < 4; ++k) x[k] /= n;
        return;
      }
    }
  }

  const Model& model_;
  std::mt19937_64 rng_;
};

}  // namespace casadyn::test

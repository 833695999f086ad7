// The base parameters: the combinations of the inertial parameters pi that inverse dynamics
// depends on (Gautier 1990; Khalil & Dombre, "Modeling, identification and control of robots",
// ch. 12), found numerically: the regressor stacked on random samples (fixed seed), QR with
// column pivoting, rank at |R_kk| <= tolerance |R_00|. Double only, computed once per model.
#pragma once

#include <vector>

#include "casadyn/model/model.hpp"

namespace casadyn {

struct BaseParameters {
  int count = 0;               // the number of base parameters
  int parameters = 0;          // 10 nb, the length of pi
  double tolerance = 0;        // the rank cut, relative to |R_00|
  int samples = 0;             // (q, v, a) samples stacked
  double smallest_kept = 0;    // min |R_kk| / |R_00| over the kept columns
  double largest_dropped = 0;  // max |R_kk| / |R_00| over the others (0 where none)
  std::vector<int> columns;    // the regressor columns kept (indices into pi), increasing
  std::vector<double> matrix;  // count x parameters, row-major: pi_b = matrix pi
};

// The rank cut of compute_base_parameters, and the largest model it takes.
inline constexpr double kBaseParameterTolerance = 1e-8;
inline constexpr int kBaseParameterMaxBodies = 100;

// Computes them (no cache). Throws ModelError for a model of more than
// kBaseParameterMaxBodies bodies.
BaseParameters compute_base_parameters(const Model& model);

// The model's base parameters, computed on first use and kept with the model.
const BaseParameters& base_parameters(const Model& model);

}  // namespace casadyn

// The mutable workspace of the algorithms (Pinocchio's Data): everything an algorithm
// writes, sized once for a model so that the numeric path allocates nothing per call (the
// dense nv x nv M and C on the first call that needs them).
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
  std::vector<Inertia<Scalar>> I;                      // body inertias, body frame
  std::vector<std::array<Motion<Scalar>, 6>> S;        // motion subspace columns, body frame
  std::vector<Transform<Scalar>> X_body_frame;         // frame placements
  std::vector<int> parent_dof;  // lambda(i): the dof before i on the path to the root, or -1
  Motion<Scalar> a_gravity;     // the world's fictitious acceleration, -g

  // Kinematics
  std::vector<Transform<Scalar>> X_parent_body;  // body i in its parent (i.e. liMi)
  std::vector<Transform<Scalar>> X_world_body;   // body i in the world (oMi)
  std::vector<Motion<Scalar>> v, a;              // body velocities, accelerations (body frame)
  std::vector<Force<Scalar>> f;                  // body forces (body frame)

  // Articulated-body algorithm
  std::vector<ArticulatedInertia<Scalar>> IA;
  std::vector<Force<Scalar>> pA;
  std::vector<Motion<Scalar>> c;
  std::vector<std::array<Force<Scalar>, 6>> U;
  std::vector<std::array<Scalar, 36>> Dinv;  // nv x nv per joint, column-major
  std::vector<std::array<Scalar, 6>> u;

  // Composite rigid-body and Coriolis-matrix quantities
  std::vector<Inertia<Scalar>> Ic;
  std::vector<std::array<Scalar, 36>> Bc;  // world-frame 6x6 per body, column-major
  std::vector<Motion<Scalar>> Jw, dJw;     // world-frame joint axes and their rates, per dof

  // Outputs: vectors of size nv, matrices column-major
  std::vector<Scalar> tau, ddq, M, C, J, bias;
};

}  // namespace casadyn

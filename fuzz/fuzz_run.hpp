// What both fuzz targets do after reading: one numeric RNEA, CRBA and ABA on small models, and
// the one place that says which exceptions are documented (any other aborts: a finding).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "casadyn/algorithms/algorithms.hpp"
#include "casadyn/model/model.hpp"
#include "casadyn/urdf/urdf.hpp"

namespace casadyn::fuzz {

inline constexpr int kMaxBodiesForDynamics = 200;

// q = 0 with unit quaternions (w = 1) where a joint has one, so that q is a valid configuration.
inline std::vector<double> zero_configuration(const Model& model) {
  std::vector<double> q(model.nq, 0.0);
  for (const Body& body : model.bodies) {
    if (body.joint.kind == JointKind::floating) q[body.joint.idx_q + 6] = 1.0;
    if (body.joint.kind == JointKind::spherical) q[body.joint.idx_q] = 1.0;
  }
  return q;
}

inline void run_dynamics(const Model& model) {
  if (model.nb() > kMaxBodiesForDynamics) return;
  Data<double> data(model);
  const std::vector<double> q = zero_configuration(model);
  const std::vector<double> v(model.nv, 0.1), a(model.nv, 1.0);
  const std::vector<double> tau = rnea(model, data, q, v, a);
  crba(model, data, q);
  aba(model, data, q, v, tau);
}

// Runs f; the readers' and the model's documented exceptions are fine, anything else aborts.
template <class F>
int guarded(F&& f) {
  try {
    f();
  } catch (const urdf::ParseError&) {
  } catch (const ModelError&) {
  } catch (const NumericError&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "undocumented exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace casadyn::fuzz

#include "model_json.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace casadyn::cli {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

// -0 written as 0 (rpy_of gives -0 for a zero pitch).
double plain(double x) { return x == 0 ? 0.0 : x; }

json vec3(double x, double y, double z) { return json::array({plain(x), plain(y), plain(z)}); }
json vec3(const Vec3<double>& x) { return vec3(x[0], x[1], x[2]); }

json joint_json(const JointModel& joint) {
  return {{"name", joint.name},
          {"type", urdf::to_string(joint.urdf_type)},
          {"idx_q", joint.idx_q},
          {"nq", joint.nq},
          {"idx_v", joint.idx_v},
          {"nv", joint.nv},
          {"lower", optional_number(joint.limit.lower)},
          {"upper", optional_number(joint.limit.upper)},
          {"velocity", optional_number(joint.limit.velocity)},
          {"effort", optional_number(joint.limit.effort)},
          {"damping", joint.damping},
          {"friction", joint.friction}};
}

}  // namespace

json model_json(const Model& model) {
  json bodies = json::array(), frames = json::array();
  std::vector<const JointModel*> joints_in_q_order;
  for (const Body& body : model.bodies) {
    joints_in_q_order.push_back(&body.joint);
    bodies.push_back({{"name", body.name},
                      {"parent", body.parent},
                      {"joint", body.joint.name},
                      {"mass", body.mass}});
  }
  std::stable_sort(joints_in_q_order.begin(), joints_in_q_order.end(),
                   [](const JointModel* a, const JointModel* b) { return a->idx_q < b->idx_q; });
  json joints = json::array();
  for (const JointModel* joint : joints_in_q_order) joints.push_back(joint_json(*joint));

  for (const Frame& frame : model.frames) {
    const urdf::Vec3 rpy = rpy_of(frame.X_body_frame.R);
    frames.push_back({{"name", frame.name},
                      {"body", frame.body},
                      {"xyz", vec3(frame.X_body_frame.p)},
                      {"rpy", vec3(rpy[0], rpy[1], rpy[2])}});
  }
  json warnings = json::array();
  for (const urdf::Diagnostic& warning : model.warnings)
    warnings.push_back(warning.format("warning"));

  // (nlohmann::json writes the keys sorted.)
  return {{"robot", model.name},     {"floating_base", model.floating_base},
          {"gravity", vec3(model.gravity)}, {"nq", model.nq},
          {"nv", model.nv},          {"joints", std::move(joints)},
          {"bodies", std::move(bodies)}, {"frames", std::move(frames)},
          {"warnings", std::move(warnings)}};
}

}  // namespace casadyn::cli

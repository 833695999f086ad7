#include "casadyn/codegen/manifest.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "casadyn/algorithms/base_parameters.hpp"
#include "casadyn/catalogue/names.hpp"
#include "casadyn/codegen/compile_policy.hpp"

namespace casadyn {

namespace {

Json optional_number(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }

// -0 written as 0 (rpy_of gives -0 for a zero pitch).
double plain(double x) { return x == 0 ? 0.0 : x; }

Json vec3(double x, double y, double z) { return Json::array({plain(x), plain(y), plain(z)}); }
Json vec3(const Vec3<double>& x) { return vec3(x[0], x[1], x[2]); }

Json joint_json(const JointModel& joint) {
  return {{"name", joint.name},
          {"type", joint.type},
          {"idx_q", joint.idx_q},
          {"nq", joint.nq},
          {"idx_v", joint.idx_v},
          {"nv", joint.nv},
          {"lower", optional_number(joint.limit.lower)},
          {"upper", optional_number(joint.limit.upper)},
          {"velocity", optional_number(joint.limit.velocity)},
          {"effort", optional_number(joint.limit.effort)},
          {"damping", joint.damping},
          {"friction", joint.friction},
          {"armature", joint.armature}};
}

Json io_json(const casadi::Function& f, bool inputs) {
  Json list = Json::array();
  const casadi_int n = inputs ? f.n_in() : f.n_out();
  for (casadi_int i = 0; i < n; ++i) {
    const casadi::Sparsity& sp = inputs ? f.sparsity_in(i) : f.sparsity_out(i);
    Json entry = {{"name", inputs ? f.name_in(i) : f.name_out(i)},
                  {"rows", sp.size1()},
                  {"cols", sp.size2()}};
    if (!inputs) {  // the stored entries, compressed column storage (docs/catalogue.md "Sparsity")
      entry["nnz"] = sp.nnz();
      entry["colind"] = sp.get_colind();
      entry["row"] = sp.get_row();
    }
    list.push_back(std::move(entry));
  }
  return list;
}

// {count, tolerance, samples, smallest_kept, largest_dropped, columns, matrix (count rows of
// 10 nb)}, or null for a model too large for them.
Json base_parameters_json(const Model& model, const ParameterOptions& parameters) {
  if (model.nb() > kBaseParameterMaxBodies) return nullptr;
  const BaseParameters& base = base_parameters(model, parameters);
  Json matrix = Json::array();
  for (int r = 0; r < base.count; ++r) {
    Json row = Json::array();
    for (int c = 0; c < base.parameters; ++c)
      row.push_back(plain(base.matrix[std::size_t(r) * std::size_t(base.parameters) + c]));
    matrix.push_back(std::move(row));
  }
  return {{"count", base.count},
          {"tolerance", base.tolerance},
          {"samples", base.samples},
          {"smallest_kept", base.smallest_kept},
          {"largest_dropped", base.largest_dropped},
          {"columns", base.columns},
          {"matrix", std::move(matrix)}};
}

}  // namespace

Json catalogue_manifest(const Model& model) {
  Json list = Json::array();
  for (const FunctionSpec& spec : catalogue()) {
    const FunctionName f{spec.kind, spec.per_frame && !model.frames.empty() ? 0 : -1,
                         DerivativeForm::none};
    auto arguments = [](const std::vector<Argument>& args) {
      Json out = Json::array();
      for (const Argument& a : args)
        out.push_back({{"name", a.name}, {"rows", a.rows}, {"cols", a.cols}});
      return out;
    };
    list.push_back({{"kind", spec.name},
                    {"per_frame", spec.per_frame},
                    {"inputs", arguments(inputs(model, f))},
                    {"outputs", arguments(outputs(model, f))},
                    {"needs_forward_dynamics", spec.needs_forward_dynamics},
                    {"default", spec.in_default_set},
                    {"analytical_derivatives", has_analytical_derivatives(spec.kind)}});
  }
  return list;
}

Json function_manifest(const std::string& name, const casadi::Function& f) {
  return {{"name", name},
          {"symbol", f.name()},
          {"inputs", io_json(f, true)},
          {"outputs", io_json(f, false)},
          {"n_instructions", code_size(f).n_instructions},
          {"n_nodes", code_size(f).n_nodes}};
}

Json call_options_json(const CallOptions& options) {
  Json fields = Json::object();
  for (const CallOption& o : call_option_table())
    fields[o.name] = o.list ? Json(options.*o.list) : Json(options.*o.on);
  return fields;
}

Json model_options_json(const Model& model) {
  Json lock = Json::object();
  for (const LockedJoint& locked : model.locked) lock[locked.joint] = locked.value;
  Json options = {{"lock", std::move(lock)}, {"mimic", model.mimic != nullptr}};
  if (model.mimic) {
    Json joints = Json::array();
    for (const MimicJoint& m : model.mimic->joints)
      joints.push_back({{"joint", m.joint},
                        {"target", m.target},
                        {"multiplier", m.multiplier},
                        {"offset", m.offset}});
    options["mimic_joints"] = std::move(joints);
  }
  return options;
}

Json model_manifest(const Model& model, const ParameterOptions& parameters) {
  Json bodies = Json::array(), joints = Json::array(), frames = Json::array();
  std::vector<const JointModel*> joints_in_q_order;
  if (model.public_bodies.empty()) {
    for (const Body& body : model.bodies) {
      if (body.joint.nv > 0) joints_in_q_order.push_back(&body.joint);  // not --mimic's mimics
      bodies.push_back({{"name", body.name},
                        {"parent", body.parent},
                        {"joint", body.joint.name},
                        {"joints", Json::array({body.joint.name})},
                        {"mass", body.mass}});
    }
  } else {  // MJCF: MuJoCo's bodies and joints
    for (const PublicBody& body : model.public_bodies)
      bodies.push_back({{"name", body.name},
                        {"parent", body.parent},
                        {"joint", body.joints.empty() ? Json(nullptr) : Json(body.joints.front())},
                        {"joints", body.joints},
                        {"mass", body.inertia.mass}});
    for (const JointModel& joint : model.public_joints) joints_in_q_order.push_back(&joint);
  }
  std::stable_sort(joints_in_q_order.begin(), joints_in_q_order.end(),
                   [](const JointModel* a, const JointModel* b) { return a->idx_q < b->idx_q; });
  for (const JointModel* joint : joints_in_q_order) joints.push_back(joint_json(*joint));

  const FunctionNames names(model);
  for (std::size_t i = 0; i < model.frames.size(); ++i) {
    const Frame& frame = model.frames[i];
    const urdf::Vec3 rpy = rpy_of(frame.X_body_frame.R);
    frames.push_back({{"name", frame.name},
                      {"identifier", names.identifiers()[i]},
                      {"body", frame.body},
                      {"xyz", vec3(frame.X_body_frame.p)},
                      {"rpy", vec3(rpy[0], rpy[1], rpy[2])}});
  }
  Json warnings = Json::array();
  for (const urdf::Diagnostic& warning : model.warnings)
    warnings.push_back(warning.format("warning"));

  return {
      {"robot", model.name},
      {"format", model.format},
      {"floating_base", model.floating_base},
      {"gravity", vec3(model.gravity)},
      {"model_options", model_options_json(model)},
      {"nq", model.nq},
      {"nv", model.nv},
      {"joints", std::move(joints)},
      {"bodies", std::move(bodies)},
      {"frames", std::move(frames)},
      {"warnings", std::move(warnings)},
      {"inertial_parameters", identified_parameters(model, parameters)},
      {"base_parameters", model.mimic ? Json(nullptr) : base_parameters_json(model, parameters)}};
}

}  // namespace casadyn

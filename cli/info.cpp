// `casadyn info URDF [--floating] [--json] [--strict] [--lock JOINT=VALUE,...] [--mimic]`: the
// tree, the q/v layout, the masses, the frames and the warnings of a model.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "casadyn/codegen/manifest.hpp"
#include "commands.hpp"

namespace casadyn::cli {
namespace {

struct InfoOptions {
  std::string urdf;
  bool floating = false, json = false, strict = false;
  ModelCliOptions model;
};

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x == 0 ? 0.0 : x);  // no "-0"
  return buffer;
}

std::string optional_number(const std::optional<double>& x) { return x ? number(*x) : "-"; }

std::string triple(double x, double y, double z) {
  return "[" + number(x) + ", " + number(y) + ", " + number(z) + "]";
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

std::string body_name(const Model& model, int body) {
  return body < 0 ? "world" : model.bodies[body].name;
}

// Deeper bodies are indented as this depth and say theirs ("[depth 41]"): indenting by the
// depth itself makes the tree of a 20 000-link chain 400 MB of spaces.
constexpr int kMaxIndent = 40;

void print_tree(const Model& model, std::ostream& out) {
  // Each body's parent and its line (MJCF: MuJoCo's bodies, with their joints), in topological
  // order: a parent is printed before its children.
  std::vector<std::pair<int, std::string>> nodes;
  for (const PublicBody& body : model.public_bodies) {
    std::string joints;
    for (const std::string& j : body.joints) joints += (joints.empty() ? "" : ", ") + j;
    nodes.push_back(
        {body.parent, body.name + "  (" + (joints.empty() ? "welded" : "joints " + joints) + ")"});
  }
  if (model.public_bodies.empty())
    for (const Body& body : model.bodies)
      nodes.push_back(
          {body.parent, body.name + "  (joint " + body.joint.name + ", " + body.joint.type + ")"});
  std::vector<int> depth(nodes.size(), 0);
  out << "tree:\n  world\n";
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    depth[i] = nodes[i].first < 0 ? 1 : depth[std::size_t(nodes[i].first)] + 1;
    out << std::string(2 * std::min(depth[i], kMaxIndent), ' ') << "  ";
    if (depth[i] > kMaxIndent) out << "[depth " << depth[i] << "] ";
    out << nodes[i].second << '\n';
  }
}

void print_layout(const Model& model, std::ostream& out) {
  out << "q/v layout:\n  " << pad("joint", 24) << pad("type", 12)
      << "idx_q nq idx_v nv  lower      upper      velocity   effort     damping  friction\n";
  std::vector<const JointModel*> joints;
  for (const Body& body : model.bodies) joints.push_back(&body.joint);
  if (!model.public_bodies.empty()) {  // MJCF: MuJoCo's joints
    joints.clear();
    for (const JointModel& joint : model.public_joints) joints.push_back(&joint);
  }
  for (const JointModel* joint : joints) {
    const JointModel& j = *joint;
    char slots[40];
    std::snprintf(slots, sizeof slots, "%5d %2d %5d %2d  ", j.idx_q, j.nq, j.idx_v, j.nv);
    out << "  " << pad(j.name, 24) << pad(j.type, 12) << slots
        << pad(optional_number(j.limit.lower), 11) << pad(optional_number(j.limit.upper), 11)
        << pad(optional_number(j.limit.velocity), 11) << pad(optional_number(j.limit.effort), 11)
        << pad(number(j.damping), 9) << number(j.friction) << '\n';
  }
}

void print_masses(const Model& model, std::ostream& out) {
  out << "masses (kg):\n";
  double total = 0;
  if (model.public_bodies.empty()) {
    for (const Body& body : model.bodies) {
      out << "  " << pad(body.name, 24) << number(body.mass) << '\n';
      total += body.mass;
    }
  } else {  // MJCF: MuJoCo's bodies, those welded to the world apart
    for (const PublicBody& body : model.public_bodies) {
      out << "  " << pad(body.name, 24) << number(body.inertia.mass) << '\n';
      if (body.body >= 0) total += body.inertia.mass;
    }
  }
  out << "  " << pad("total (moving)", 24) << number(total) << '\n';
  if (model.world_inertia.mass != 0)
    out << "  " << pad("fixed to the world", 24) << number(model.world_inertia.mass) << '\n';
}

void print_frames(const Model& model, std::ostream& out) {
  out << "frames (placement in the body frame):\n";
  for (const Frame& frame : model.frames) {
    const urdf::Vec3 rpy = rpy_of(frame.X_body_frame.R);
    const Vec3<double>& p = frame.X_body_frame.p;
    out << "  " << pad(frame.name, 24) << "body " << pad(body_name(model, frame.body), 20) << "xyz "
        << triple(p[0], p[1], p[2]) << "  rpy " << triple(rpy[0], rpy[1], rpy[2]) << '\n';
  }
}

void print_info(const Model& model, std::ostream& out) {
  out << "robot: " << model.name << '\n'
      << model.format << ": " << model.urdf_file << '\n'
      << "floating base: " << (model.floating_base ? "yes" : "no") << '\n'
      << "gravity: " << triple(model.gravity[0], model.gravity[1], model.gravity[2]) << '\n'
      << "nq = " << model.nq << ", nv = " << model.nv << ", bodies = " << model.n_public_bodies()
      << '\n';
  print_tree(model, out);
  print_layout(model, out);
  if (model.mimic) {  // their q and v slices are empty: they follow their targets
    out << "mimic joints (--mimic):\n";
    for (const MimicJoint& m : model.mimic->joints)
      out << "  " << pad(m.joint, 24) << "= " << number(m.multiplier) << " * " << m.target << " + "
          << number(m.offset) << '\n';
  }
  print_masses(model, out);
  print_frames(model, out);
  out << (model.warnings.empty() ? "warnings: none\n" : "warnings:\n");
  for (const urdf::Diagnostic& warning : model.warnings)
    out << "  " << warning.format("warning") << '\n';
  if (!model.singular_joints().empty()) {
    out << "forward dynamics is singular at:\n";
    for (const std::string& joint : model.singular_joints()) out << "  " << joint << '\n';
  }
}

int run_info(const InfoOptions& options) {
  ModelOptions model_options;
  model_options.floating_base = options.floating;
  model_options.strict = options.strict;
  options.model.apply(model_options);
  const Model model = load_model(options.urdf, model_options);
  if (options.json) {
    Json info = model_manifest(model);
    info["catalogue"] = catalogue_manifest(model);
    std::cout << info.dump(2) << '\n';
  } else {
    print_info(model, std::cout);
  }
  return 0;
}

}  // namespace

Command add_info(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* info = app.add_subcommand("info", "The tree, q/v layout, masses and warnings");
  info->add_option("urdf", options->urdf, "URDF file")->required();
  info->add_flag("--floating", options->floating, "Add a floating base (joint root_joint)");
  info->add_flag("--json", options->json, "One JSON object with the model fields of manifest.json");
  info->add_flag("--strict", options->strict, "Treat warnings as errors");
  options->model.add(info);
  return {info, [options] { return run_info(*options); }};
}

}  // namespace casadyn::cli

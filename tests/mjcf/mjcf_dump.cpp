// casadyn_mjcf_dump FILE [--strict]: the MJCF reader's compiled description of FILE as JSON on
// stdout (test_mjcf_reader.py compares it with MuJoCo's mjModel). On an error, prints it on
// stderr and exits 1.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "casadyn/mjcf/mjcf.hpp"

namespace {

using nlohmann::json;
namespace mjcf = casadyn::mjcf;

json site_json(const mjcf::Site& site) {
  return {{"name", site.name}, {"pos", site.pos}, {"quat", site.quat}, {"line", site.line}};
}

json joint_json(const mjcf::Joint& joint) {
  return {{"name", joint.name},
          {"type", mjcf::to_string(joint.type)},
          {"pos", joint.pos},
          {"axis", joint.axis},
          {"ref", joint.ref},
          {"springref", joint.springref},
          {"stiffness", joint.stiffness},
          {"frictionloss", joint.frictionloss},
          {"damping", joint.damping},
          {"armature", joint.armature},
          {"limited", joint.limited},
          {"range", {joint.range[0], joint.range[1]}},
          {"line", joint.line}};
}

json body_json(const mjcf::Body& body) {
  json joints = json::array(), sites = json::array();
  for (const mjcf::Joint& joint : body.joints) joints.push_back(joint_json(joint));
  for (const mjcf::Site& site : body.sites) sites.push_back(site_json(site));
  return {{"name", body.name}, {"parent", body.parent}, {"pos", body.pos},
          {"quat", body.quat}, {"mocap", body.mocap},   {"mass", body.mass},
          {"ipos", body.ipos}, {"iquat", body.iquat},   {"inertia", body.inertia},
          {"joints", joints},  {"sites", sites},        {"line", body.line}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || (argc == 3 && std::strcmp(argv[2], "--strict") != 0)) {
    std::fprintf(stderr, "usage: casadyn_mjcf_dump FILE [--strict]\n");
    return 2;
  }
  mjcf::ReadOptions options;
  options.strict = argc == 3;
  try {
    const mjcf::Model model = mjcf::read_file(argv[1], options);
    json bodies = json::array(), world_sites = json::array(), warnings = json::array();
    for (const mjcf::Body& body : model.bodies) bodies.push_back(body_json(body));
    for (const mjcf::Site& site : model.world_sites) world_sites.push_back(site_json(site));
    for (const auto& warning : model.warnings) warnings.push_back(warning.format("warning"));
    const json out = {{"name", model.name},   {"file", model.file},
                      {"files", model.files}, {"gravity", model.gravity},
                      {"bodies", bodies},     {"world_sites", world_sites},
                      {"warnings", warnings}, {"is_mjcf", mjcf::is_mjcf_file(argv[1])}};
    std::cout << out.dump(1) << "\n";
  } catch (const casadyn::urdf::ParseError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}

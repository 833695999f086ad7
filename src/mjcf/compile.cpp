// The compiler step on the bodies read: inertial frames from geoms, MuJoCo's bounds and
// checks, settotalmass. Follows MuJoCo's mjCBody::Compile and mjCModel's checks, so that
// every number is the one its mjModel holds.
#include <algorithm>
#include <cmath>
#include <map>

#include "../urdf/numbers.hpp"
#include "reader.hpp"

namespace casadyn::mjcf::detail {
namespace {

using urdf::detail::format_number;

class Compiler {
 public:
  Compiler(Model& model, std::vector<BodyState>& states, const std::vector<MeshAsset>& meshes,
           const CompilerOptions& options, const std::vector<std::string>& files)
      : model_(model), states_(states), meshes_(meshes), options_(options), files_(files) {}

  void run();

 private:
  [[noreturn]] void fail_at(const Node& n, const std::string& where,
                            const std::string& what) const {
    fail(files_[static_cast<std::size_t>(n.file)], n.line(), where, where + ": " + what);
  }
  [[noreturn]] void fail_body(std::size_t i, const std::string& what) const {
    fail_at(*states_[i].node, states_[i].where, what);
  }
  bool in_group_range(int group) const {
    return group >= options_.inertiagrouprange[0] && group <= options_.inertiagrouprange[1];
  }
  void check_planes(std::size_t i, const std::vector<int>& weld) const;
  const MeshProperties& mesh(int index);
  GeomMass mesh_geom(const PlacedGeom& g, GeomSpec& spec, Quat& quat);
  void inertial_frame(std::size_t i);
  void bound_inertia(std::size_t i);
  void check_joints(std::size_t i) const;
  bool has_mass(std::size_t i, const std::vector<std::vector<std::size_t>>& children) const;

  Model& model_;
  std::vector<BodyState>& states_;
  const std::vector<MeshAsset>& meshes_;
  const CompilerOptions& options_;
  const std::vector<std::string>& files_;
  std::map<int, MeshProperties> processed_;  // the meshes read so far, by index
};

// Planes only in bodies that do not move: no joint on the way to the world, unless a mocap
// body (moved by the user, not by the dynamics) is the first that could move.
void Compiler::check_planes(std::size_t i, const std::vector<int>& weld) const {
  if (weld[i] < 0 || model_.bodies[static_cast<std::size_t>(weld[i])].mocap) return;
  for (const PlacedGeom& g : states_[i].geoms) {
    if (g.spec.type == GeomType::plane) {
      fail_at(*g.node, g.where, "plane geoms are only allowed in static bodies");
    }
  }
}

// A mesh's properties, its file read and processed the first time a geom needs them.
const MeshProperties& Compiler::mesh(int index) {
  const auto found = processed_.find(index);
  if (found != processed_.end()) return found->second;
  const MeshAsset& asset = meshes_[static_cast<std::size_t>(index)];
  const Node& n = *asset.node;
  const std::string where = "mesh '" + asset.name + "'";
  if (asset.builtin) fail_at(n, where, "builtin meshes are not supported (their inertia)");
  if (asset.plugin) fail_at(n, where, "meshes made by a <plugin> (SDF) are not supported");
  TriangleMesh shape = asset.inline_mesh;
  if (!asset.path.empty()) {
    const char* type = n.attribute("content_type");
    if (type != nullptr && std::string(type) == "model/vnd.mujoco.msh") {
      fail_at(n, where, "MuJoCo's binary MSH meshes are not supported (STL and OBJ are)");
    }
    const std::string bytes =
        read_text(asset.path, files_[static_cast<std::size_t>(n.file)], n.line(), where);
    TriangleMesh file;
    try {
      file = parse_mesh_file(asset.path, bytes);
    } catch (const MeshError& e) {
      fail_at(n, where, "file '" + asset.path + "': " + e.what());
    }
    if (!file.faces.empty() && !shape.faces.empty()) {
      fail_at(n, where, "repeated face specification (in the file and the attribute 'face')");
    }
    if (file.faces.empty()) file.faces = std::move(shape.faces);
    shape = std::move(file);
  }
  MeshOptions o;
  o.inertia = asset.spec.inertia;
  o.scale = asset.spec.scale;
  o.refpos = asset.refpos;
  o.refquat = asset.refquat;
  o.maxhullvert = asset.spec.maxhullvert;
  o.needs_hull = asset.collides;
  try {
    return processed_.emplace(index, mesh_properties(std::move(shape), o)).first->second;
  } catch (const MeshError& e) {
    fail_at(n, where, (asset.path.empty() ? "" : "file '" + asset.path + "': ") + e.what());
  }
}

// A geom with a mesh: its frame moves to the mesh's centre of mass and principal axes; a
// primitive type is fitted to the mesh (to its inertia box, or with fitaabb its bounding box),
// centred there. Returns its mass and inertia; `spec` and `quat` are its placement and shape.
GeomMass Compiler::mesh_geom(const PlacedGeom& g, GeomSpec& spec, Quat& quat) {
  const MeshProperties& m = mesh(g.mesh);
  Vec3 center{0, 0, 0};
  const bool fitted = spec.type != GeomType::mesh && spec.type != GeomType::sdf;
  if (fitted) {
    Vec3 size = m.box;
    if (options_.fitaabb) {
      for (std::size_t k = 0; k < 3; ++k) {
        center[k] = (m.lower[k] + m.upper[k]) / 2;
        size[k] = m.upper[k] - center[k];
      }
    }
    auto& s = spec.size;
    switch (spec.type) {
      case GeomType::sphere:
        s[0] = options_.fitaabb ? std::max({size[0], size[1], size[2]})
                                : (size[0] + size[1] + size[2]) / 3;
        break;
      case GeomType::capsule:
      case GeomType::cylinder:
        if (options_.fitaabb) {
          // the smallest whose bounding box holds the mesh's (a capsule's caps included)
          s[0] = std::max(size[0], size[1]);
          s[1] = spec.type == GeomType::capsule ? size[2] - s[0] : size[2];
        } else {
          s[0] = (size[0] + size[1]) / 2;
          s[1] = spec.type == GeomType::capsule ? std::max(0.0, size[2] - s[0] / 2) : size[2];
        }
        break;
      default:  // ellipsoid, box
        s = size;
    }
    for (double& x : s) x *= spec.fitscale;
    const int sizes = spec.type == GeomType::sphere                                       ? 1
                      : spec.type == GeomType::capsule || spec.type == GeomType::cylinder ? 2
                                                                                          : 3;
    for (int k = 0; k < sizes; ++k) {
      if (s[static_cast<std::size_t>(k)] <= 0) {
        fail_at(*g.node, g.where,
                "size[" + std::to_string(k) + "] of the " + to_string(spec.type) +
                    " fitted to its mesh must be positive");
      }
    }
  }
  // the frame: pos + R (mesh pos + R_mesh center), quat * mesh quat
  Vec3 offset = rotate(m.frame.quat, center);
  for (std::size_t k = 0; k < 3; ++k) offset[k] += m.frame.pos[k];
  const Vec3 shift = rotate(quat, offset);
  for (std::size_t k = 0; k < 3; ++k) spec.pos[k] += shift[k];
  quat = multiply(quat, m.frame.quat);
  if (!fitted) return mesh_geom_mass(spec, m);
  GeomMass result;
  geom_mass(spec, result);
  return result;
}

// The body's inertial frame: from its <inertial>, or from its geoms (inertiafromgeom).
void Compiler::inertial_frame(std::size_t i) {
  Body& body = model_.bodies[i];
  const BodyState& state = states_[i];
  const Auto from_geoms_option = options_.inertiafromgeom;
  const bool from_geoms = from_geoms_option == Auto::on ||
                          (from_geoms_option == Auto::automatic && !state.explicit_inertial);
  struct Part {
    double mass;
    Vec3 pos;
    Quat quat;
    Vec3 inertia;
  };
  std::vector<Part> parts;
  for (const PlacedGeom& g : state.geoms) {
    // MuJoCo computes (and checks) a geom's mass wherever it may count, even when
    // inertiafromgeom="false" then ignores it.
    const bool computed =
        (!state.explicit_inertial || from_geoms_option == Auto::on) && in_group_range(g.spec.group);
    // a mesh is read only where its mass counts
    if (!computed || (g.mesh >= 0 && !from_geoms)) continue;
    GeomSpec spec = g.spec;
    Quat quat = g.quat;
    GeomMass m;
    if (g.mesh >= 0) {
      m = mesh_geom(g, spec, quat);
    } else if (!geom_mass(spec, m)) {
      fail_at(*g.node, g.where, std::string(to_string(spec.type)) + " geom without a mesh");
    }
    if (m.mass < 0 || m.inertia[0] < 0 || m.inertia[1] < 0 || m.inertia[2] < 0 || m.density < 0) {
      fail_at(*g.node, g.where, "mass, inertia or density are negative");
    }
    if (m.mass > kEps) parts.push_back({m.mass, spec.pos, quat, m.inertia});
  }
  bool defined = state.explicit_inertial;
  if (from_geoms && parts.size() == 1) {
    body.mass = parts[0].mass;
    body.ipos = parts[0].pos;
    body.iquat = parts[0].quat;
    body.inertia = parts[0].inertia;
    defined = true;
  } else if (from_geoms && parts.size() > 1) {
    double mass = 0;
    Vec3 com{0, 0, 0};
    for (const Part& p : parts) {
      mass += p.mass;
      for (int k = 0; k < 3; ++k) com[k] += p.mass * p.pos[k];
    }
    if (mass < kEps) fail_body(i, "body mass is too small to compute its centre of mass");
    for (double& x : com) x /= mass;
    // I = sum over geoms of R I_geom R^T + m (|d|^2 1 - d d^T), d from the COM (parallel axes)
    Sym3 total{};
    for (const Part& p : parts) {
      const Sym3 own = tensor(p.inertia, p.quat);
      const Vec3 d{p.pos[0] - com[0], p.pos[1] - com[1], p.pos[2] - com[2]};
      const Sym3 shift{p.mass * (d[1] * d[1] + d[2] * d[2]),
                       p.mass * (d[0] * d[0] + d[2] * d[2]),
                       p.mass * (d[0] * d[0] + d[1] * d[1]),
                       -p.mass * d[0] * d[1],
                       -p.mass * d[0] * d[2],
                       -p.mass * d[1] * d[2]};
      for (int k = 0; k < 6; ++k) total[k] += own[k] + shift[k];
    }
    if (!principal_axes(total, body.inertia, body.iquat)) {
      fail_body(i, "the inertia of its geoms must have positive eigenvalues");
    }
    body.mass = mass;
    body.ipos = com;
    defined = true;
  }
  // Nothing gives an inertial frame: MuJoCo copies the body's own pose (before frames).
  if (!defined) {
    body.mass = 0;
    body.inertia = {0, 0, 0};
    body.ipos = state.local.pos;
    body.iquat = state.local.quat;
  }
}

void Compiler::bound_inertia(std::size_t i) {
  Body& body = model_.bodies[i];
  body.mass = std::max(body.mass, options_.boundmass);
  for (double& x : body.inertia) x = std::max(x, options_.boundinertia);
  const Vec3& m = body.inertia;
  if (body.mass < 0 || m[0] < 0 || m[1] < 0 || m[2] < 0) {
    fail_body(i, "mass and inertia cannot be negative");
  }
  if (m[0] + m[1] < m[2] || m[0] + m[2] < m[1] || m[1] + m[2] < m[0]) {
    if (!options_.balanceinertia) {
      fail_body(i, "inertia must satisfy A + B >= C (principal moments " + format_number(m[0], 6) +
                       ", " + format_number(m[1], 6) + ", " + format_number(m[2], 6) +
                       "); the compiler's balanceinertia fixes it");
    }
    const double mean = (m[0] + m[1] + m[2]) / 3;
    body.inertia = {mean, mean, mean};
  }
}

void Compiler::check_joints(std::size_t i) const {
  const Body& body = model_.bodies[i];
  const BodyState& state = states_[i];
  int dofs = 0, free = 0;
  bool ball = false;
  for (std::size_t k = 0; k < body.joints.size(); ++k) {
    const JointType type = body.joints[k].type;
    dofs += type == JointType::free ? 6 : type == JointType::ball ? 3 : 1;
    if (ball && (type == JointType::ball || type == JointType::hinge)) {
      fail_at(*state.joints[k], state.where, "a ball joint followed by a rotation");
    }
    ball = ball || type == JointType::ball;
    if (type == JointType::free) {
      ++free;
      if (body.parent >= 0) {
        fail_at(*state.joints[k], state.where,
                "a free joint can only be used on top level (in a child of the world)");
      }
    }
  }
  if (free > 0 && body.joints.size() > 1) {
    fail_body(i, "a free joint can only appear by itself");
  }
  if (dofs > 6) fail_body(i, "more than 6 dofs (" + std::to_string(dofs) + ")");
  if (body.mocap && (dofs > 0 || body.parent >= 0)) {
    fail_body(i, "a mocap body must be a child of the world, without joints");
  }
}

// MuJoCo's test for a moving body: its own mass and inertia, or those of a static body welded
// to it.
bool Compiler::has_mass(std::size_t i,
                        const std::vector<std::vector<std::size_t>>& children) const {
  const Body& body = model_.bodies[i];
  if (body.mass >= kMinVal && body.inertia[0] >= kMinVal && body.inertia[1] >= kMinVal &&
      body.inertia[2] >= kMinVal) {
    return true;
  }
  for (std::size_t c : children[i]) {
    if (model_.bodies[c].joints.empty() && has_mass(c, children)) return true;
  }
  return false;
}

void Compiler::run() {
  const std::size_t n = model_.bodies.size();
  std::vector<int> weld(n, -1);  // the body moving with each, -1 the world
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Body& body = model_.bodies[i];
    const bool moves = !body.joints.empty() || body.mocap;
    weld[i] = moves             ? static_cast<int>(i)
              : body.parent < 0 ? -1
                                : weld[static_cast<std::size_t>(body.parent)];
    if (body.parent >= 0) children[static_cast<std::size_t>(body.parent)].push_back(i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    check_planes(i, weld);
    inertial_frame(i);
    bound_inertia(i);
    check_joints(i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!model_.bodies[i].joints.empty() && !has_mass(i, children)) {
      fail_body(i,
                "mass and inertia of moving bodies must be larger than mjMINVAL (1e-15): "
                "give it an <inertial> or geoms with mass");
    }
  }
  if (options_.settotalmass > 0) {
    double total = 0;
    for (const Body& body : model_.bodies) total += body.mass;
    const double scale = std::max(kMinVal, options_.settotalmass / std::max(kMinVal, total));
    for (Body& body : model_.bodies) {
      body.mass *= scale;
      for (double& x : body.inertia) x *= scale;
    }
  }
}

}  // namespace

void compile_bodies(Model& model, std::vector<BodyState>& states,
                    const std::vector<MeshAsset>& meshes, const CompilerOptions& compiler,
                    const std::vector<std::string>& files) {
  Compiler(model, states, meshes, compiler, files).run();
}

}  // namespace casadyn::mjcf::detail

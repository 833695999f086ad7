// Internal pieces of the MJCF reader, shared between its source files: the element specs as
// the defaults classes hold them, and the per-body state the compiler step needs.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "casadyn/mjcf/mjcf.hpp"
#include "document.hpp"
#include "mesh.hpp"
#include "rotation.hpp"

namespace casadyn::mjcf::detail {

enum class Auto { off, on, automatic };  // MuJoCo's false / true / auto

enum class GeomType { plane, hfield, sphere, capsule, ellipsoid, cylinder, box, mesh, sdf };
const char* to_string(GeomType type);

// <compiler>, as far as it changes the numbers.
struct CompilerOptions {
  bool degree = true;
  std::string eulerseq = "xyz";
  Auto inertiafromgeom = Auto::automatic;
  int inertiagrouprange[2] = {0, 5};
  double boundmass = 0, boundinertia = 0;
  bool balanceinertia = false;
  double settotalmass = -1;
  bool autolimits = true;
  bool fitaabb = false;  // primitives fitted to meshes: to the bounding box, not the inertia box
  bool strippath = false;
  std::string meshdir;
};

// What a <default> class holds for each kind, and an element starts from.
struct JointSpec {
  JointType type = JointType::hinge;
  Vec3 pos{0, 0, 0};
  Vec3 axis{0, 0, 1};
  double ref = 0, springref = 0, armature = 0, frictionloss = 0, springyield = 0;
  std::array<double, 3> stiffness{}, damping{};  // polynomials: the linear term first
  Auto limited = Auto::automatic, actuatorfrclimited = Auto::automatic;
  std::array<double, 2> range{}, actuatorfrcrange{}, springdamper{};
};

struct GeomSpec {
  GeomType type = GeomType::sphere;
  std::array<double, 3> size{};
  double mass = std::numeric_limits<double>::quiet_NaN();  // NaN: not given
  double density = 1000;
  bool shellinertia = false;
  int group = 0;
  Vec3 pos{0, 0, 0};
  Orientation orientation;
  bool has_fromto = false;
  std::array<double, 6> fromto{};
  std::string mesh, hfield;
  double fitscale = 1;
  int contype = 1, conaffinity = 1;
  bool fluid = false;  // fluidshape="ellipsoid"
};

struct SiteSpec {
  GeomType type = GeomType::sphere;
  std::array<double, 3> size{0.005, 0.005, 0.005};
  Vec3 pos{0, 0, 0};
  Orientation orientation;
  bool has_fromto = false;
  std::array<double, 6> fromto{};
};

// What a <default> class holds for <mesh> (the other mesh attributes are the asset's own).
struct MeshSpec {
  Vec3 scale{1, 1, 1};
  int maxhullvert = -1;  // -1: the whole convex hull
  MeshInertia inertia = MeshInertia::legacy;
};

struct Defaults {
  JointSpec joint;
  GeomSpec geom;
  SiteSpec site;
  MeshSpec mesh;
};

// A <mesh> asset as read; its file is read, and its properties computed, only where a geom's
// mass needs them.
struct MeshAsset {
  std::string name;
  const Node* node = nullptr;
  MeshSpec spec;
  std::string path;  // the file, resolved as MuJoCo does ("" for a mesh given by its vertices)
  Vec3 refpos{0, 0, 0};
  Quat refquat{1, 0, 0, 0};  // as given, normalised where used
  TriangleMesh inline_mesh;  // the vertex and face attributes
  bool builtin = false;      // builtin="..." (a procedural mesh)
  bool plugin = false;       // a <plugin> child (an SDF)
  bool collides = false;     // a mesh geom that collides uses it: MuJoCo computes its hull
};

// A geom after placement (pos, quat and size in its body's frame), before its mass.
struct PlacedGeom {
  GeomSpec spec;
  Quat quat{1, 0, 0, 0};
  int mesh = -1;  // index in the meshes read, -1 for none
  const Node* node = nullptr;
  std::string where;  // names it in messages
};

// What the compiler step needs of a body beyond Body.
struct BodyState {
  const Node* node = nullptr;
  std::string where;  // "body 'thigh'" or "<body>"
  Pose local;         // pos and quat before the enclosing frames
  bool explicit_inertial = false;
  std::vector<PlacedGeom> geoms;
  std::vector<const Node*> joints;  // the elements of Body::joints
};

// Mass and inertia about the COM of one geom from its shape, size and mass or density, as
// MuJoCo's compiler computes them; `mass` is set to 0 where the geom has no volume. Returns
// false for the shapes without a closed form (mesh, sdf): mesh_geom_mass takes those.
struct GeomMass {
  double mass = 0;
  Vec3 inertia{0, 0, 0};
  double density = 0;  // the one used (mass / volume where the mass is given)
};
bool geom_mass(const GeomSpec& geom, GeomMass& result);
// The same for a mesh or sdf geom, from its mesh's volume (area for inertia="shell") and
// inertia box.
GeomMass mesh_geom_mass(const GeomSpec& geom, const MeshProperties& mesh);

// Reads the document into bodies, joints and sites placed in their bodies' frames, with the
// state the compiler step needs and the mesh assets.
Model read_document(const Document& document, CompilerOptions& compiler,
                    std::vector<BodyState>& states, std::vector<MeshAsset>& meshes);

// The compiler step: each body's inertial frame from its geoms (reading the meshes they need),
// the bounds, MuJoCo's checks on bodies and joints, settotalmass.
void compile_bodies(Model& model, std::vector<BodyState>& states,
                    const std::vector<MeshAsset>& meshes, const CompilerOptions& compiler,
                    const std::vector<std::string>& files);

}  // namespace casadyn::mjcf::detail

// Meshes for the MJCF compiler (internal header): STL and OBJ files, the convex hull, and the
// volume, centre of mass and principal axes of a mesh as MuJoCo 4.0.0's compiler computes
// them (mjCMesh::Process), from which a mesh geom takes its mass, inertia and frame.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rotation.hpp"

namespace casadyn::mjcf::detail {

// What is wrong with a mesh, its file or its shape; the compiler reports it at the <mesh>.
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// <mesh inertia>, in the order of MuJoCo's keywords.
enum class MeshInertia { convex, legacy, exact, shell };

// Vertices (x, y, z each, in single precision as MuJoCo keeps them) and triangles (three
// vertex indices each, counter-clockwise seen from outside), as a file or the <mesh>'s vertex
// and face attributes give them; no faces: the convex hull's.
struct TriangleMesh {
  std::vector<float> vertices;
  std::vector<int> faces;
};

// Reads the mesh file `name` from its contents, by its extension as MuJoCo chooses its
// decoder: .stl or .STL binary STL, .obj or .OBJ Wavefront OBJ (the faces of its first object).
TriangleMesh parse_mesh_file(const std::string& name, const std::string& bytes);

// The convex hull of `points` (x, y, z each) by qhull with MuJoCo's options: triangles of
// point indices, outward; `maxhullvert` > 3 stops it at that many vertices (-1: all).
std::vector<int> convex_hull(const std::vector<double>& points, int maxhullvert);

struct MeshOptions {
  MeshInertia inertia = MeshInertia::legacy;
  Vec3 scale{1, 1, 1}, refpos{0, 0, 0};
  Quat refquat{1, 0, 0, 0};
  int maxhullvert = -1;
  bool needs_hull = false;  // MuJoCo computes the hull (a colliding geom uses the mesh)
};

// What a geom takes from its mesh.
struct MeshProperties {
  double volume = 0;  // the area for inertia="shell"
  // half-sizes of the box of uniform density with the same principal moments, along the axes
  Vec3 box{0, 0, 0};
  // the centre of mass and principal axes in the mesh's own frame (after refpos, refquat and
  // scale): a mesh geom's frame moves there
  Pose frame;
  Vec3 lower{0, 0, 0}, upper{0, 0, 0};  // the vertices' bounding box in that frame
};

// MuJoCo's checks and computations on a mesh (mjCMesh::Process); throws MeshError with
// MuJoCo's reason ("mesh volume is too small ...").
MeshProperties mesh_properties(TriangleMesh mesh, const MeshOptions& options);

}  // namespace casadyn::mjcf::detail

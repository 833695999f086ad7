// Mesh files as MuJoCo 4.0.0 decodes them: binary STL (its stl_decoder) and Wavefront OBJ (its
// obj_decoder, on tinyobjloader as here).
#define TINYOBJLOADER_IMPLEMENTATION  // tinyobjloader is header-only: compiled here, once
#include <tiny_obj_loader.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "mesh.hpp"

namespace casadyn::mjcf::detail {
namespace {

bool ends_with(const std::string& text, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return text.size() >= n && text.compare(text.size() - n, n, suffix) == 0;
}

// A vertex by the bits of its three floats: MuJoCo merges an STL's repeated corners by these.
struct VertexBits {
  std::uint32_t x, y, z;
  bool operator==(const VertexBits& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct HashBits {
  std::size_t operator()(const VertexBits& v) const {
    return (static_cast<std::size_t>(v.x) * 73856093u) ^
           (static_cast<std::size_t>(v.y) * 19349663u) ^
           (static_cast<std::size_t>(v.z) * 83492791u);
  }
};

// Binary STL: an 80-byte header, a 32-bit triangle count, then 50 bytes a triangle (a normal,
// three corners, two attribute bytes), little-endian. Read here rather than by a library: the
// format is this short, MuJoCo reads it with its own code too, and neither Debian nor PyPI has
// a maintained small STL reader to link statically. MuJoCo reads no ASCII STL, nor does this.
TriangleMesh parse_stl(const std::string& bytes) {
  const bool ascii = bytes.compare(0, 5, "solid") == 0;
  const std::string hint =
      ascii ? " (it looks like ASCII STL, which MuJoCo does not read: convert it to binary STL)"
            : "";
  if (bytes.empty()) throw MeshError("the STL file is empty");
  if (bytes.size() < 84) throw MeshError("invalid header in STL file (under 84 bytes)" + hint);
  std::int32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof count);
  // MuJoCo's bounds
  if (count < 1 || count > 200000) {
    throw MeshError("number of faces should be between 1 and 200000 in STL file, got " +
                    std::to_string(count) + hint);
  }
  const std::size_t expected = 84 + 50 * static_cast<std::size_t>(count);
  if (bytes.size() != expected) {
    throw MeshError("STL file has wrong size: " + std::to_string(count) + " triangles take " +
                    std::to_string(expected) + " bytes, the file has " +
                    std::to_string(bytes.size()) + hint);
  }
  TriangleMesh mesh;
  mesh.faces.reserve(3 * static_cast<std::size_t>(count));
  std::unordered_map<VertexBits, int, HashBits> index;
  const char* triangle = bytes.data() + 84;
  for (std::int32_t i = 0; i < count; ++i, triangle += 50) {
    for (int corner = 0; corner < 3; ++corner) {
      float v[3];
      std::memcpy(v, triangle + 12 * (corner + 1), sizeof v);
      const float bound = 1073741824.0f;  // 2^30
      if (std::fabs(v[0]) > bound || std::fabs(v[1]) > bound || std::fabs(v[2]) > bound) {
        throw MeshError("vertex in STL file exceeds maximum bounds (2^30)");
      }
      VertexBits bits{};
      std::memcpy(&bits, v, sizeof v);
      const int next = static_cast<int>(mesh.vertices.size() / 3);
      const auto [it, added] = index.emplace(bits, next);
      if (added) mesh.vertices.insert(mesh.vertices.end(), v, v + 3);
      mesh.faces.push_back(it->second);
    }
  }
  return mesh;
}

// OBJ: every vertex, and the faces of the first object, polygons split into triangles by
// tinyobjloader (a quad along its shorter diagonal); line elements as triangles without area.
TriangleMesh parse_obj(const std::string& bytes) {
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(bytes, std::string()) || !reader.Valid()) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    throw MeshError("could not parse OBJ file" + (why.empty() ? "" : ": " + why));
  }
  TriangleMesh mesh;
  mesh.vertices = reader.GetAttrib().vertices;
  if (reader.GetShapes().empty()) return mesh;
  const tinyobj::shape_t& shape = reader.GetShapes().front();
  if (!shape.mesh.indices.empty()) {
    std::size_t first = 0;
    for (const unsigned char corners : shape.mesh.num_face_vertices) {
      if (corners < 3 || corners > 4) {
        throw MeshError("only tri or quad meshes are supported in OBJ files");
      }
      const auto vertex = [&](std::size_t k) { return shape.mesh.indices[first + k].vertex_index; };
      mesh.faces.insert(mesh.faces.end(), {vertex(0), vertex(1), vertex(2)});
      if (corners == 4) mesh.faces.insert(mesh.faces.end(), {vertex(0), vertex(2), vertex(3)});
      first += corners;
    }
  } else {
    const tinyobj::lines_t& lines = shape.lines;
    std::size_t first = 0;
    for (const int count : lines.num_line_vertices) {
      for (int k = 0; k + 1 < count; ++k) {
        const int a = lines.indices[first + static_cast<std::size_t>(k)].vertex_index;
        const int b = lines.indices[first + static_cast<std::size_t>(k) + 1].vertex_index;
        mesh.faces.insert(mesh.faces.end(), {a, b, b});
      }
      first += static_cast<std::size_t>(count);
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh parse_mesh_file(const std::string& name, const std::string& bytes) {
  if (ends_with(name, ".stl") || ends_with(name, ".STL")) return parse_stl(bytes);
  if (ends_with(name, ".obj") || ends_with(name, ".OBJ")) return parse_obj(bytes);
  if (ends_with(name, ".msh") || ends_with(name, ".MSH")) {
    throw MeshError("MuJoCo's binary MSH meshes are not supported (STL and OBJ are)");
  }
  throw MeshError(
      "no decoder found for mesh file (MuJoCo decodes the extensions .stl, .STL, .obj, .OBJ)");
}

}  // namespace casadyn::mjcf::detail

// A mesh's volume, centre of mass and principal axes as MuJoCo 4.0.0's compiler computes them
// (mjCMesh::Process), step by step in its order, so that a mesh geom's mass, inertia and frame
// are the numbers of its mjModel:
//   inertia="exact"   the solid the triangles enclose (they must be oriented consistently);
//   inertia="legacy"  the same with every tetrahedron counted positive (MuJoCo's default);
//   inertia="convex"  the solid of the convex hull;
//   inertia="shell"   the surface, mass spread over its area.
// The volume sums the tetrahedra from each triangle to a common apex (the area-weighted centroid
// of the triangles, then the centre of mass), the second moments the closed form for each such
// tetrahedron (for the shell, each triangle).
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "mesh.hpp"

namespace casadyn::mjcf::detail {
namespace {

// Area of the triangle (a, b, c); its centroid and unit normal where asked. Below mjMINVAL
// the area is 0 and the normal is left as the unnormalised cross product.
double triangle(const double* a, const double* b, const double* c, Vec3* normal = nullptr,
                Vec3* center = nullptr) {
  if (center != nullptr) {
    *center = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
  }
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 n{ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
               ab[0] * ac[1] - ab[1] * ac[0]};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (normal != nullptr) *normal = n;
  if (length < kMinVal) return 0;
  if (normal != nullptr) {
    for (double& x : *normal) x /= length;
  }
  return 0.5 * length;
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The vertices and faces as given: counts, finite coordinates, indices in range.
void check_input(const TriangleMesh& mesh) {
  if (mesh.vertices.size() % 3 != 0) throw MeshError("vertex data must be a multiple of 3");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!std::isfinite(mesh.vertices[i])) {
      throw MeshError("vertex " + std::to_string(i / 3) + " has a coordinate that is not finite");
    }
  }
  const int count = static_cast<int>(mesh.vertices.size() / 3);
  if (count < 4) throw MeshError("at least 4 vertices required (" + std::to_string(count) + ")");
  if (mesh.faces.size() % 3 != 0) throw MeshError("face data must be a multiple of 3");
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    if (mesh.faces[i] < 0 || mesh.faces[i] >= count) {
      throw MeshError("in face " + std::to_string(i / 3) + ", vertex index " +
                      std::to_string(mesh.faces[i]) + " does not exist");
    }
  }
}

// inertia="exact": no directed edge twice, among the triangles of area above sqrt(mjMINVAL)
// (two faces that run the same way along an edge are oriented inconsistently).
void check_orientation(const std::vector<double>& v, const std::vector<int>& faces) {
  std::vector<std::pair<int, int>> edges;
  for (std::size_t i = 0; i + 2 < faces.size(); i += 3) {
    const int a = faces[i], b = faces[i + 1], c = faces[i + 2];
    if (triangle(&v[3 * a], &v[3 * b], &v[3 * c]) > std::sqrt(kMinVal)) {
      edges.insert(edges.end(), {{a, b}, {b, c}, {c, a}});
    }
  }
  std::stable_sort(edges.begin(), edges.end());
  const auto twice = std::adjacent_find(edges.begin(), edges.end());
  if (twice != edges.end()) {
    throw MeshError(
        "faces have inconsistent orientation: check the faces containing the "
        "vertices " +
        std::to_string(twice->first + 1) + " and " + std::to_string(twice->second + 1) +
        " (numbered from 1)");
  }
}

// refpos, then refquat (the vertices expressed in its frame), then scale.
void transform(std::vector<double>& v, const MeshOptions& o) {
  const std::size_t n = v.size() / 3;
  if (o.refpos[0] != 0 || o.refpos[1] != 0 || o.refpos[2] != 0) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < 3; ++k) v[3 * i + k] -= o.refpos[k];
    }
  }
  if (o.refquat[0] != 1 || o.refquat[1] != 0 || o.refquat[2] != 0 || o.refquat[3] != 0) {
    Quat q = o.refquat;
    normalize(q.data(), 4);
    const Mat3 r = to_matrix(q);
    for (std::size_t i = 0; i < n; ++i) {
      double* p = &v[3 * i];
      // p = R^T p
      const double x = r[0] * p[0] + r[3] * p[1] + r[6] * p[2];
      const double y = r[1] * p[0] + r[4] * p[1] + r[7] * p[2];
      const double z = r[2] * p[0] + r[5] * p[1] + r[8] * p[2];
      p[0] = x, p[1] = y, p[2] = z;
    }
  }
  if (o.scale[0] != 1 || o.scale[1] != 1 || o.scale[2] != 1) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < 3; ++k) v[3 * i + k] *= o.scale[k];
    }
  }
}

// Volume (area for the shell) and centre of mass, from the pyramids on the triangles with their
// apex at `apex`: each pyramid's centroid is 3/4 of the way from the apex to its base's.
double volume_and_com(const std::vector<double>& v, const std::vector<int>& faces, const Vec3& apex,
                      MeshInertia inertia, Vec3& com) {
  double total = 0;
  com = {0, 0, 0};
  for (std::size_t i = 0; i + 2 < faces.size(); i += 3) {
    Vec3 normal, center;
    const double area =
        triangle(&v[3 * faces[i]], &v[3 * faces[i + 1]], &v[3 * faces[i + 2]], &normal, &center);
    double weight = area;
    if (inertia != MeshInertia::shell) {
      const Vec3 d{center[0] - apex[0], center[1] - apex[1], center[2] - apex[2]};
      weight = dot(d, normal) * area / 3;
      if (inertia == MeshInertia::legacy) weight = std::abs(weight);
    }
    total += weight;
    for (std::size_t k = 0; k < 3; ++k) com[k] += weight * (center[k] * 3.0 / 4.0 + apex[k] / 4.0);
  }
  if (total >= kMinVal) {
    for (double& x : com) x /= total;
  }
  return total;
}

// The inertia about `com` per unit density (per unit area for the shell), and the volume (area)
// summed again on the vertices moved to it.
double unit_inertia(const std::vector<double>& v, const std::vector<int>& faces, const Vec3& com,
                    MeshInertia inertia, Sym3& result) {
  std::vector<double> c(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) c[i] = v[i] - com[i % 3];
  // products of inertia: xx, yy, zz, xy, xz, yz
  static const int kAxes[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  const bool shell = inertia == MeshInertia::shell;
  double p[6] = {0, 0, 0, 0, 0, 0}, total = 0;
  for (std::size_t i = 0; i + 2 < faces.size(); i += 3) {
    const double* d = &c[3 * faces[i]];
    const double* e = &c[3 * faces[i + 1]];
    const double* f = &c[3 * faces[i + 2]];
    Vec3 normal, center;
    const double area = triangle(d, e, f, &normal, &center);
    double weight = shell ? area : dot(center, normal) * area / 3;
    if (inertia == MeshInertia::legacy) weight = std::abs(weight);
    total += weight;
    // the second moment of a tetrahedron (origin, d, e, f) is V/20 (sum of the corners'
    // products counted twice plus the cross products), a triangle's A/12 likewise
    const double divisor = shell ? 12 : 20;
    for (int j = 0; j < 6; ++j) {
      const int a = kAxes[j][0], b = kAxes[j][1];
      p[j] += weight / divisor *
              (2 * (d[a] * d[b] + e[a] * e[b] + f[a] * f[b]) + d[a] * e[b] + d[b] * e[a] +
               d[a] * f[b] + d[b] * f[a] + e[a] * f[b] + e[b] * f[a]);
    }
  }
  // moments of inertia from the products: I_xx = P_yy + P_zz, I_xy = -P_xy, ...
  result = {p[1] + p[2], p[0] + p[2], p[0] + p[1], -p[3], -p[4], -p[5]};
  return total;
}

}  // namespace

MeshProperties mesh_properties(TriangleMesh mesh, const MeshOptions& o) {
  check_input(mesh);
  std::vector<double> v(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<int>& faces = mesh.faces;
  if (o.inertia == MeshInertia::exact) check_orientation(v, faces);
  // the hull of the points as given (before refpos, refquat and scale), as MuJoCo computes it
  std::vector<int> hull;
  if (o.needs_hull || o.inertia == MeshInertia::convex || faces.empty()) {
    hull = convex_hull(v, o.maxhullvert);
  }
  if (faces.empty()) faces = hull;
  // a mirroring scale turns the triangles inside out: MuJoCo turns them back
  if (o.scale[0] * o.scale[1] * o.scale[2] < 0) {
    for (std::vector<int>* list : {&faces, &hull}) {
      for (std::size_t i = 0; i + 2 < list->size(); i += 3)
        std::swap((*list)[i + 1], (*list)[i + 2]);
    }
  }
  transform(v, o);
  for (const double x : v) {
    if (!std::isfinite(x)) throw MeshError("vertices not finite after refpos, refquat and scale");
  }

  // the apex of the pyramids: the area-weighted centroid of the triangles
  Vec3 apex{0, 0, 0};
  double area = 0;
  for (std::size_t i = 0; i + 2 < faces.size(); i += 3) {
    Vec3 center;
    const double a =
        triangle(&v[3 * faces[i]], &v[3 * faces[i + 1]], &v[3 * faces[i + 2]], nullptr, &center);
    for (std::size_t k = 0; k < 3; ++k) apex[k] += a * center[k];
    area += a;
  }
  if (area < kMinVal) throw MeshError("mesh surface area is too small");
  for (double& x : apex) x /= area;

  const std::vector<int>& solid = o.inertia == MeshInertia::convex ? hull : faces;
  Vec3 com;
  const double first = volume_and_com(v, solid, apex, o.inertia, com);
  if (o.inertia == MeshInertia::shell) {
    if (first < kMinVal) throw MeshError("mesh surface area is too small");
  } else if (first < kMinVal) {
    if (first < 0) throw MeshError("mesh volume is negative (misoriented triangles)");
    throw MeshError("mesh volume is too small (inertia=\"shell\" takes its surface instead)");
  }
  Sym3 inertia;
  const double volume = unit_inertia(v, solid, com, o.inertia, inertia);

  Vec3 moments;
  Quat axes;
  mesh_principal_axes(inertia, moments, axes);
  if (moments[2] <= 0) throw MeshError("eigenvalue of mesh inertia must be positive");
  // MuJoCo's tolerance on the triangle inequality
  const double rtol = 1e-6, atol = 1e-9;
  const Vec3& e = moments;
  if (e[0] + e[1] < e[2] * (1 - rtol) - atol || e[0] + e[2] < e[1] * (1 - rtol) - atol ||
      e[1] + e[2] < e[0] * (1 - rtol) - atol) {
    throw MeshError("eigenvalues of mesh inertia violate A + B >= C");
  }

  MeshProperties result;
  result.volume = volume;
  // the box of the same moments: I_x = V (b_y^2 + b_z^2) / 3 with half-sizes b
  result.box = {0.5 * std::sqrt(6 * (e[1] + e[2] - e[0]) / volume),
                0.5 * std::sqrt(6 * (e[0] + e[2] - e[1]) / volume),
                0.5 * std::sqrt(6 * (e[0] + e[1] - e[2]) / volume)};
  result.frame = {com, axes};
  // the bounding box of the vertices in the frame (com, axes): R^T (p - com)
  const Mat3 r = to_matrix(axes);
  result.lower = {1e10, 1e10, 1e10};
  result.upper = {-1e10, -1e10, -1e10};
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    const double p[3] = {v[i] - com[0], v[i + 1] - com[1], v[i + 2] - com[2]};
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = r[k] * p[0] + r[3 + k] * p[1] + r[6 + k] * p[2];
      result.lower[k] = std::min(result.lower[k], x);
      result.upper[k] = std::max(result.upper[k], x);
    }
  }
  return result;
}

}  // namespace casadyn::mjcf::detail

// The convex hull of a mesh by qhull, as MuJoCo's compiler builds it (mjCMesh::MakeGraph): its
// checks for degenerate point sets, then qhull with the options "Qt" (triangulated output) and,
// for maxhullvert, "Q9 TA<n - 4>".

// casadyn's copy of qhull (CMakeLists.txt) has these entry points, and no other symbol: the
// names its build gives them.
#define qh_zero casadyn_qh_zero
#define qh_init_A casadyn_qh_init_A
#define qh_initflags casadyn_qh_initflags
#define qh_init_B casadyn_qh_init_B
#define qh_qhull casadyn_qh_qhull
#define qh_triangulate casadyn_qh_triangulate
#define qh_pointid casadyn_qh_pointid
#define qh_freeqhull casadyn_qh_freeqhull
#define qh_memfreeshort casadyn_qh_memfreeshort
#include <libqhull_r/qhull_ra.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "mesh.hpp"

// That copy reads glibc's stdin and stderr under these names, which resolve inside whatever
// links it, the Python extension included.
extern "C" {
__attribute__((visibility("hidden"))) FILE* casadyn_qhull_stdin = stdin;
__attribute__((visibility("hidden"))) FILE* casadyn_qhull_stderr = stderr;
}

namespace casadyn::mjcf::detail {
namespace {

double distance(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// MuJoCo's checks before qhull: the points must span a volume.
void check_spans_volume(const std::vector<double>& points) {
  const double* p = points.data();
  const int n = static_cast<int>(points.size() / 3);
  // a second point apart from the first
  int second = -1;
  double first_length = 0;
  for (int i = 1; i < n; ++i) {
    first_length = distance(p + 3 * i, p);
    if (first_length > kMinVal) {
      second = i;
      break;
    }
  }
  if (second < 0) {
    throw MeshError(
        "mesh has colocated vertices, cannot compute convex hull (a small sphere would do)");
  }
  // a third point off the line through them
  const double edge1[3] = {p[3 * second] - p[0], p[3 * second + 1] - p[1],
                           p[3 * second + 2] - p[2]};
  double normal[3] = {0, 0, 0};
  bool collinear = true;
  for (int i = 1; i < n && collinear; ++i) {
    if (i == second) continue;
    const double edge2[3] = {p[3 * i] - p[0], p[3 * i + 1] - p[1], p[3 * i + 2] - p[2]};
    const double length2 =
        std::sqrt(edge2[0] * edge2[0] + edge2[1] * edge2[1] + edge2[2] * edge2[2]);
    if (length2 < kMinVal) continue;
    normal[0] = edge1[1] * edge2[2] - edge1[2] * edge2[1];
    normal[1] = edge1[2] * edge2[0] - edge1[0] * edge2[2];
    normal[2] = edge1[0] * edge2[1] - edge1[1] * edge2[0];
    const double norm =
        std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (norm > kMinVal * first_length * length2) {
      for (double& x : normal) x /= norm;
      collinear = false;
    }
  }
  if (collinear) {
    throw MeshError(
        "mesh has collinear vertices, cannot compute convex hull (a thin capsule would do)");
  }
  // a fourth point off their plane
  const double offset = normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2];
  for (int i = 0; i < n; ++i) {
    const double d = normal[0] * p[3 * i] + normal[1] * p[3 * i + 1] + normal[2] * p[3 * i + 2];
    if (std::abs(d - offset) > kMinVal * first_length) return;
  }
  throw MeshError(
      "mesh has coplanar vertices, cannot compute convex hull (a plane or a thin box would do)");
}

// Runs qhull on `points`, its errors written to `errors`; returns qhull's exit code (0: the
// triangulated hull is in qh). qhull reports an error by a longjmp back into this frame, which
// therefore holds no object with a destructor.
int run_qhull(qhT* qh, double* points, int count, char* options, FILE* errors) {
  qh_zero(qh, errors);
  qh_init_A(qh, errors, errors, errors, 0, nullptr);
  const int code = setjmp(qh->errexit);
  if (code != 0) return code;
  qh->NOerrexit = False;
  qh_initflags(qh, options);
  qh_init_B(qh, points, count, 3, False);
  qh_qhull(qh);
  qh_triangulate(qh);
  qh->NOerrexit = True;
  return 0;
}

// The first line of what qhull wrote ("QH6154 qhull precision error: ...").
std::string first_line(const char* text, std::size_t size) {
  std::string line(text == nullptr ? "" : text, text == nullptr ? 0 : size);
  const std::size_t end = line.find('\n');
  if (end != std::string::npos) line.resize(end);
  return line;
}

}  // namespace

std::vector<int> convex_hull(const std::vector<double>& points, int maxhullvert) {
  check_spans_volume(points);
  std::string options = "qhull Qt";
  // Q9: the furthest of all outside points next; TA: stop after that many added to the simplex
  if (maxhullvert > -1) options += " Q9 TA" + std::to_string(maxhullvert - 4);
  std::vector<double> copy = points;  // qhull keeps a pointer to its input until freed
  char* message = nullptr;
  std::size_t message_size = 0;
  FILE* errors = open_memstream(&message, &message_size);
  if (errors == nullptr) throw MeshError("cannot compute the convex hull (out of memory)");
  qhT state;
  qhT* qh = &state;
  const int code =
      run_qhull(qh, copy.data(), static_cast<int>(copy.size() / 3), options.data(), errors);
  std::vector<int> faces;
  bool triangles = true, known = true;
  if (code == 0) {
    facetT* facet = nullptr;
    vertexT* vertex = nullptr;
    vertexT** vertexp = nullptr;
    FORALLfacets {
      int ids[3] = {0, 0, 0}, corners = 0;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        known = known && id >= 0 && id < static_cast<int>(copy.size() / 3);
        if (corners < 3) ids[corners] = id;
        ++corners;
      }
      triangles = triangles && corners == 3;
      // qhull lists a facet's vertices in an order of its own: toporient says which way out
      if (facet->toporient) std::swap(ids[0], ids[1]);
      faces.insert(faces.end(), ids, ids + 3);
    }
  }
  int short_memory = 0, long_memory = 0;
  qh_freeqhull(qh, !qh_ALL);
  qh_memfreeshort(qh, &short_memory, &long_memory);
  std::fclose(errors);
  const std::string why = first_line(message, message_size);
  std::free(message);
  if (code != 0) throw MeshError("qhull error" + (why.empty() ? "" : ": " + why));
  if (!triangles || !known) throw MeshError("qhull returned a convex hull that is not a mesh");
  return faces;
}

}  // namespace casadyn::mjcf::detail

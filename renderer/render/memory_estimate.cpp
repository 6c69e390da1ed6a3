#include "renderer/render/memory_estimate.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/geometry.h"
#include "core/polygon.h"
#include "renderer/deform/coordinate_table.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {
namespace {

// Calibrated against built meshes (the zig-zag rings of tools/bench/bench_scale.cpp): the
// vertex grading adds about kGradingNodes · θ · δ / τ_px vertices at a cage vertex of angle θ
// (radians, the meshed side) bent δ px by the poses (the integral of the vertex size field,
// docs/math.md §4.2), and the a-posteriori check about kCheckFactor on top of the a-priori count.
constexpr double kGradingNodes = 1.0 / (8.0 * 1.7320508075688772);
constexpr double kCheckFactor = 3.5;
// Per mesh vertex: the CGAL triangulation while building (vertex, two faces, handles and the
// builder's arrays, ~200 B) and the finished RestMesh (position, cage location, two
// triangles and their flags, ~70 B).
constexpr std::uint64_t kBuildBytesPerVertex = 200;
constexpr std::uint64_t kMeshBytesPerVertex = 70;
// Per canvas pixel and frame in flight: the float RGBA canvas, the coverage and claim
// buffers and the converted copy written (measured peaks are 30–40 B/px).
constexpr std::uint64_t kFrameBytesPerPixel = 40;

}  // namespace

std::string MemoryEstimate::responsible_field(bool canvas_size_given) const {
  const std::uint64_t meshing = mesh + table;
  if (frames >= source && frames >= meshing) return canvas_size_given ? "canvas.size" : "image";
  if (source >= meshing) return "image";
  return spacing_share >= 0.5 ? "coordinates.mesh.spacing" : "cage";
}

std::size_t criterion_values(const RenderSettings& settings, const std::vector<Pose>& poses) {
  if (settings.method == CoordinateMethod::harmonic) return 0;
  return poses.empty() ? settings.rest_cage.size() : 2 * poses.size();
}

std::uint64_t bytes_per_mesh_vertex(CoordinateMethod method, std::size_t cage_size,
                                    std::size_t criterion_values, const PoseBasis* basis) {
  return kMeshBytesPerVertex + coordinate_table_bytes(method, 1, cage_size, basis) +
         kBuildBytesPerVertex + 8 * criterion_values;
}

MemoryEstimate estimate_memory(const RenderSettings& settings, const std::vector<Pose>& poses,
                               int threads, const PoseBasis* basis) {
  MemoryEstimate e;
  const double w = settings.source.width, h = settings.source.height;
  e.source = std::uint64_t(w * h * 16.0 * (settings.filter == Filter::ewa ? 4.0 / 3.0 : 1.0));
  const double canvas = double(settings.canvas_width) * double(settings.canvas_height);
  const double passes = double(settings.passes.size());
  e.frames = std::uint64_t(double(std::max(threads, 1)) * canvas *
                           double(kFrameBytesPerPixel + 16 * std::max(0.0, passes - 1.0)));
  if (settings.mapping != Mapping::forward) return e;

  const std::vector<Vec2>& cage = settings.rest_cage;
  const std::size_t n = cage.size();
  const bool exterior = settings.exterior == Exterior::deform || settings.green_partial();
  const Box2 box = bounding_box(cage, Box2{{0.0, 0.0}, {w, h}});
  const double area =
      exterior ? (box.hi.x - box.lo.x) * (box.hi.y - box.lo.y) : std::abs(signed_area(cage));
  const double spacing = settings.mesh.spacing;
  // An equilateral lattice of edge h has 2/(√3·h²) vertices per unit area.
  const double lattice = area * 2.0 / (std::sqrt(3.0) * spacing * spacing);
  double perimeter = 0.0;
  for (std::size_t i = 0; i < n; ++i) perimeter += length(cage[(i + 1) % n] - cage[i]);
  const double edges = perimeter / spacing + double(n);
  const double side = exterior ? 2.0 * std::numbers::pi : std::numbers::pi;
  double grading = 0.0;
  if (!poses.empty()) {
    for (double delta : local_displacements(cage, poses)) {
      grading += kGradingNodes * side * delta / settings.mesh.map_tolerance;
    }
  } else {
    grading = kGradingNodes * side * double(n) / settings.mesh.tolerance;
  }
  const double vertices = kCheckFactor * (lattice + edges + grading);
  e.mesh_vertices = std::size_t(std::min(vertices, 1e18));
  e.mesh_triangles = 2 * e.mesh_vertices;
  const std::size_t values = criterion_values(settings, poses);
  e.mesh =
      std::uint64_t(vertices * double(kMeshBytesPerVertex + kBuildBytesPerVertex + 8 * values));
  e.table = std::uint64_t(vertices * double(coordinate_table_bytes(settings.method, 1, n, basis)));
  const std::size_t columns = basis ? 2 * basis->dimension() : n;
  if (settings.method == CoordinateMethod::harmonic && columns > 0) {
    // Cholesky factor (~40 entries per row, value and index) and one block of up to 32 columns
    // of doubles per thread (the result in double too).
    const double block = double(std::min<std::size_t>(columns, 32));
    e.table += std::uint64_t(vertices * (40.0 * 12.0 + double(std::max(threads, 1)) * block * 8.0));
  }
  e.spacing_share = lattice / std::max(lattice + edges + grading, 1.0);
  return e;
}

std::uint64_t default_memory_limit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  double limit = pages > 0 && page > 0 ? double(pages) * double(page) : 8e9;
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    limit = std::min(limit, double(as.rlim_cur));
  }
  return std::uint64_t(kDefaultMemoryFraction * limit);
}

std::string format_bytes(std::uint64_t bytes) {
  char text[32];
  if (bytes >= 1000000000ull) {
    std::snprintf(text, sizeof text, "%.2f GB", double(bytes) / 1e9);
  } else {
    std::snprintf(text, sizeof text, "%.0f MB", std::ceil(double(bytes) / 1e6));
  }
  return text;
}

}  // namespace morphox

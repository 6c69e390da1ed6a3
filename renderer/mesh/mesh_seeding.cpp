// Seed points of the rest mesh (mesh_types.h: make_seeds).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numeric>

#include "core/cancel.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/mesh/mesh_types.h"

namespace morphox::mesh_detail {
namespace {

// Interior points closer than this × the local size to a constraint are dropped: the
// constraint's own points are that far apart, so the triangles between them stay fat.
constexpr double kClearance = 0.6;
// Off the pixel grid, parameters of boundary points are multiples of 2⁻³⁰.
constexpr double kDyadic = 1073741824.0;
// Where the a-posteriori check follows, a lattice cell is split only while its edge exceeds
// √2 × the field's smallest size in it, away from the cage: lattice edges then fall within a
// factor √2 of the field (rounding the level in log scale) instead of in (h/2, h] — which meshed
// about 1.6× the triangles the bound needs, at a quarter to half of the tolerance
// (docs/math.md §4.2). The cells the check then finds too coarse it splits. Without the
// check (harmonic meshes, sized a priori) cells keep to the field's size.
constexpr double kSeedRounding = 1.41421356237309505;

// Arc-length positions in (0, length) of points along a segment, spaced by the size field
// and shrunk evenly so that the last interval is a full one.
std::vector<double> march(Vec2 a, Vec2 b, const SizeField& size) {
  const Vec2 d = b - a;
  const double total = length(d);
  std::vector<double> positions;
  double s = 0.0;
  while (true) {
    const double h = size.at(a + (s / total) * d);
    // Midpoint rule: the size half a step ahead limits the step too (the field grows slowly).
    const double step = std::min(h, size.at(a + (std::min(s + 0.5 * h, total) / total) * d));
    if (s + step >= total) {
      // The leftover (total − s) is a fraction of a step: shrink every interval so that it
      // becomes a full one (intervals never exceed the local size).
      const double scale = total / (s + step);
      for (double& p : positions) p *= scale;
      break;
    }
    s += step;
    positions.push_back(s);
  }
  return positions;
}

// A triangle of the nested equilateral lattice: corners in units of the finest level.
struct Cell {
  std::int64_t i[3], j[3];
  int level;
};

}  // namespace

EdgeParameters::EdgeParameters(std::span<const Vec2> cage, double resolution) {
  const std::size_t n = cage.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 a = cage[j] * 256.0, b = cage[(j + 1) % n] * 256.0;
    double step = kDyadic;
    const bool on_grid =
        a.x == std::round(a.x) && a.y == std::round(a.y) && b.x == std::round(b.x) &&
        b.y == std::round(b.y) &&
        std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)}) < 1e15;
    if (on_grid) {
      const auto g =
          std::gcd(std::llabs(std::llround(b.x - a.x)), std::llabs(std::llround(b.y - a.y)));
      // Use the grid only if its points are close enough together along the edge.
      if (g > 0 && length(cage[(j + 1) % n] - cage[j]) / double(g) <= resolution) step = double(g);
    }
    steps_.push_back(step);
  }
}

double EdgeParameters::round(int edge, double t) const {
  return std::round(t * steps_[edge]) / steps_[edge];
}

Seeds make_seeds(std::span<const Vec2> cage, const MeshOptions& options, Vec2 lo, Vec2 hi,
                 const SizeField& size) {
  const int n = static_cast<int>(cage.size());
  Seeds seeds;
  for (int j = 0; j < n; ++j) {
    seeds.points.push_back(cage[j]);
    seeds.locations.push_back({j, 0.0});
  }
  // Cage edges: p = a + t·(b − a), t rounded by EdgeParameters.
  const EdgeParameters parameters(cage, size.smallest());
  seeds.edge_start.assign(n + 1, 0);
  for (int j = 0; j < n; ++j) {
    if (j % 256 == 0) throw_if_cancelled(options.cancel);
    seeds.edge_start[j] = int(seeds.points.size());
    const Vec2 a = cage[j], b = cage[(j + 1) % n];
    const double total = length(b - a);
    double previous = 0.0;
    for (double s : march(a, b, size)) {
      const double t = parameters.round(j, s / total);
      if (!(t > previous && t < 1.0)) continue;
      previous = t;
      seeds.points.push_back(a + t * (b - a));
      seeds.locations.push_back({j, t});
    }
  }
  seeds.edge_start[n] = int(seeds.points.size());

  const double edge_distance_range = kClearance * size.spacing();
  const EdgeDistance edge_distance(cage, edge_distance_range);
  auto clear_of_cage = [&](Vec2 p, double h) { return edge_distance.at(p) >= kClearance * h; };

  if (options.include_exterior) {
    // The domain rectangle: its corners and points along its sides, exactly on them, so the
    // convex hull of the points is the rectangle (no constraints needed).
    const Vec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    for (int k = 0; k < 4; ++k) {
      const Vec2 a = corners[k], b = corners[(k + 1) % 4];
      if (std::find(cage.begin(), cage.end(), a) == cage.end()) {
        seeds.points.push_back(a);
        seeds.locations.push_back({});
      }
      const double total = length(b - a);
      for (double s : march(a, b, size)) {
        Vec2 p = a + (s / total) * (b - a);
        // Exactly on the side.
        if (a.x == b.x) p.x = a.x;
        if (a.y == b.y) p.y = a.y;
        if (!clear_of_cage(p, size.at(p))) continue;
        seeds.points.push_back(p);
        seeds.locations.push_back({});
      }
    }
  }

  // Nested equilateral lattices: level l has edge s0 / 2^l and contains level l − 1. A cell
  // is split into four while its edge exceeds the smallest size the field may take inside it
  // (times kSeedRounding where the a-posteriori check follows).
  const double split_above =
      options.coordinates && options.refine_a_posteriori ? kSeedRounding : 1.0;
  const double s0 = 0.95 * size.spacing();
  int levels = 0;
  // The finest lattice edge stays ≥ the smallest size (min_spacing).
  while (s0 / double(std::int64_t(1) << (levels + 1)) >= size.smallest() && levels < 20) ++levels;
  const std::int64_t unit = std::int64_t(1) << levels;  // level-0 edge in finest units
  const double fine = s0 / double(unit);
  const double row = std::sqrt(3.0) / 2.0;
  // Centre the level-0 lattice so the leftover strips on opposite sides match.
  const int rows = std::max(1, int(std::ceil((hi.y - lo.y) / (s0 * row))));
  const int columns = std::max(1, int(std::ceil((hi.x - lo.x) / s0)));
  const Vec2 origin{lo.x + 0.5 * (hi.x - lo.x - columns * s0),
                    lo.y + 0.5 * (hi.y - lo.y - rows * s0 * row)};
  auto position = [&](std::int64_t i, std::int64_t j) {
    return Vec2{origin.x + fine * (double(i) + 0.5 * double(j)), origin.y + fine * row * double(j)};
  };

  std::vector<Cell> roots;
  for (int r = 0; r < rows; ++r) {
    const std::int64_t j0 = r * unit, j1 = (r + 1) * unit;
    // Row r spans x from origin.x − shift: start i early enough to cover the left edge.
    const int first = -(r + 1) / 2 - 1;
    for (int c = first; c <= columns + 1; ++c) {
      const std::int64_t i0 = c * unit;
      roots.push_back({{i0, i0 + unit, i0}, {j0, j0, j1}, 0});
      roots.push_back({{i0 + unit, i0 + unit, i0}, {j0, j1, j1}, 0});
    }
  }
  const std::int64_t offset = std::int64_t(1) << 30;
  const bool exterior = options.include_exterior;
  // The subtrees of the level-0 cells are independent: refined in parallel, in groups of
  // kRootGroup roots, each group collecting its own corners. The corners are then sorted and
  // made unique, so the seeds do not depend on the grouping or the thread count.
  constexpr std::size_t kRootGroup = 32;
  std::vector<std::vector<std::uint64_t>> group_corners((roots.size() + kRootGroup - 1) /
                                                        kRootGroup);
  parallel_for(
      0, group_corners.size(),
      [&](std::size_t group) {
        std::vector<Cell> stack(
            roots.begin() + std::ptrdiff_t(group * kRootGroup),
            roots.begin() + std::ptrdiff_t(std::min(roots.size(), (group + 1) * kRootGroup)));
        std::vector<std::uint64_t>& corners = group_corners[group];
        std::size_t visited = 0;
        while (!stack.empty()) {
          if (++visited % 256 == 0) throw_if_cancelled(options.cancel);
          const Cell cell = stack.back();
          stack.pop_back();
          const Vec2 a = position(cell.i[0], cell.j[0]), b = position(cell.i[1], cell.j[1]),
                     c = position(cell.i[2], cell.j[2]);
          const Vec2 centre = (1.0 / 3.0) * (a + b + c);
          const double edge = s0 / double(std::int64_t(1) << cell.level);
          const double radius = edge / std::sqrt(3.0);
          // Entirely outside the domain?
          if (centre.x < lo.x - radius || centre.x > hi.x + radius || centre.y < lo.y - radius ||
              centre.y > hi.y + radius) {
            continue;
          }
          const double to_cage = edge_distance.at(centre);  // at most edge_distance_range
          if (!exterior && to_cage > radius && !point_in_polygon(cage, centre)) continue;
          // Next to the cage the check's few points per triangle are the likeliest to miss a
          // peak (thin spikes, the vertices' singularities): there the lattice keeps to the
          // field's size (a 4K zig-zag ring's worst pixel 0.088 px without this, 0.081 with).
          const double split_size = to_cage < edge_distance_range ? edge : edge / split_above;
          // The field is smooth (Lipschitz kGrade): its value at the corners and the centre is
          // within kGrade·radius of its minimum over the cell.
          // (The minimum is below the split size iff one of the four is: stop at the first.)
          if (cell.level < levels && (size.at(a) < split_size || size.at(b) < split_size ||
                                      size.at(c) < split_size || size.at(centre) < split_size)) {
            const std::int64_t mi[3] = {(cell.i[1] + cell.i[2]) / 2, (cell.i[2] + cell.i[0]) / 2,
                                        (cell.i[0] + cell.i[1]) / 2};
            const std::int64_t mj[3] = {(cell.j[1] + cell.j[2]) / 2, (cell.j[2] + cell.j[0]) / 2,
                                        (cell.j[0] + cell.j[1]) / 2};
            const int l = cell.level + 1;
            stack.push_back({{cell.i[0], mi[2], mi[1]}, {cell.j[0], mj[2], mj[1]}, l});
            stack.push_back({{mi[2], cell.i[1], mi[0]}, {mj[2], cell.j[1], mj[0]}, l});
            stack.push_back({{mi[1], mi[0], cell.i[2]}, {mj[1], mj[0], cell.j[2]}, l});
            stack.push_back({{mi[0], mi[1], mi[2]}, {mj[0], mj[1], mj[2]}, l});
            continue;
          }
          for (int k = 0; k < 3; ++k) {
            corners.push_back((std::uint64_t(cell.i[k] + offset) << 32) |
                              std::uint64_t(cell.j[k] + offset));
          }
        }
      },
      options.cancel);
  std::size_t corner_count = 0;
  for (const auto& part : group_corners) corner_count += part.size();
  std::vector<std::uint64_t> corners;
  corners.reserve(corner_count);
  for (auto& part : group_corners) {
    corners.insert(corners.end(), part.begin(), part.end());
    std::vector<std::uint64_t>().swap(part);
  }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  // Which corners are seeds, in parallel blocks; kept in corner order.
  std::vector<char> keep(corners.size(), 0);
  parallel_for_blocks(
      0, corners.size(), 1024,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          const std::uint64_t key = corners[k];
          const Vec2 p =
              position(std::int64_t(key >> 32) - offset, std::int64_t(key & 0xFFFFFFFFu) - offset);
          const double h = size.at(p);
          const double margin = kClearance * h;
          if (p.x < lo.x + margin || p.x > hi.x - margin || p.y < lo.y + margin ||
              p.y > hi.y - margin) {
            continue;
          }
          if (!clear_of_cage(p, h)) continue;
          if (!exterior && !point_in_polygon(cage, p)) continue;
          keep[k] = 1;
        }
      },
      options.cancel);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (!keep[k]) continue;
    const std::uint64_t key = corners[k];
    seeds.points.push_back(
        position(std::int64_t(key >> 32) - offset, std::int64_t(key & 0xFFFFFFFFu) - offset));
    seeds.locations.push_back({});
  }
  return seeds;
}

}  // namespace morphox::mesh_detail

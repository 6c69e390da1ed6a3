#include "renderer/mesh/rest_mesh.h"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/geometry.h"
#include "renderer/mesh/interpolation_error.h"
#include "renderer/mesh/mesh_types.h"
#include "renderer/mesh/refinement_criterion.h"
#include "renderer/mesh/size_field.h"
#include "renderer/mesh/spatial_order.h"
#include "renderer/mesh/split_choice.h"
// The one parallel-loop wrapper of the library (harmonic.cpp uses it the same way).
#include "core/parallel.h"
#include "core/polygon.h"

namespace morphox {
namespace {

using mesh_detail::EdgeDistance;
using mesh_detail::EdgeSplit;
using mesh_detail::FaceErrors;
using mesh_detail::FaceHandle;
using mesh_detail::InterpolationErrors;
using mesh_detail::Kernel;
using mesh_detail::Point;
using mesh_detail::Seeds;
using mesh_detail::SizeField;
using mesh_detail::to_vec2;
using mesh_detail::Triangulation;
using mesh_detail::VertexHandle;

// ---- Validation ----------------------------------------------------------------------------

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

void validate(std::span<const Vec2> cage, const MeshOptions& options) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("build_rest_mesh: " + what);
  };
  if (!(std::isfinite(options.spacing) && options.spacing > 0.0)) {
    fail("spacing must be finite and > 0");
  }
  if (!(std::isfinite(options.min_spacing) && options.min_spacing > 0.0)) {
    fail("min_spacing must be finite and > 0");
  }
  if (options.coordinates && !(std::isfinite(options.tolerance) && options.tolerance > 0.0)) {
    fail("tolerance must be finite and > 0");
  }
  if (!options.poses.empty() &&
      !(std::isfinite(options.map_tolerance) && options.map_tolerance > 0.0)) {
    fail("map_tolerance must be finite and > 0");
  }
  if (!options.poses.empty() && options.pose_maps &&
      !(options.pose_map_error >= 0.0 && options.pose_map_error < 0.5 * options.map_tolerance)) {
    fail("pose_map_error must be >= 0 and below map_tolerance / 2");
  }
  for (const std::vector<Vec2>& pose : options.poses) {
    if (pose.size() != cage.size()) fail("every pose needs one position per cage vertex");
    for (Vec2 v : pose) {
      if (!finite(v)) fail("pose positions must be finite");
    }
  }
  if (cage.size() < 3) fail("the cage needs at least 3 vertices");
  for (Vec2 v : cage) {
    if (!finite(v)) fail("cage vertices must be finite");
  }
  if (options.include_exterior && !(finite(options.domain_min) && finite(options.domain_max))) {
    fail("domain_min and domain_max must be finite");
  }
  std::vector<Point> points;
  points.reserve(cage.size());
  for (Vec2 v : cage) points.emplace_back(v.x, v.y);
  // Exact predicates: repeated vertices, touching or crossing edges all count as non-simple.
  const Kernel kernel{};
  if (!CGAL::is_simple_2(points.begin(), points.end(), kernel)) {
    fail("the cage must be a simple polygon");
  }
}

// ---- The build -------------------------------------------------------------------------------

// Serial loops over the triangulation's faces poll the cancellation flag this often (well under
// a millisecond of work).
constexpr std::size_t kFacesPerPoll = 16384;

// Map criterion: a triangle farther than this × its longest edge from every cage vertex has its
// centroid error predicted by its edge midpoints (F is smooth there: the quadratic model of
// docs/math.md §4.2 holds), so only triangles nearer a vertex — where F has its r·g(θ)
// singularity and the model fails — have their centroids evaluated too.
constexpr double kCentroidReach = 3.0;

class MeshBuilder {
 public:
  MeshBuilder(std::span<const Vec2> cage, const MeshOptions& options)
      : cage_(cage),
        options_(options),
        n_(int(cage.size())),
        parameters_(cage, std::min(options.min_spacing, options.spacing)),
        criterion_(options.coordinates ? mesh_detail::refinement_criterion(cage, options)
                                       : mesh_detail::RefinementCriterion{}),
        errors_(criterion_.values, criterion_.count, criterion_.positions, options.cancel) {}

  /// The mesh, or nothing when it would exceed options.max_vertices (then over_budget() says
  /// how many vertices it had when it stopped).
  std::optional<RestMesh> build();
  std::size_t over_budget() const { return over_budget_; }

 private:
  void insert_seeds(const Seeds& seeds);
  VertexHandle insert_point(Vec2 p, CageLocation location, Triangulation::Locate_type lt,
                            FaceHandle f, int i, bool located);
  void classify_faces();
  std::vector<FaceHandle> domain_faces();
  std::vector<FaceHandle> faces_around(int first_id);
  // One round of the a-posteriori refinement, in named steps; false when nothing was split.
  bool refine_round();
  std::vector<std::array<int, 3>> round_faces();
  std::vector<std::optional<FaceErrors>> evaluate(std::span<const std::array<int, 3>> faces);
  void insert_splits(std::span<const EdgeSplit> splits);
  // The a-posteriori coordinate check runs (and needs the vertices' coordinates).
  bool checks_coordinates() const {
    return bool(options_.coordinates) && options_.refine_a_posteriori;
  }
  CageLocation split_location(int a, int b) const;
  double longest_edge(const std::array<int, 3>& t) const {
    return std::max({length(position_[t[1]] - position_[t[0]]),
                     length(position_[t[2]] - position_[t[1]]),
                     length(position_[t[0]] - position_[t[2]])});
  }
  // False, recording `count`, when a mesh of `count` vertices would exceed the budget.
  bool within_budget(std::size_t count) {
    if (options_.max_vertices == 0 || count <= options_.max_vertices) return true;
    over_budget_ = count;
    return false;
  }
  RestMesh extract();
  // Polls the cancellation flag, then announces the step.
  void step(std::string_view name) const {
    throw_if_cancelled(options_.cancel);
    if (options_.on_step) options_.on_step(name);
  }

  std::span<const Vec2> cage_;
  const MeshOptions& options_;
  int n_;
  mesh_detail::EdgeParameters parameters_;
  Vec2 lo_{}, hi_{};
  Triangulation cdt_;
  const SizeField* size_ = nullptr;  // set by build()
  // Distance to the nearest cage vertex (map criterion only: which centroids are checked).
  std::optional<EdgeDistance> vertex_distance_;
  // Per vertex id.
  std::vector<Vec2> position_;
  std::vector<CageLocation> location_;
  std::vector<VertexHandle> handle_;
  // What the refinement measures (coordinates or pose maps; refinement_criterion.h).
  mesh_detail::RefinementCriterion criterion_;
  // The values at the vertices and the interpolation errors (checks_coordinates() only).
  mesh_detail::InterpolationErrors errors_;
  // Vertices inserted by the last round start at this id; -1 before the first round.
  int round_first_id_ = -1;
  int round_ = 0;
  double orientation_ = 1.0;     // sign of the cage's signed area
  std::size_t over_budget_ = 0;  // vertices when the budget stopped the build; 0 = it did not
};

void MeshBuilder::insert_seeds(const Seeds& seeds) {
  const std::size_t count = seeds.points.size();
  std::vector<std::pair<Point, mesh_detail::VertexInfo>> points;
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    points.push_back({Point(seeds.points[k].x, seeds.points[k].y), {int(k)}});
  }
  handle_.assign(count, VertexHandle());
  // One batch: CGAL sorts it spatially (with a fixed-seed shuffle: deterministic) and
  // inserts each point next to the previous one.
  cdt_.insert(points.begin(), points.end());
  for (auto v = cdt_.finite_vertices_begin(); v != cdt_.finite_vertices_end(); ++v) {
    handle_[v->info().id] = v;
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (handle_[k] == VertexHandle()) {
      // Seeds are distinct by construction; a duplicate would lose its cage location.
      throw std::logic_error("build_rest_mesh: duplicate seed point");
    }
  }
  throw_if_cancelled(options_.cancel);
  // Cage edges as chains of constraints through their boundary points.
  for (int j = 0; j < n_; ++j) {
    if (j % 256 == 0) throw_if_cancelled(options_.cancel);
    int previous = j;
    for (int k = seeds.edge_start[j]; k < seeds.edge_start[j + 1]; ++k) {
      cdt_.insert_constraint(handle_[previous], handle_[k]);
      previous = k;
    }
    cdt_.insert_constraint(handle_[previous], handle_[(j + 1) % n_]);
  }
}

VertexHandle MeshBuilder::insert_point(Vec2 p, CageLocation location, Triangulation::Locate_type lt,
                                       FaceHandle f, int i, bool located) {
  const std::size_t before = cdt_.number_of_vertices();
  const VertexHandle v =
      located ? cdt_.insert(Point(p.x, p.y), lt, f, i) : cdt_.insert(Point(p.x, p.y), f);
  if (cdt_.number_of_vertices() == before) return v;  // already there
  v->info().id = int(position_.size());
  position_.push_back(p);
  location_.push_back(location);
  handle_.push_back(v);
  return v;
}

// Inside/outside the cage for every face: parity of cage edges crossed from the infinite
// face. Constrained edges are exactly the pieces of cage edges.
void MeshBuilder::classify_faces() {
  for (auto f = cdt_.all_faces_begin(); f != cdt_.all_faces_end(); ++f) f->info().inside_cage = -1;
  std::deque<FaceHandle> queue;
  cdt_.infinite_face()->info().inside_cage = 0;
  queue.push_back(cdt_.infinite_face());
  std::size_t visited = 0;
  while (!queue.empty()) {
    if (++visited % kFacesPerPoll == 0) throw_if_cancelled(options_.cancel);
    const FaceHandle f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const FaceHandle g = f->neighbor(i);
      if (g->info().inside_cage >= 0) continue;
      g->info().inside_cage =
          static_cast<signed char>(f->info().inside_cage ^ (f->is_constrained(i) ? 1 : 0));
      queue.push_back(g);
    }
  }
}

std::vector<FaceHandle> MeshBuilder::domain_faces() {
  std::vector<FaceHandle> faces;
  faces.reserve(cdt_.number_of_faces());
  std::size_t visited = 0;
  for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
    if (++visited % kFacesPerPoll == 0) throw_if_cancelled(options_.cancel);
    if (options_.include_exterior || f->info().inside_cage == 1) faces.push_back(f);
  }
  return faces;
}

// The cage location of the midpoint of a constrained edge between vertices a and b: both lie
// on one cage edge j (a cage vertex lies on two: t = 0 on its own edge, t = 1 on the one before).
CageLocation MeshBuilder::split_location(int a, int b) const {
  auto candidates = [&](const CageLocation& l) {
    std::array<std::pair<int, double>, 2> c{{{l.edge, l.t}, {-1, 0.0}}};
    if (l.t == 0.0) c[1] = {(l.edge + n_ - 1) % n_, 1.0};
    return c;
  };
  for (const auto& [ja, ta] : candidates(location_[a])) {
    for (const auto& [jb, tb] : candidates(location_[b])) {
      if (ja >= 0 && ja == jb) return {ja, 0.5 * (ta + tb)};
    }
  }
  throw std::logic_error("build_rest_mesh: constrained edge off the cage");
}

// The domain faces incident to vertices [first_id, end): after a round of insertions these
// are exactly the new faces (Delaunay insertion only creates faces around the new vertex).
std::vector<FaceHandle> MeshBuilder::faces_around(int first_id) {
  std::vector<FaceHandle> faces;
  for (int id = first_id; id < int(position_.size()); ++id) {
    const VertexHandle v = handle_[id];
    const bool on_cage = location_[id].edge >= 0;
    const Vec2 a = cage_[std::max(location_[id].edge, 0)];
    const Vec2 d = cage_[(std::max(location_[id].edge, 0) + 1) % n_] - a;
    auto f = cdt_.incident_faces(v), end = f;
    do {
      if (cdt_.is_infinite(f) || f->info().round == round_) continue;
      f->info().round = round_;
      if (!options_.include_exterior) {
        // A new vertex off the cage was inserted into the domain, and its faces cannot
        // cross a constraint; one on a cage edge has faces on both sides of that edge.
        bool inside = true;
        if (on_cage) {
          const Vec2 centre =
              (1.0 / 3.0) * (to_vec2(f->vertex(0)->point()) + to_vec2(f->vertex(1)->point()) +
                             to_vec2(f->vertex(2)->point()));
          inside = orientation_ * cross(d, centre - a) > 0.0;
        }
        if (!inside) continue;
      }
      faces.push_back(f);
    } while (++f != end);
  }
  return faces;
}

// One round of the a-posteriori check: every domain triangle whose edges are too long, or
// whose coordinate interpolation error Σ_i |c_i − I_h c_i| exceeds the tolerance at an edge
// midpoint or its centroid (docs/math.md §4.2), gets edges split at their midpoints: list the
// faces, evaluate their errors (in parallel), choose the edges to split, insert the midpoints
// (serially, in the order chosen: deterministic).
bool MeshBuilder::refine_round() {
  ++round_;
  step("refinement round " + std::to_string(round_));
  const std::vector<std::array<int, 3>> faces = round_faces();
  throw_if_cancelled(options_.cancel);
  const std::vector<std::optional<FaceErrors>> errors = evaluate(faces);
  throw_if_cancelled(options_.cancel);
  const mesh_detail::SplitRule rule{options_.spacing, criterion_.tolerance,
                                    2.0 * std::min(options_.min_spacing, options_.spacing)};
  const std::vector<EdgeSplit> splits = mesh_detail::choose_splits(position_, faces, errors, rule);
  if (splits.empty()) return false;
  // Each split adds one vertex: refused before the round is inserted.
  if (!within_budget(position_.size() + splits.size())) return false;
  insert_splits(splits);
  return true;
}

// The faces the round checks, by vertex ids: every domain face in the first round, later the
// faces the previous round created.
std::vector<std::array<int, 3>> MeshBuilder::round_faces() {
  std::vector<FaceHandle> handles;
  if (round_first_id_ < 0) {
    classify_faces();
    handles = domain_faces();
  } else {
    handles = faces_around(round_first_id_);
  }
  round_first_id_ = int(position_.size());
  std::vector<std::array<int, 3>> faces(handles.size());
  for (std::size_t k = 0; k < faces.size(); ++k) {
    for (int i = 0; i < 3; ++i) faces[k][i] = handles[k]->vertex(i)->info().id;
  }
  return faces;
}

// The errors of the faces the coordinate criterion applies to; none without the check.
std::vector<std::optional<FaceErrors>> MeshBuilder::evaluate(
    std::span<const std::array<int, 3>> faces) {
  if (!checks_coordinates()) return {};
  if (round_ == 1) {
    errors_.reserve_faces(faces.size());
    throw_if_cancelled(options_.cancel);
  }
  // Not near the vertices where the criterion is not applied (SizeField::kSmoothReach).
  // Per face, independent of the others: in parallel blocks.
  std::vector<char> checked(faces.size());
  parallel_for_blocks(0, faces.size(), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const auto& t = faces[k];
      const Vec2 centre = (1.0 / 3.0) * (position_[t[0]] + position_[t[1]] + position_[t[2]]);
      if (!size_->coordinate_check_at(centre)) {
        checked[k] = InterpolationErrors::kNone;
      } else if (!vertex_distance_ ||
                 vertex_distance_->at(centre) < kCentroidReach * longest_edge(t)) {
        checked[k] = InterpolationErrors::kEdgeMidpointsAndCentroid;
      } else {
        checked[k] = InterpolationErrors::kEdgeMidpoints;
      }
    }
  });
  // Edges at the cage are checked at their quarter points too (interpolation_error.h).
  return errors_.evaluate(position_, faces, checked, location_);
}

void MeshBuilder::insert_splits(std::span<const EdgeSplit> splits) {
  std::size_t inserted = 0;
  for (const auto& [a, b] : splits) {
    // One CGAL insertion each, a few microseconds: polled every thousand.
    if (++inserted % 1024 == 0) throw_if_cancelled(options_.cancel);
    const VertexHandle va = handle_[a], vb = handle_[b];
    FaceHandle f;
    int i = 0;
    if (!cdt_.is_edge(va, vb, f, i)) {
      // Flipped away by an earlier split of this round (its midpoint could be next to that
      // split's point); the new triangles there are checked in the next round.
      continue;
    } else if (f->is_constrained(i)) {
      // A piece of a cage edge: split it at its recorded parameter (exactly on the edge for
      // axis-aligned edges; within rounding of it otherwise) and keep both halves constrained.
      CageLocation location = split_location(a, b);
      const double ta = location_[a].edge == location.edge ? location_[a].t : 1.0;
      const double tb = location_[b].edge == location.edge ? location_[b].t : 1.0;
      location.t = parameters_.round(location.edge, location.t);
      if (!(location.t > std::min(ta, tb) && location.t < std::max(ta, tb))) continue;
      const Vec2 p0 = cage_[location.edge], p1 = cage_[(location.edge + 1) % n_];
      insert_point(p0 + location.t * (p1 - p0), location, Triangulation::EDGE, f, i, true);
    } else {
      Vec2 p = 0.5 * (position_[a] + position_[b]);
      // Sides of the domain rectangle: exactly on them.
      if (position_[a].x == position_[b].x) p.x = position_[a].x;
      if (position_[a].y == position_[b].y) p.y = position_[a].y;
      insert_point(p, {}, Triangulation::FACE, f, 0, false);
    }
  }
}

// ---- Output ----------------------------------------------------------------------------------

RestMesh MeshBuilder::extract() {
  classify_faces();
  RestMesh mesh;
  // Output index per vertex id; cage vertices first (index j = cage[j], exact input).
  std::vector<int> index(position_.size(), -1);
  for (int j = 0; j < n_; ++j) {
    index[j] = j;
    mesh.vertices.push_back(cage_[j]);
    mesh.cage_location.push_back({j, 0.0});
  }
  for (const FaceHandle& f : domain_faces()) {
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      const int id = f->vertex(k)->info().id;
      if (index[id] < 0) {
        index[id] = int(mesh.vertices.size());
        mesh.vertices.push_back(position_[id]);
        mesh.cage_location.push_back(location_[id]);
      }
      triangle[k] = index[id];
    }
    // CGAL faces are counter-clockwise in its (x, y) frame: cross(b − a, c − a) > 0.
    mesh.triangles.push_back(triangle);
    mesh.inside_cage.push_back(f->info().inside_cage == 1);
  }
  mesh_detail::reorder_spatially(mesh, n_);
  return mesh;
}

std::optional<RestMesh> MeshBuilder::build() {
  const Box2 cage_box = bounding_box(cage_);
  lo_ = cage_box.lo;
  hi_ = cage_box.hi;
  if (options_.include_exterior) {
    lo_ = {std::min({lo_.x, options_.domain_min.x, options_.domain_max.x}),
           std::min({lo_.y, options_.domain_min.y, options_.domain_max.y})};
    hi_ = {std::max({hi_.x, options_.domain_min.x, options_.domain_max.x}),
           std::max({hi_.y, options_.domain_min.y, options_.domain_max.y})};
  }
  orientation_ = signed_area(cage_) > 0.0 ? 1.0 : -1.0;
  step("size field");
  const SizeField size(cage_, options_, criterion_, lo_, hi_);
  size_ = &size;
  if (criterion_.positions) {
    vertex_distance_.emplace(cage_, kCentroidReach * options_.spacing,
                             EdgeDistance::Sites::vertices);
  }
  step("seeds");
  const Seeds seeds = mesh_detail::make_seeds(cage_, options_, lo_, hi_, size);
  position_ = seeds.points;
  location_ = seeds.locations;
  if (!within_budget(position_.size())) return std::nullopt;
  // CGAL inserts the seeds in one call that cannot be stopped (a signal's watchdog ends the
  // program if it runs past a second: tools/morphox/signals.cpp); everything around it polls.
  step("triangulation");
  // Refinement rarely more than doubles the seeds.
  if (checks_coordinates()) {
    errors_.reserve_vertices(4 * seeds.points.size());
    // The seeds' coordinates do not depend on the triangulation: evaluated (in parallel)
    // while the triangulation is built. The values are the same either way.
    parallel_for(0, 2, [&](std::size_t task) {
      if (task == 0) {
        insert_seeds(seeds);
      } else {
        errors_.evaluate_vertices(position_);
      }
    });
  } else {
    insert_seeds(seeds);
  }
  // Each round at least halves the failing edges; the bound is only a guard.
  for (int round = 0; round < 64 && refine_round(); ++round) {
  }
  if (over_budget_ > 0) return std::nullopt;
  step("numbering");
  return extract();
}

}  // namespace

RestMeshBuild build_rest_mesh_within(std::span<const Vec2> cage, const MeshOptions& options) {
  validate(cage, options);
  MeshBuilder builder(cage, options);
  RestMeshBuild built;
  built.mesh = builder.build();
  built.vertices_needed = builder.over_budget();
  return built;
}

RestMesh build_rest_mesh(std::span<const Vec2> cage, const MeshOptions& options) {
  RestMeshBuild built = build_rest_mesh_within(cage, options);
  if (!built.mesh) throw MeshTooLarge(built.vertices_needed, options.max_vertices);
  return std::move(*built.mesh);
}

}  // namespace morphox

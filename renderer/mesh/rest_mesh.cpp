#include "renderer/mesh/rest_mesh.h"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/geometry.h"
#include "core/memory_policy.h"
#include "renderer/mesh/mesh_types.h"
#include "renderer/mesh/size_field.h"
// The one parallel-loop wrapper of the library (harmonic.cpp uses it the same way).
#include "core/parallel.h"
#include "core/polygon.h"

namespace morphox {
namespace {

using mesh_detail::FaceHandle;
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

// ---- Caches of the a-posteriori check ------------------------------------------------------

// Open-addressing map from a non-zero 64-bit key to a value; flat arrays, no per-entry
// allocation.
class KeyMap {
 public:
  // Room for `count` keys without growing; the slots are advised huge pages (fresh memory
  // faults are what a growing table costs most on the benchmark VM).
  void reserve(std::size_t count) {
    std::size_t size = 1024;
    while (size < 2 * (count + 1)) size *= 2;
    if (size > keys_.size()) rehash(size);
  }

  // Pointer to the value for key (inserted as `absent` if missing), valid until the next call.
  double* find_or_insert(std::uint64_t key, double absent) {
    if (2 * (count_ + 1) > keys_.size()) grow();
    std::size_t i = slot_of(key);
    while (keys_[i] != 0 && keys_[i] != key) i = (i + 1) & (keys_.size() - 1);
    if (keys_[i] == 0) {
      keys_[i] = key;
      values_[i] = absent;
      ++count_;
    }
    return &values_[i];
  }

 private:
  std::size_t slot_of(std::uint64_t key) const {
    return std::size_t((key * 0x9E3779B97F4A7C15ull) >> 17) & (keys_.size() - 1);
  }
  void grow() { rehash(std::max<std::size_t>(1024, 2 * keys_.size())); }
  void rehash(std::size_t size) {
    std::vector<std::uint64_t> keys = huge_page_vector<std::uint64_t>(size, 0);
    std::vector<double> values = huge_page_vector<double>(size, 0.0);
    keys.swap(keys_);
    values.swap(values_);
    for (std::size_t j = 0; j < keys.size(); ++j) {
      if (keys[j] == 0) continue;
      std::size_t i = slot_of(keys[j]);
      while (keys_[i] != 0) i = (i + 1) & (keys_.size() - 1);
      keys_[i] = keys[j];
      values_[i] = values[j];
    }
  }
  std::vector<std::uint64_t> keys_;  // 0 = empty slot
  std::vector<double> values_;
  std::size_t count_ = 0;
};

std::uint64_t edge_key(int a, int b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
}

// Key of a triangle by its sorted vertex ids; 0 (uncached) when an id does not fit 21 bits.
std::uint64_t face_key(int a, int b, int c) {
  int v[3] = {a, b, c};
  std::sort(v, v + 3);
  if (v[2] >= (1 << 21)) return 0;
  return (std::uint64_t(v[0]) << 42) | (std::uint64_t(v[1]) << 21) | std::uint64_t(v[2]) |
         (std::uint64_t(1) << 63);
}

// ---- The build -------------------------------------------------------------------------------

class MeshBuilder {
 public:
  MeshBuilder(std::span<const Vec2> cage, const MeshOptions& options)
      : cage_(cage),
        options_(options),
        n_(int(cage.size())),
        parameters_(cage, std::min(options.min_spacing, options.spacing)) {}

  RestMesh build();

 private:
  void insert_seeds(const Seeds& seeds);
  VertexHandle insert_point(Vec2 p, CageLocation location, Triangulation::Locate_type lt,
                            FaceHandle f, int i, bool located);
  void classify_faces();
  std::vector<FaceHandle> domain_faces();
  std::vector<FaceHandle> faces_around(int first_id);
  bool refine_round();
  void evaluate_new_vertices();
  // The a-posteriori coordinate check runs (and needs the vertices' coordinates).
  bool checks_coordinates() const {
    return bool(options_.coordinates) && options_.refine_a_posteriori;
  }
  CageLocation split_location(int a, int b) const;
  RestMesh extract();

  std::span<const Vec2> cage_;
  const MeshOptions& options_;
  int n_;
  mesh_detail::EdgeParameters parameters_;
  Vec2 lo_{}, hi_{};
  Triangulation cdt_;
  const SizeField* size_ = nullptr;  // set by build()
  // Per vertex id.
  std::vector<Vec2> position_;
  std::vector<CageLocation> location_;
  std::vector<VertexHandle> handle_;
  // Coordinates of vertices [0, evaluated_): n per vertex.
  std::vector<double> coordinates_;
  int evaluated_ = 0;
  // Vertices inserted by the last round start at this id; -1 before the first round.
  int round_first_id_ = -1;
  int round_ = 0;
  double orientation_ = 1.0;  // sign of the cage's signed area
  KeyMap edge_errors_;        // midpoint error per edge (< 0: not evaluated)
  KeyMap face_errors_;        // centroid error per triangle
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
  // Cage edges as chains of constraints through their boundary points.
  for (int j = 0; j < n_; ++j) {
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
  while (!queue.empty()) {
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
  for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
    if (options_.include_exterior || f->info().inside_cage == 1) faces.push_back(f);
  }
  return faces;
}

void MeshBuilder::evaluate_new_vertices() {
  const int count = int(position_.size());
  if (!options_.coordinates || evaluated_ == count) return;
  const std::size_t n = std::size_t(n_);
  coordinates_.resize(std::size_t(count) * n);
  const int first = evaluated_;
  parallel_for_blocks(
      std::size_t(first), std::size_t(count), 512, [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
          options_.coordinates(position_[v], std::span<double>(coordinates_.data() + v * n, n));
        }
      });
  evaluated_ = count;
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

// One round of the a-posteriori check: every domain triangle whose edges are too long, or
// whose coordinate interpolation error Σ_i |c_i − I_h c_i| exceeds the tolerance at an edge
// midpoint or its centroid (MATH.md §4.2), gets edges split at their midpoints. Errors are
// evaluated in parallel; points are inserted serially in face order (deterministic).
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

bool MeshBuilder::refine_round() {
  ++round_;
  std::vector<FaceHandle> faces;
  if (round_first_id_ < 0) {
    classify_faces();
    faces = domain_faces();
  } else {
    faces = faces_around(round_first_id_);
  }
  round_first_id_ = int(position_.size());
  const bool check = checks_coordinates();
  if (check && round_ == 1) {
    // Each face adds about 1.5 edges and one centroid; later rounds add few.
    edge_errors_.reserve(faces.size() * 2);
    face_errors_.reserve(faces.size() + faces.size() / 4);
  }
  const std::size_t n = std::size_t(n_);
  const double tolerance = options_.tolerance;
  const double min_split = 2.0 * std::min(options_.min_spacing, options_.spacing);

  std::vector<std::array<int, 3>> ids(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) {
    for (int i = 0; i < 3; ++i) ids[k][i] = faces[k]->vertex(i)->info().id;
  }

  // Faces the coordinate criterion does not apply to (SizeField::kSmoothReach).
  std::vector<char> checked(faces.size(), 1);
  if (check) {
    for (std::size_t k = 0; k < faces.size(); ++k) {
      const auto& t = ids[k];
      const Vec2 centre = (1.0 / 3.0) * (position_[t[0]] + position_[t[1]] + position_[t[2]]);
      checked[k] = size_->coordinate_check_at(centre);
    }
  }

  std::vector<double> edge_error, face_error;
  // Per checked face: its edges' errors, or −(1 + w) for todo_edges[w] (errors are ≥ 0 or
  // NaN, never negative), and its centroid error; read by the decisions without looking the
  // caches up again.
  std::vector<std::array<double, 3>> face_edge_error;
  std::vector<double> face_centroid_error;
  if (check) {
    evaluate_new_vertices();
    std::vector<std::pair<int, int>> todo_edges;
    std::vector<std::size_t> todo_faces;
    face_edge_error.resize(faces.size());
    face_centroid_error.assign(faces.size(), -1.0);
    for (std::size_t k = 0; k < faces.size(); ++k) {
      if (!checked[k]) continue;
      const auto& t = ids[k];
      for (int i = 0; i < 3; ++i) {
        const int a = t[(i + 1) % 3], b = t[(i + 2) % 3];
        double* e = edge_errors_.find_or_insert(edge_key(a, b), -2.0);
        if (*e == -2.0) {
          // Queued: −3 − w until the write-back below.
          *e = -3.0 - double(todo_edges.size());
          todo_edges.push_back({a, b});
        }
        face_edge_error[k][i] = *e <= -3.0 ? *e + 2.0 : *e;
      }
      const std::uint64_t key = face_key(t[0], t[1], t[2]);
      const double centroid = key == 0 ? -1.0 : *face_errors_.find_or_insert(key, -1.0);
      if (centroid < 0.0) {
        todo_faces.push_back(k);
      } else {
        face_centroid_error[k] = centroid;
      }
    }
    // Σ_i |c_i(p) − Σ_k λ_k c_i(p_k)| at p = Σ_k λ_k p_k.
    auto error_at = [&](const int* v, const double* l, int count, std::vector<double>& scratch) {
      Vec2 p{0.0, 0.0};
      for (int k = 0; k < count; ++k) p += l[k] * position_[v[k]];
      options_.coordinates(p, std::span<double>(scratch));
      double error = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        double interpolated = 0.0;
        for (int k = 0; k < count; ++k) interpolated += l[k] * coordinates_[v[k] * n + i];
        error += std::abs(scratch[i] - interpolated);
      }
      return error;
    };
    edge_error.resize(todo_edges.size());
    face_error.resize(todo_faces.size());
    const std::size_t edges = todo_edges.size();
    parallel_for_blocks(0, edges + todo_faces.size(), 256, [&](std::size_t begin, std::size_t end) {
      std::vector<double> scratch(n);
      static constexpr double kHalf[2] = {0.5, 0.5};
      static constexpr double kThird[3] = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
      for (std::size_t w = begin; w < end; ++w) {
        if (w < edges) {
          const int v[2] = {todo_edges[w].first, todo_edges[w].second};
          edge_error[w] = error_at(v, kHalf, 2, scratch);
        } else {
          const auto& t = ids[todo_faces[w - edges]];
          face_error[w - edges] = error_at(t.data(), kThird, 3, scratch);
        }
      }
    });
    for (std::size_t w = 0; w < edges; ++w) {
      *edge_errors_.find_or_insert(edge_key(todo_edges[w].first, todo_edges[w].second), 0.0) =
          edge_error[w];
    }
    for (std::size_t w = 0; w < todo_faces.size(); ++w) {
      const auto& t = ids[todo_faces[w]];
      const std::uint64_t key = face_key(t[0], t[1], t[2]);
      if (key != 0) *face_errors_.find_or_insert(key, 0.0) = face_error[w];
    }
    for (std::size_t w = 0; w < todo_faces.size(); ++w) {
      face_centroid_error[todo_faces[w]] = face_error[w];
    }
    for (std::size_t k = 0; k < faces.size(); ++k) {
      if (!checked[k]) continue;
      for (double& e : face_edge_error[k]) {
        if (e < 0.0) e = edge_error[std::size_t(-1.0 - e)];
      }
    }
  }

  // Decide the splits, in face order.
  std::vector<std::pair<int, int>> splits;
  KeyMap chosen;
  auto choose = [&](int a, int b) {
    double* c = chosen.find_or_insert(edge_key(a, b), 0.0);
    if (*c == 0.0) {
      *c = 1.0;
      splits.push_back({a, b});
    }
  };
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const auto& t = ids[k];
    double len[3];
    int longest = 0;
    for (int i = 0; i < 3; ++i) {
      len[i] = length(position_[t[(i + 1) % 3]] - position_[t[(i + 2) % 3]]);
      if (len[i] > len[longest]) longest = i;
    }
    bool split_any = false;
    for (int i = 0; i < 3; ++i) {
      if (len[i] > options_.spacing) {
        choose(t[(i + 1) % 3], t[(i + 2) % 3]);
        split_any = true;
      }
    }
    if (!check || !checked[k] || split_any) continue;
    bool fails = false;
    for (int i = 0; i < 3; ++i) {
      const int a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      if (face_edge_error[k][i] > tolerance) {
        fails = true;
        if (len[i] > min_split) {
          choose(a, b);
          split_any = true;
        }
      }
    }
    if (!fails) fails = face_centroid_error[k] > tolerance;
    if (fails && !split_any && len[longest] > min_split) {
      choose(t[(longest + 1) % 3], t[(longest + 2) % 3]);
    }
  }
  if (splits.empty()) return false;

  for (const auto& [a, b] : splits) {
    const VertexHandle va = handle_[a], vb = handle_[b];
    FaceHandle f;
    int i = 0;
    const Vec2 mid = 0.5 * (position_[a] + position_[b]);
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
      Vec2 p = mid;
      // Sides of the domain rectangle: exactly on them.
      if (position_[a].x == position_[b].x) p.x = position_[a].x;
      if (position_[a].y == position_[b].y) p.y = position_[a].y;
      insert_point(p, {}, Triangulation::FACE, f, 0, false);
    }
  }
  return true;
}

// ---- Output ----------------------------------------------------------------------------------

// Interleaves the bits of two 16-bit numbers (a Morton / Z-order key).
std::uint32_t morton_key(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xFFFF;
    v = (v | (v << 8)) & 0x00FF00FF;
    v = (v | (v << 4)) & 0x0F0F0F0F;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

// Renumbers vertices (after the n cage vertices) and triangles in Z-order of their positions:
// per frame, neighbouring triangles are then read from neighbouring memory, which keeps
// rasterization and sampling in cache.
void reorder_spatially(RestMesh& mesh, int n) {
  const auto [lo, hi] = bounding_box(mesh.vertices);
  const double sx = 65535.0 / std::max(hi.x - lo.x, 1e-300);
  const double sy = 65535.0 / std::max(hi.y - lo.y, 1e-300);
  auto key_of = [&](Vec2 p) {
    return morton_key(std::uint32_t((p.x - lo.x) * sx), std::uint32_t((p.y - lo.y) * sy));
  };

  const std::size_t vertex_count = mesh.vertices.size();
  std::vector<int> order(vertex_count);
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::uint32_t> vertex_keys(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) vertex_keys[v] = key_of(mesh.vertices[v]);
  std::stable_sort(order.begin() + n, order.end(),
                   [&](int a, int b) { return vertex_keys[a] < vertex_keys[b]; });
  std::vector<int> new_index(vertex_count);
  std::vector<Vec2> vertices(vertex_count);
  std::vector<CageLocation> locations(vertex_count);
  for (std::size_t k = 0; k < vertex_count; ++k) {
    new_index[order[k]] = int(k);
    vertices[k] = mesh.vertices[order[k]];
    locations[k] = mesh.cage_location[order[k]];
  }
  mesh.vertices = std::move(vertices);
  mesh.cage_location = std::move(locations);

  const std::size_t triangle_count = mesh.triangles.size();
  std::vector<std::uint32_t> triangle_keys(triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    auto& tri = mesh.triangles[t];
    for (int& v : tri) v = new_index[v];
    triangle_keys[t] = key_of(
        (1.0 / 3.0) * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]));
  }
  std::vector<int> triangle_order(triangle_count);
  std::iota(triangle_order.begin(), triangle_order.end(), 0);
  std::stable_sort(triangle_order.begin(), triangle_order.end(),
                   [&](int a, int b) { return triangle_keys[a] < triangle_keys[b]; });
  std::vector<std::array<int, 3>> triangles(triangle_count);
  std::vector<bool> inside(triangle_count);
  for (std::size_t k = 0; k < triangle_count; ++k) {
    triangles[k] = mesh.triangles[triangle_order[k]];
    inside[k] = mesh.inside_cage[triangle_order[k]];
  }
  mesh.triangles = std::move(triangles);
  mesh.inside_cage = std::move(inside);
}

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
  reorder_spatially(mesh, n_);
  return mesh;
}

RestMesh MeshBuilder::build() {
  lo_ = hi_ = cage_[0];
  for (Vec2 v : cage_) {
    lo_ = {std::min(lo_.x, v.x), std::min(lo_.y, v.y)};
    hi_ = {std::max(hi_.x, v.x), std::max(hi_.y, v.y)};
  }
  if (options_.include_exterior) {
    lo_ = {std::min({lo_.x, options_.domain_min.x, options_.domain_max.x}),
           std::min({lo_.y, options_.domain_min.y, options_.domain_max.y})};
    hi_ = {std::max({hi_.x, options_.domain_min.x, options_.domain_max.x}),
           std::max({hi_.y, options_.domain_min.y, options_.domain_max.y})};
  }
  orientation_ = signed_area(cage_) > 0.0 ? 1.0 : -1.0;
  const SizeField size(cage_, options_, lo_, hi_);
  size_ = &size;
  const Seeds seeds = mesh_detail::make_seeds(cage_, options_, lo_, hi_, size);
  position_ = seeds.points;
  location_ = seeds.locations;
  // Address space only (pages are touched as the rounds fill it): refinement rarely more
  // than doubles the seeds, and growing the table by reallocation copied it each time.
  if (checks_coordinates()) {
    coordinates_.reserve(4 * seeds.points.size() * std::size_t(n_));
    advise_huge_pages(coordinates_.data(), coordinates_.capacity() * sizeof(double));
    // The seeds' coordinates do not depend on the triangulation: evaluated (in parallel)
    // while the triangulation is built. The values are the same either way.
    parallel_for(0, 2, [&](std::size_t task) {
      if (task == 0) {
        insert_seeds(seeds);
      } else {
        evaluate_new_vertices();
      }
    });
  } else {
    insert_seeds(seeds);
  }
  // Each round at least halves the failing edges; the bound is only a guard.
  for (int round = 0; round < 64 && refine_round(); ++round) {
  }
  return extract();
}

}  // namespace

RestMesh build_rest_mesh(std::span<const Vec2> cage, const MeshOptions& options) {
  validate(cage, options);
  return MeshBuilder(cage, options).build();
}

}  // namespace morphox

#include "renderer/cache/coordinate_cache.h"

#include "core/cache_file.h"
#include "core/cancel.h"
#include "renderer/deform/green_map.h"
#include "renderer/deform/pose_basis.h"

#include <cmath>
#include <filesystem>
#include <string_view>

namespace morphox {
namespace {

namespace fs = std::filesystem;

// Bump when the file layout or anything the key does not capture changes, such as the mesher
// (2: the size-field mesher; 3: harmonic meshes without the mean value check at sharp vertices;
// 5: meshes refined for the scene's poses, tables of 32-bit floats; 6: pose-basis tables, meshes
// checked through far-field pose maps; 7: lattice seeds within √2 of the size field).
constexpr std::uint32_t kFormatVersion = 7;
constexpr CacheEntryFormat kFormat{{'M', 'O', 'R', 'P', 'H', 'O', 'X', 'C'}, kFormatVersion};

// Everything that determines the mesh and the table, in a canonical byte form.
std::string key_inputs(const CoordinateCacheKey& key) {
  ByteWriter w;
  w.put_string("morphox " MORPHOX_VERSION);
  w.put(kFormatVersion);
  w.put(std::uint64_t(key.rest_cage.size()));
  for (const Vec2& v : key.rest_cage) {
    w.put(v.x);
    w.put(v.y);
  }
  const MeshOptions& m = *key.mesh;
  w.put(m.spacing);
  w.put(m.tolerance);
  w.put(m.map_tolerance);
  w.put(m.min_spacing);
  w.put(std::uint8_t(m.include_exterior));
  for (const Vec2& corner : {m.domain_min, m.domain_max}) {
    w.put(corner.x);
    w.put(corner.y);
  }
  w.put(std::uint8_t(bool(m.coordinates)));
  w.put(std::uint8_t(m.refine_a_posteriori));
  w.put(std::uint8_t(m.grade_singular_vertices));
  w.put(std::uint8_t(m.check_sharp_vertices));
  w.put(std::uint64_t(m.poses.size()));
  for (const Pose& pose : m.poses) w.put_vector(pose);
  const CoordinateOptions& c = *key.coordinates;
  w.put(std::int32_t(c.method));
  // A pose-basis table holds the map of these directions.
  w.put(std::uint8_t(c.basis.has_value()));
  if (c.basis) w.put_vector(c.basis->directions);
  std::vector<std::int32_t> open_edges(c.green_open_edges.begin(), c.green_open_edges.end());
  w.put_vector(open_edges);
  return std::move(w.bytes());
}

std::string payload(const RestMesh& mesh, const CoordinateTable& table,
                    const std::atomic<bool>* cancel) {
  ByteWriter w(cancel);
  // Every vector with its u64 length; CageLocation as i32 + f64.
  w.reserve(128 + mesh.vertices.size() * sizeof(Vec2) +
            mesh.triangles.size() * (sizeof(mesh.triangles[0]) + 1) +
            mesh.cage_location.size() * 12 +
            (table.phi.size() + table.psi.size() + table.basis_maps.size()) * sizeof(float) +
            table.green_branches.size() * 4 +
            (table.basis ? table.basis->directions.size() * sizeof(double) : 0));
  w.put_vector(mesh.vertices);
  w.put_vector(mesh.triangles);
  // Field by field: CageLocation has padding, whose bytes would make equal entries differ.
  w.put(std::uint64_t(mesh.cage_location.size()));
  for (const CageLocation& c : mesh.cage_location) {
    w.put(std::int32_t(c.edge));
    w.put(c.t);
  }
  std::vector<std::uint8_t> inside(mesh.inside_cage.begin(), mesh.inside_cage.end());
  w.put_vector(inside);
  w.put(std::int32_t(table.method));
  w.put(std::uint64_t(table.point_count));
  w.put(std::uint64_t(table.cage_size));
  w.put_vector(table.phi);
  w.put_vector(table.psi);
  std::vector<std::int32_t> branches(table.green_branches.begin(), table.green_branches.end());
  w.put_vector(branches);
  w.put(std::uint8_t(table.basis.has_value()));
  if (table.basis) {
    w.put(std::uint8_t(table.basis->remove_affine));
    w.put_vector(table.basis->directions);
    w.put_vector(table.basis_maps);
  }
  return std::move(w.bytes());
}

bool read_payload(std::string_view bytes, RestMesh& mesh, CoordinateTable& table,
                  const std::atomic<bool>* cancel) {
  ByteReader r(bytes, cancel);
  std::vector<std::uint8_t> inside;
  std::int32_t method = 0;
  std::uint64_t points = 0, cage_size = 0;
  RestMesh m;
  CoordinateTable t;
  std::uint64_t locations = 0;
  if (!r.get_vector(m.vertices) || !r.get_vector(m.triangles) || !r.get(locations) ||
      locations > bytes.size()) {
    return false;
  }
  m.cage_location.resize(locations);
  for (CageLocation& c : m.cage_location) {
    std::int32_t edge = 0;
    if (!r.get(edge) || !r.get(c.t)) return false;
    c.edge = edge;
  }
  std::vector<std::int32_t> branches;
  std::uint8_t has_basis = 0;
  if (!r.get_vector(inside) || !r.get(method) || !r.get(points) || !r.get(cage_size) ||
      !r.get_vector(t.phi) || !r.get_vector(t.psi) || !r.get_vector(branches) ||
      !r.get(has_basis) || has_basis > 1) {
    return false;
  }
  t.green_branches.assign(branches.begin(), branches.end());
  if (has_basis) {
    PoseBasis basis;
    std::uint8_t remove_affine = 0;
    if (!r.get(remove_affine) || remove_affine > 1 || !r.get_vector(basis.directions) ||
        !r.get_vector(t.basis_maps)) {
      return false;
    }
    basis.cage_size = cage_size;
    basis.remove_affine = remove_affine == 1;
    if (cage_size == 0 || basis.directions.size() % (2 * cage_size) != 0 ||
        t.basis_maps.size() != points * 2 * basis.dimension()) {
      return false;
    }
    t.basis = std::move(basis);
  }
  if (!r.at_end()) return false;
  t.method = CoordinateMethod(method);
  t.points = m.vertices;
  t.point_count = points;
  t.cage_size = cage_size;
  m.inside_cage.assign(inside.begin(), inside.end());
  // Shapes must agree, or the renderer would index out of bounds.
  const std::size_t coordinates = t.basis ? 0 : points * cage_size;
  if (t.phi.size() != coordinates || (!t.psi.empty() && t.psi.size() != t.phi.size()) ||
      points != m.vertices.size() || m.inside_cage.size() != m.triangles.size() ||
      (!t.green_branches.empty() && t.green_branches.size() != points)) {
    return false;
  }
  for (const auto& tri : m.triangles) {
    for (int v : tri) {
      if (v < 0 || std::size_t(v) >= m.vertices.size()) return false;
    }
  }
  mesh = std::move(m);
  table = std::move(t);
  return true;
}

// What an entry must satisfy beyond its checksum before the renderer may use it: the table
// belongs to the key's method and cage, every vertex and coordinate is finite, and every
// index stays in bounds. An entry failing this is corrupt (written by a faulty program, or
// altered with its checksum recomputed).
bool fits_key(const CoordinateCacheKey& key, const RestMesh& mesh, const CoordinateTable& table,
              const std::atomic<bool>* cancel) {
  const std::span<const Vec2> cage = key.rest_cage;
  const std::size_t n = cage.size();
  if (table.method != key.coordinates->method || table.cage_size != n || mesh.vertices.size() < n ||
      mesh.cage_location.size() != mesh.vertices.size()) {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (mesh.vertices[i].x != cage[i].x || mesh.vertices[i].y != cage[i].y) {
      return false;  // the first vertices are the rest cage, exactly (rest_mesh.h)
    }
  }
  for (const Vec2& v : mesh.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) return false;
  }
  for (const CageLocation& c : mesh.cage_location) {
    if (c.edge < -1 || c.edge >= int(n) || !std::isfinite(c.t)) return false;
  }
  // The table's form is the key's: a pose-basis table of the key's basis (stored in full in
  // both), or a coordinate table when the key has none. A table of other directions would
  // decompose poses into maps it does not hold.
  const std::optional<PoseBasis>& basis = key.coordinates->basis;
  if (basis.has_value() != table.basis.has_value()) return false;
  if (basis && (table.basis->remove_affine != basis->remove_affine ||
                table.basis->directions != basis->directions)) {
    return false;
  }
  // Polled per few million values: a table can hold a billion.
  constexpr std::size_t kPollValues = std::size_t(1) << 22;
  for (const std::vector<float>* values : {&table.phi, &table.psi, &table.basis_maps}) {
    for (std::size_t k = 0; k < values->size(); ++k) {
      if (k % kPollValues == 0) throw_if_cancelled(cancel);
      if (!std::isfinite((*values)[k])) return false;
    }
  }
  if (table.basis) {
    for (double v : table.basis->directions) {
      if (!std::isfinite(v)) return false;
    }
  }
  // Green: an entry of the branch table must be a branch (green_map.h).
  for (int branch : table.green_branches) {
    if (branch < kGreenNotDrawn || branch >= int(n)) return false;
  }
  return true;
}

}  // namespace

const char* cache_lookup_name(CacheLookup lookup) {
  switch (lookup) {
    case CacheLookup::hit:
      return "hit";
    case CacheLookup::missing:
      return "missing";
    case CacheLookup::mismatch:
      return "mismatch";
    case CacheLookup::corrupt:
      return "corrupt";
  }
  return "?";
}

std::string coordinate_cache_file_name(const CoordinateCacheKey& key) {
  return "coords-" + hex16(fnv1a(key_inputs(key))) + ".mxc";
}

bool load_cached_coordinates(CoordinateCache& cache, const CoordinateCacheKey& key_of_scene,
                             RestMesh& mesh, CoordinateTable& table,
                             const std::atomic<bool>* cancel) {
  const fs::path file = fs::path(cache.dir) / coordinate_cache_file_name(key_of_scene);
  std::string bytes;
  cache.lookup = read_cache_file(file, bytes, cancel);
  if (cache.lookup != CacheLookup::hit) return false;
  cache.lookup = read_coordinate_cache_entry(bytes, key_of_scene, mesh, table, cancel);
  return cache.lookup == CacheLookup::hit;
}

CacheLookup read_coordinate_cache_entry(std::string_view file_bytes,
                                        const CoordinateCacheKey& key_of_scene, RestMesh& mesh,
                                        CoordinateTable& table, const std::atomic<bool>* cancel) {
  std::string_view body;
  const CacheLookup lookup =
      parse_cache_entry(file_bytes, kFormat, key_inputs(key_of_scene), body, cancel);
  if (lookup != CacheLookup::hit) return lookup;
  RestMesh loaded_mesh;
  CoordinateTable loaded_table;
  throw_if_cancelled(cancel);
  if (!read_payload(body, loaded_mesh, loaded_table, cancel) ||
      !fits_key(key_of_scene, loaded_mesh, loaded_table, cancel)) {
    return CacheLookup::corrupt;
  }
  mesh = std::move(loaded_mesh);
  table = std::move(loaded_table);
  return CacheLookup::hit;
}

void store_cached_coordinates(CoordinateCache& cache, const CoordinateCacheKey& key,
                              const RestMesh& mesh, const CoordinateTable& table,
                              const std::atomic<bool>* cancel) {
  cache.stored = false;
  try {
    const fs::path file = fs::path(cache.dir) / coordinate_cache_file_name(key);
    throw_if_cancelled(cancel);
    const std::string entry =
        cache_entry_bytes(kFormat, key_inputs(key), payload(mesh, table, cancel), cancel);
    cache.store_error = write_cache_entry(file, entry, cancel);
    cache.stored = cache.store_error.empty();
  } catch (const Cancelled&) {
    throw;                             // not a failure of the cache: the caller stops
  } catch (const std::exception& e) {  // e.g. no memory for the entry's bytes: skip the store
    cache.store_error = "cannot store an entry in '" + cache.dir + "': " + e.what();
  }
}

}  // namespace morphox

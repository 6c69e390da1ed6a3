#include "renderer/cache/coordinate_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <string_view>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

Scene cached_scene() {
  Scene scene = testing::make_scene({{6, 5}, {40, 8}, {36, 30}, {20, 20}, {8, 34}});
  scene.coordinates.mesh.spacing = 6.0;
  return scene;
}

// The cached scene as a Green partial cage: open edge 1 (40, 8) → (36, 30) faces the image's
// right border, so the region beyond it is drawn too.
Scene green_cached_scene(std::vector<int> open_edges = {1}) {
  Scene scene = cached_scene();
  scene.coordinates.method = CoordinateMethod::green;
  scene.coordinates.exterior = Exterior::clear;
  scene.coordinates.green.open_edges = std::move(open_edges);
  return scene;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

void expect_same(const PreparedScene& a, const PreparedScene& b) {
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) {
    EXPECT_EQ(a.mesh.vertices[i].x, b.mesh.vertices[i].x);
    EXPECT_EQ(a.mesh.vertices[i].y, b.mesh.vertices[i].y);
  }
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.mesh.inside_cage, b.mesh.inside_cage);
  ASSERT_EQ(a.mesh.cage_location.size(), b.mesh.cage_location.size());
  for (std::size_t i = 0; i < a.mesh.cage_location.size(); ++i) {
    EXPECT_EQ(a.mesh.cage_location[i].edge, b.mesh.cage_location[i].edge);
    EXPECT_EQ(a.mesh.cage_location[i].t, b.mesh.cage_location[i].t);
  }
  EXPECT_EQ(a.table.method, b.table.method);
  EXPECT_EQ(a.table.point_count, b.table.point_count);
  EXPECT_EQ(a.table.cage_size, b.table.cage_size);
  EXPECT_EQ(a.table.phi, b.table.phi);  // bit-exact: the cache stores raw values
  EXPECT_EQ(a.table.psi, b.table.psi);
  EXPECT_EQ(a.table.green_branches, b.table.green_branches);
  ASSERT_EQ(a.table.basis.has_value(), b.table.basis.has_value());
  if (a.table.basis) {
    EXPECT_EQ(a.table.basis->directions, b.table.basis->directions);
    EXPECT_EQ(a.table.basis->remove_affine, b.table.basis->remove_affine);
  }
  EXPECT_EQ(a.table.basis_maps, b.table.basis_maps);
}

// The single entry in the cache folder.
std::filesystem::path only_entry(const TempDir& dir) {
  std::vector<std::filesystem::path> entries;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "cache")) {
    entries.push_back(e.path());
  }
  EXPECT_EQ(entries.size(), 1u);  // no temp files left either
  return entries.empty() ? std::filesystem::path() : entries.front();
}

TEST(CoordinateCache, MissStoresAndTheNextPrepareHitsWithIdenticalData) {
  TempDir dir;
  const Scene scene = cached_scene();
  const PreparedScene built = prepare_scene(scene, testing::pattern_image(48, 40));

  CoordinateCache first;
  first.dir = dir.file("cache");
  const PreparedScene stored = prepare_scene(scene, testing::pattern_image(48, 40), &first);
  EXPECT_EQ(first.lookup, CacheLookup::missing);
  EXPECT_TRUE(first.stored) << first.store_error;
  expect_same(built, stored);
  EXPECT_EQ(only_entry(dir).filename().string(), cache_file_name_for(scene, 48, 40));

  CoordinateCache second;
  second.dir = dir.file("cache");
  const PreparedScene loaded = prepare_scene(scene, testing::pattern_image(48, 40), &second);
  EXPECT_EQ(second.lookup, CacheLookup::hit);
  EXPECT_FALSE(second.stored);
  expect_same(built, loaded);
}

// A prepare cancelled while it stores its entry leaves the folder as it was (no entry, no temp
// file), and one cancelled while loading stops in the load: the entry is never left partial
// under its name, and the next prepare stores and hits as usual.
TEST(CoordinateCache, CancellingWhileStoringOrLoadingLeavesTheCacheValid) {
  TempDir dir;
  const Scene scene = cached_scene();
  std::atomic<bool> cancel{false};
  CoordinateCache cache;
  cache.dir = dir.file("cache");
  PrepareControl control;
  control.cache = &cache;
  control.cancel = &cancel;
  control.on_step = [&](std::string_view step) {
    if (step == "coordinate cache store") cancel = true;
  };
  EXPECT_THROW(prepare_scene(scene, testing::pattern_image(48, 40), control), Cancelled);
  EXPECT_TRUE(testing::files_in(dir.path() / "cache").empty());

  cancel = false;
  control.on_step = {};
  const PreparedScene stored = prepare_scene(scene, testing::pattern_image(48, 40), control);
  EXPECT_TRUE(cache.stored) << cache.store_error;
  const std::filesystem::path entry = only_entry(dir);
  const std::string bytes = read_bytes(entry);
  cancel = true;
  const RenderPlan plan = plan_render(scene, {48, 40}, 0);
  RestMesh mesh;
  CoordinateTable table;
  EXPECT_THROW(load_cached_coordinates(cache, plan.cache_key(), mesh, table, &cancel), Cancelled);
  EXPECT_TRUE(mesh.vertices.empty());
  EXPECT_EQ(read_bytes(entry), bytes);
  cancel = false;
  const PreparedScene loaded = prepare_scene(scene, testing::pattern_image(48, 40), control);
  EXPECT_EQ(cache.lookup, CacheLookup::hit);
  expect_same(stored, loaded);
}

TEST(CoordinateCache, KeyCoversEverythingThatShapesTheMeshAndTable) {
  const Scene scene = cached_scene();
  const std::string base = cache_file_name_for(scene, 48, 40);
  EXPECT_EQ(cache_file_name_for(scene, 48, 40), base);  // deterministic
  EXPECT_NE(cache_file_name_for(scene, 49, 40), base);
  std::vector<Scene> variants(6, scene);
  variants[0].cage[2].x += 1e-9;
  variants[1].coordinates.method = CoordinateMethod::green;
  variants[2].coordinates.exterior = Exterior::clear;
  variants[3].coordinates.mesh.spacing = 5.0;
  variants[4].coordinates.mesh.tolerance = 1e-3;
  variants[5].coordinates.green.open_edges = {1};
  for (const Scene& v : variants) EXPECT_NE(cache_file_name_for(v, 48, 40), base);
  // What only affects frames (timeline, sampling, output) leaves the key alone.
  Scene frames_only = scene;
  frames_only.sampling.filter = Filter::nearest;
  frames_only.timeline.frames = {1, 2, 3};
  frames_only.output.path = "elsewhere.####.exr";
  EXPECT_EQ(cache_file_name_for(frames_only, 48, 40), base);
}

// The key is the options prepare hands to build_rest_mesh and build_coordinates, each of them.
TEST(CoordinateCache, KeyHashesEveryOptionPrepareHandsDown) {
  Scene scene = cached_scene();
  Key last;
  last.frame = 4;
  last.pose.base = PoseSpec::Base::vertices;
  last.pose.vertices = {{8, 4}, {42, 10}, {34, 31}, {21, 18}, {9, 33}};
  scene.timeline.keys = {Key{}, last};
  const RenderPlan plan = plan_render(scene, {48, 40}, 0);
  ASSERT_FALSE(plan.mesh.poses.empty());  // refined for the key poses
  ASSERT_TRUE(plan.coordinates.basis);    // a pose-basis table
  const std::string base = coordinate_cache_file_name(plan.cache_key());
  EXPECT_EQ(base, cache_file_name_for(scene, 48, 40));
  auto name_with = [&](auto&& change) {
    RenderPlan changed = plan;
    change(changed.mesh, changed.coordinates);
    return coordinate_cache_file_name(changed.cache_key());
  };
  using M = MeshOptions&;
  using C = CoordinateOptions&;
  const std::vector<std::string> names = {
      name_with([](M m, C) { m.spacing *= 2; }),
      name_with([](M m, C) { m.tolerance *= 2; }),
      name_with([](M m, C) { m.map_tolerance *= 2; }),
      name_with([](M m, C) { m.min_spacing *= 2; }),
      name_with([](M m, C) { m.include_exterior = !m.include_exterior; }),
      name_with([](M m, C) { m.domain_min.x -= 1; }),
      name_with([](M m, C) { m.domain_max.y += 1; }),
      name_with([](M m, C) { m.refine_a_posteriori = !m.refine_a_posteriori; }),
      name_with([](M m, C) { m.grade_singular_vertices = !m.grade_singular_vertices; }),
      name_with([](M m, C) { m.check_sharp_vertices = !m.check_sharp_vertices; }),
      name_with([](M m, C) { m.poses.front()[0].x += 1e-9; }),
      name_with([](M m, C) { m.poses.pop_back(); }),
      name_with([](M, C c) { c.method = CoordinateMethod::harmonic; }),
      name_with([](M, C c) { c.green_open_edges = {2}; }),
      name_with([](M, C c) { c.basis.reset(); }),
  };
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_NE(names[i], base) << i;
  // The vertex budget only stops a build: it is not part of the key.
  EXPECT_EQ(name_with([](M m, C) { m.max_vertices = 1000; }), base);
}

TEST(CoordinateCache, GreenPartialCageFromTheCacheRendersIdenticalFrames) {
  TempDir dir;
  const Scene scene = green_cached_scene();
  const Image source = testing::pattern_image(48, 40);
  const PreparedScene built = prepare_scene(scene, source);
  ASSERT_EQ(built.table.method, CoordinateMethod::green);
  ASSERT_EQ(built.table.psi.size(), built.table.phi.size());  // ψ is part of what is cached
  ASSERT_FALSE(built.drawn_triangles.empty());

  CoordinateCache first;
  first.dir = dir.file("cache");
  const PreparedScene stored = prepare_scene(scene, source, &first);
  ASSERT_EQ(first.lookup, CacheLookup::missing);
  ASSERT_TRUE(first.stored) << first.store_error;
  CoordinateCache second;
  second.dir = dir.file("cache");
  const PreparedScene loaded = prepare_scene(scene, source, &second);
  ASSERT_EQ(second.lookup, CacheLookup::hit);
  expect_same(built, loaded);
  EXPECT_EQ(loaded.drawn_triangles, built.drawn_triangles);

  // A pose that bends the open edge and moves the closed ones: every ψ term matters.
  Pose pose = scene.cage;
  pose[1] += Vec2{3, -2};
  pose[2] += Vec2{4, 3};
  pose[4] += Vec2{-2, 1};
  const Image reference = render_pose(built, pose);
  const Image cached = render_pose(loaded, pose);
  ASSERT_EQ(cached.width(), reference.width());
  ASSERT_EQ(cached.height(), reference.height());
  EXPECT_TRUE(std::ranges::equal(cached.pixels(), reference.pixels()));  // bit for bit
  // The region beyond the open edge is drawn (the render is not trivially empty there).
  EXPECT_GT(reference.at(44, 18)[3], 0.0f);
}

TEST(CoordinateCache, KeySeparatesGreenFromMeanValueAndEachSetOfOpenEdges) {
  const std::vector<Scene> scenes = {cached_scene(), green_cached_scene({}),
                                     green_cached_scene({1}), green_cached_scene({2}),
                                     green_cached_scene({1, 2})};
  for (std::size_t a = 0; a < scenes.size(); ++a) {
    for (std::size_t b = a + 1; b < scenes.size(); ++b) {
      EXPECT_NE(cache_file_name_for(scenes[a], 48, 40), cache_file_name_for(scenes[b], 48, 40))
          << a << " vs " << b;
    }
  }
  // Through prepare_scene: a green entry is never served to the mean-value scene or to other
  // open edges, even under their names (as a hash collision would put it).
  for (const std::size_t other : {std::size_t(0), std::size_t(3), std::size_t(4)}) {
    TempDir dir;
    CoordinateCache store;
    store.dir = dir.file("cache");
    prepare_scene(scenes[2], testing::pattern_image(48, 40), &store);
    ASSERT_TRUE(store.stored) << store.store_error;
    std::filesystem::rename(only_entry(dir),
                            dir.path() / "cache" / cache_file_name_for(scenes[other], 48, 40));
    CoordinateCache lookup;
    lookup.dir = dir.file("cache");
    const PreparedScene prepared =
        prepare_scene(scenes[other], testing::pattern_image(48, 40), &lookup);
    EXPECT_EQ(lookup.lookup, CacheLookup::mismatch) << other;
    expect_same(prepare_scene(scenes[other], testing::pattern_image(48, 40)), prepared);
  }
}

TEST(CoordinateCache, CorruptEntriesAreIgnoredAndRebuilt) {
  TempDir dir;
  const Scene scene = cached_scene();
  const PreparedScene built = prepare_scene(scene, testing::pattern_image(48, 40));
  CoordinateCache cache;
  cache.dir = dir.file("cache");
  prepare_scene(scene, testing::pattern_image(48, 40), &cache);
  const std::filesystem::path entry = only_entry(dir);
  const std::string good = read_bytes(entry);

  // A flipped byte deep in the payload, a truncated file, an empty file, garbage.
  std::string flipped = good;
  flipped[flipped.size() - 9] ^= 0x40;
  for (const std::string& bad : {flipped, good.substr(0, good.size() / 2), std::string(),
                                 std::string("not a cache file at all")}) {
    write_bytes(entry, bad);
    CoordinateCache again;
    again.dir = dir.file("cache");
    const PreparedScene rebuilt = prepare_scene(scene, testing::pattern_image(48, 40), &again);
    EXPECT_EQ(again.lookup, CacheLookup::corrupt) << bad.size();
    EXPECT_TRUE(again.stored);  // replaced by a good entry
    expect_same(built, rebuilt);
    EXPECT_TRUE(read_bytes(entry) == good)
        << "entry not restored after a " << bad.size() << "-byte file";
  }
}

// The entry layout (coordinate_cache.cpp): magic, version, byte order, key (u64 length +
// bytes), FNV-1a checksum of the body, body (u64 length + bytes). Replaces the body's last
// double before its final u64 (for a mean value table: the last φ, before the empty ψ's count)
// with `value` and recomputes the checksum, as a faulty writer or a hand edit would.
// The entry with the table's last float (the last of basis_maps in a pose-basis table, the last
// of a mean value table's phi, which the empty psi and branch lists and the form flag follow:
// 8 + 8 + 1 bytes) replaced by `value`, and the checksum made to match.
std::string with_checksum(std::string entry);

std::string with_last_coordinate(std::string entry, float value, bool basis) {
  const std::size_t trailing = basis ? 0 : 17;
  std::memcpy(entry.data() + entry.size() - trailing - sizeof value, &value, sizeof value);
  return with_checksum(std::move(entry));
}

// The entry with its checksum recomputed for its payload, as a writer that computed a bad
// table would store it.
std::string with_checksum(std::string entry) {
  std::uint64_t key_size = 0;
  std::memcpy(&key_size, entry.data() + 16, 8);
  const std::size_t checksum_at = 24 + key_size, body_at = checksum_at + 16;
  std::uint64_t hash = 1469598103934665603ull;
  for (std::size_t i = body_at; i < entry.size(); ++i) {
    hash ^= static_cast<unsigned char>(entry[i]);
    hash *= 1099511628211ull;
  }
  std::memcpy(entry.data() + checksum_at, &hash, 8);
  return entry;
}

// Checksums catch accidents, not a writer that computed a bad table: an entry must also fit
// the scene (finite values, indices and shapes in bounds) before it is used.
// The cached scene animated by `poses` (keys at frames 2, 3, …).
Scene keyed_cached_scene(const std::vector<Pose>& poses) {
  Scene scene = cached_scene();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Key key;
    key.frame = int(k) + 2;
    key.pose.base = PoseSpec::Base::vertices;
    key.pose.vertices = poses[k];
    scene.timeline.keys.push_back(key);
  }
  return scene;
}

// Both table forms: one bent key (a pose-basis table of one direction) and three independent
// ones (a coordinate table: 2 · 3 directions exceed the 5 cage vertices).
TEST(CoordinateCache, AnEntryWithAValidChecksumButANonFiniteCoordinateIsNotUsed) {
  const Pose bend = {{6, 5}, {40, 8}, {30, 32}, {20, 20}, {8, 34}};
  const Pose lift = {{6, 5}, {40, 8}, {36, 30}, {20, 14}, {8, 34}};
  const Pose push = {{9, 5}, {40, 8}, {36, 30}, {20, 20}, {8, 34}};
  for (const Scene& scene : {keyed_cached_scene({bend}), keyed_cached_scene({bend, lift, push})}) {
    TempDir dir;
    CoordinateCache cache;
    cache.dir = dir.file("cache");
    const PreparedScene built = prepare_scene(scene, testing::pattern_image(48, 40), &cache);
    const bool basis = built.table.basis.has_value();
    EXPECT_EQ(basis, scene.timeline.keys.size() == 1);
    const std::vector<float>& values = basis ? built.table.basis_maps : built.table.phi;
    ASSERT_FALSE(values.empty());
    const std::filesystem::path entry = only_entry(dir);
    const std::string good = read_bytes(entry);
    // The edit itself is sound: the same value back gives a hit.
    write_bytes(entry, with_last_coordinate(good, values.back(), basis));
    EXPECT_EQ(with_last_coordinate(good, values.back(), basis), good);
    CoordinateCache same;
    same.dir = cache.dir;
    prepare_scene(scene, testing::pattern_image(48, 40), &same);
    EXPECT_EQ(same.lookup, CacheLookup::hit);

    write_bytes(entry, with_last_coordinate(good, std::numeric_limits<float>::quiet_NaN(), basis));
    CoordinateCache again;
    again.dir = cache.dir;
    const PreparedScene rebuilt = prepare_scene(scene, testing::pattern_image(48, 40), &again);
    EXPECT_EQ(again.lookup, CacheLookup::corrupt);
    expect_same(built, rebuilt);
  }
}

// fuzz_coordinate_cache: a pose-basis entry whose stored basis (its remove_affine flag, a
// direction) is not the one in its key was used, its maps read as those of other directions.
TEST(CoordinateCache, AnEntryWhosePoseBasisIsNotItsKeysIsNotUsed) {
  const Scene scene = keyed_cached_scene({{{6, 5}, {40, 8}, {30, 32}, {20, 20}, {8, 34}}});
  TempDir dir;
  CoordinateCache cache;
  cache.dir = dir.file("cache");
  const PreparedScene built = prepare_scene(scene, testing::pattern_image(48, 40), &cache);
  ASSERT_TRUE(built.table.basis.has_value());
  const std::filesystem::path entry = only_entry(dir);
  const std::string good = read_bytes(entry);
  // The payload ends with the basis: remove_affine (1 byte), the directions (u64 count, doubles)
  // and the maps (u64 count, floats).
  const std::size_t maps_at = good.size() - 8 - 4 * built.table.basis_maps.size();
  const std::size_t directions_at = maps_at - 8 - 8 * built.table.basis->directions.size();
  const std::size_t remove_affine_at = directions_at - 1;
  ASSERT_EQ(good[remove_affine_at], char(built.table.basis->remove_affine));
  std::string flipped = good;
  flipped[remove_affine_at] = char(!built.table.basis->remove_affine);
  std::string turned = good;
  const double first = -built.table.basis->directions[0];
  std::memcpy(turned.data() + directions_at + 8, &first, sizeof first);
  for (const std::string& bad : {with_checksum(flipped), with_checksum(turned)}) {
    write_bytes(entry, bad);
    CoordinateCache again;
    again.dir = cache.dir;
    const PreparedScene rebuilt = prepare_scene(scene, testing::pattern_image(48, 40), &again);
    EXPECT_EQ(again.lookup, CacheLookup::corrupt);
    expect_same(built, rebuilt);
  }
  // The same bytes under a recomputed checksum are still a hit: only the basis differs above.
  write_bytes(entry, with_checksum(good));
  CoordinateCache same;
  same.dir = cache.dir;
  prepare_scene(scene, testing::pattern_image(48, 40), &same);
  EXPECT_EQ(same.lookup, CacheLookup::hit);
}

TEST(CoordinateCache, AnEntryForOtherInputsIsAMismatchNotTrusted) {
  TempDir dir;
  const Scene scene = cached_scene();
  Scene other = scene;
  other.coordinates.mesh.spacing = 4.0;
  CoordinateCache cache;
  cache.dir = dir.file("cache");
  prepare_scene(other, testing::pattern_image(48, 40), &cache);
  // Put the other scene's entry under this scene's name (as a hash collision would).
  const std::filesystem::path other_entry = only_entry(dir);
  std::filesystem::rename(other_entry, dir.path() / "cache" / cache_file_name_for(scene, 48, 40));
  CoordinateCache lookup;
  lookup.dir = dir.file("cache");
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(48, 40), &lookup);
  EXPECT_EQ(lookup.lookup, CacheLookup::mismatch);
  expect_same(prepare_scene(scene, testing::pattern_image(48, 40)), prepared);
}

TEST(CoordinateCache, AnUnwritableFolderIsReportedNotFatal) {
  TempDir dir;
  write_bytes(dir.path() / "file", "x");
  CoordinateCache cache;
  cache.dir = dir.file("file");  // a file, not a folder
  const Scene scene = cached_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(48, 40), &cache);
  EXPECT_FALSE(cache.stored);
  EXPECT_FALSE(cache.store_error.empty());
  EXPECT_FALSE(prepared.mesh.vertices.empty());
}

}  // namespace
}  // namespace morphox

// DeformedMesh: a mesh placed on the canvas. The owner of every pixel centre is the lowest key
// among the drawn triangles claiming it (an independent per-pixel minimum over the rasterizer's
// claims), band binning lists every triangle in every band its rows reach, and the band
// helpers partition the canvas rows.

#include "renderer/render/deformed_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "tests/test_support.h"

namespace morphox {
namespace {

constexpr int kWidth = 40, kHeight = 90;  // three bands, the last 26 rows

// A 4 × 9 grid of 9-px cells split into front-facing triangles (positive area on the y-down
// canvas), from (2, 3), and triangles overlapping it: a large front-facing one with the highest
// index, and at index 0 a back-facing one, whose key has the back-facing bit, so that it loses
// to the grid wherever they overlap although its index is lower.
RestMesh overlapping_mesh(std::vector<Vec2>& canvas) {
  RestMesh mesh;
  canvas.clear();
  canvas.push_back({5.3, 4.1});  // the back-facing triangle at index 0
  canvas.push_back({20.7, 30.2});
  canvas.push_back({30.1, 6.4});
  mesh.triangles.push_back({0, 1, 2});
  const int first = int(canvas.size());
  for (int j = 0; j <= 9; ++j) {
    for (int i = 0; i <= 4; ++i) canvas.push_back({2.0 + 9.0 * i, 3.0 + 9.0 * j});
  }
  for (int j = 0; j < 9; ++j) {
    for (int i = 0; i < 4; ++i) {
      const int v = first + j * 5 + i;
      mesh.triangles.push_back({v, v + 1, v + 5});
      mesh.triangles.push_back({v + 1, v + 6, v + 5});
    }
  }
  const int big = int(canvas.size());
  canvas.push_back({-4.2, 25.5});
  canvas.push_back({37.9, 88.6});
  canvas.push_back({41.3, 20.2});
  mesh.triangles.push_back({big, big + 2, big + 1});
  mesh.vertices = canvas;
  mesh.inside_cage.assign(mesh.triangles.size(), true);
  return mesh;
}

// The reference: per pixel the minimum key of the triangles whose snapped copies claim it.
std::vector<std::int32_t> lowest_claiming_keys(const RestMesh& mesh,
                                               const std::vector<Vec2>& canvas) {
  std::vector<std::int32_t> expected(std::size_t(kWidth) * kHeight, kNoOwner);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    SnappedTriangle s;
    if (!snap_triangle(canvas[tri[0]], canvas[tri[1]], canvas[tri[2]], std::int32_t(t), kWidth,
                       kHeight, s)) {
      continue;
    }
    for_each_claimed_pixel(s, 0, kHeight, [&](int col, int row) {
      std::int32_t& key = expected[std::size_t(row) * kWidth + col];
      key = std::min(key, s.key);
    });
  }
  return expected;
}

TEST(DeformedMesh, OwnersAreTheLowestClaimingKeyAndEveryClaimedCentreIsOwned) {
  std::vector<Vec2> canvas;
  const RestMesh mesh = overlapping_mesh(canvas);
  DeformedMesh deformed = place_mesh(mesh, canvas, kWidth, kHeight, false, {}, {});
  EXPECT_FALSE(deformed.claimed());
  claim_owners(deformed);
  ASSERT_TRUE(deformed.claimed());
  const std::vector<std::int32_t> expected = lowest_claiming_keys(mesh, canvas);
  int owned = 0;
  for (int row = 0; row < kHeight; ++row) {
    for (int col = 0; col < kWidth; ++col) {
      const std::int32_t key = expected[std::size_t(row) * kWidth + col];
      ASSERT_EQ(deformed.owner_row(row)[col], key) << col << "," << row;
      owned += key != kNoOwner;
    }
  }
  EXPECT_GT(owned, 36 * 81);
  // The overlaps were real: the big triangle (the highest index) and the back-facing triangle
  // 0 (the lowest index) each claim many centres that the grid's front-facing triangles own.
  const SnappedTriangle& back = deformed.snapped[0];
  const SnappedTriangle& big = deformed.snapped[mesh.triangles.size() - 1];
  ASSERT_NE(back.key & kBackFacingBit, 0);
  ASSERT_EQ(big.key & kBackFacingBit, 0);
  ASSERT_EQ(deformed.snapped[1].key & kBackFacingBit, 0);
  for (const SnappedTriangle* t : {&back, &big}) {
    int lost = 0;
    for_each_claimed_pixel(*t, 0, kHeight, [&](int col, int row) {
      const std::int32_t owner = deformed.owner_row(row)[col];
      EXPECT_LE(owner, t->key);
      lost += owner < t->key;
    });
    EXPECT_GT(lost, 100);
  }
}

TEST(DeformedMesh, TrianglesNotDrawnAreEmptySlotsAndOwnNothing) {
  std::vector<Vec2> canvas;
  RestMesh mesh = overlapping_mesh(canvas);
  const std::size_t big = mesh.triangles.size() - 1;
  mesh.inside_cage[big] = false;  // outside the rest cage: drawn only with draw_exterior
  DeformedMesh without = place_mesh(mesh, canvas, kWidth, kHeight, false, {}, {});
  DeformedMesh with = place_mesh(mesh, canvas, kWidth, kHeight, true, {}, {});
  EXPECT_TRUE(without.snapped[big].empty());
  EXPECT_FALSE(with.snapped[big].empty());
  // A drawn mask overrides both: only the triangles it marks.
  std::vector<bool> drawn(mesh.triangles.size(), false);
  drawn[big] = true;
  DeformedMesh masked = place_mesh(mesh, canvas, kWidth, kHeight, false, drawn, {});
  for (std::size_t t = 0; t < big; ++t) EXPECT_TRUE(masked.snapped[t].empty()) << t;
  claim_owners(without);
  claim_owners(masked);
  for (std::size_t i = 0; i < without.owners.size(); ++i) {
    ASSERT_NE(without.owners[i], std::int32_t(big));
    ASSERT_TRUE(masked.owners[i] == kNoOwner || masked.owners[i] == std::int32_t(big));
  }
}

TEST(DeformedMesh, BandsListEveryTriangleInEveryBandItsRowsReach) {
  std::vector<Vec2> canvas;
  const RestMesh mesh = overlapping_mesh(canvas);
  const DeformedMesh deformed = place_mesh(mesh, canvas, kWidth, kHeight, true, {}, {});
  ASSERT_EQ(deformed.bands.count(), band_count(kHeight));
  ASSERT_EQ(deformed.bands.count(), 3u);
  std::vector<std::set<std::uint32_t>> listed(deformed.bands.count());
  for (std::size_t b = 0; b < deformed.bands.count(); ++b) {
    const auto items = deformed.bands.band(b);
    EXPECT_TRUE(std::is_sorted(items.begin(), items.end())) << b;
    listed[b].insert(items.begin(), items.end());
  }
  int spanning = 0;
  for (std::uint32_t t = 0; t < deformed.snapped.size(); ++t) {
    const SnappedTriangle& s = deformed.snapped[t];
    for (std::size_t b = 0; b < deformed.bands.count(); ++b) {
      const BandRows rows = band_rows(b, kHeight);
      const bool reaches = !s.empty() && s.row_begin < rows.row1 && s.row_end > rows.row0;
      EXPECT_EQ(listed[b].count(t) == 1, reaches) << "triangle " << t << " band " << b;
    }
    spanning += !s.empty() && s.row_begin < 32 && s.row_end > 64;
  }
  EXPECT_GE(spanning, 1);  // the big triangle reaches all three bands
}

TEST(DeformedMesh, BandRowsPartitionTheCanvas) {
  for (int height : {0, 1, 31, 32, 33, 90}) {
    int next = 0;
    for (std::size_t b = 0; b < band_count(height); ++b) {
      const BandRows rows = band_rows(b, height);
      EXPECT_EQ(rows.row0, next) << height;
      EXPECT_GT(rows.row1, rows.row0) << height;
      EXPECT_LE(rows.row1 - rows.row0, kBandRows) << height;
      next = rows.row1;
    }
    EXPECT_EQ(next, height);
    std::vector<int> visits(std::size_t(height), 0);
    for_each_band(height, [&](std::size_t, BandRows rows) {
      for (int r = rows.row0; r < rows.row1; ++r) ++visits[std::size_t(r)];
    });
    for (int v : visits) EXPECT_EQ(v, 1) << height;
  }
}

TEST(DeformedMesh, ForEachUnownedVisitsExactlyThePixelsWithoutOwner) {
  DeformedMesh deformed;
  deformed.width = 20;  // 2 rows: two full chunks of 16 and a tail of 8
  deformed.height = 2;
  deformed.owners.assign(40, 7);
  for (std::size_t i : {3u, 16u, 17u, 33u, 39u}) deformed.owners[i] = kNoOwner;
  std::vector<std::size_t> visited;
  for_each_unowned(deformed, {0, 2}, [&](std::size_t i) { visited.push_back(i); });
  EXPECT_EQ(visited, (std::vector<std::size_t>{3, 16, 17, 33, 39}));
  visited.clear();
  for_each_unowned(deformed, {1, 2}, [&](std::size_t i) { visited.push_back(i); });
  EXPECT_EQ(visited, (std::vector<std::size_t>{13, 19}));  // counted from row 1
}

TEST(DeformedMesh, MapToTakesTheCanvasTriangleOntoTheTargets) {
  std::vector<Vec2> canvas;
  const RestMesh mesh = overlapping_mesh(canvas);
  const DeformedMesh deformed = place_mesh(mesh, canvas, kWidth, kHeight, true, {}, {});
  std::vector<Vec2> targets;
  for (Vec2 v : canvas) targets.push_back({0.5 * v.x + 0.1 * v.y + 3.0, -0.2 * v.x + v.y});
  for (std::int32_t t : {1, 7, 40}) {
    const std::int32_t key = deformed.snapped[std::size_t(t)].key;
    const Affine m = deformed.map_to(targets, key);
    for (int k = 0; k < 3; ++k) {
      const Vec2 y = canvas[mesh.triangles[std::size_t(t)][k]];
      const Vec2 x = targets[mesh.triangles[std::size_t(t)][k]];
      EXPECT_NEAR(m.apply(y.x, y.y).x, x.x, 1e-9);
      EXPECT_NEAR(m.apply(y.x, y.y).y, x.y, 1e-9);
    }
  }
}

TEST(DeformedMesh, ThePreparedMeshAtRestSitsAtItsRestPositionsShiftedByTheCanvasOffset) {
  Scene scene = testing::make_scene({{6, 8}, {58, 10}, {50, 40}, {10, 30}});
  scene.canvas.size = std::array<int, 2>{80, 60};
  scene.canvas.offset = Vec2{7.0, 4.0};
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(64, 48));
  const DeformedMesh deformed = deformed_mesh(prepared, scene.cage);
  EXPECT_EQ(deformed.width, 80);
  EXPECT_EQ(deformed.height, 60);
  EXPECT_EQ(deformed.mesh, &prepared.mesh);
  ASSERT_EQ(deformed.canvas_vertices.size(), prepared.mesh.vertices.size());
  for (std::size_t v = 0; v < prepared.mesh.vertices.size(); ++v) {
    EXPECT_NEAR(deformed.canvas_vertices[v].x, prepared.mesh.vertices[v].x + 7.0, 1e-9);
    EXPECT_NEAR(deformed.canvas_vertices[v].y, prepared.mesh.vertices[v].y + 4.0, 1e-9);
  }
  EXPECT_EQ(deformed.canvas_vertices, deformed_canvas_vertices(prepared, scene.cage));
  EXPECT_FALSE(deformed.claimed());  // found by the drawing (or claim_owners)
  EXPECT_FALSE(deformed.boundary.empty());

  scene.coordinates.mapping = Mapping::inverse;
  const PreparedScene inverse = prepare_scene(scene, testing::pattern_image(64, 48));
  EXPECT_THROW(deformed_mesh(inverse, scene.cage), std::invalid_argument);
}

}  // namespace
}  // namespace morphox

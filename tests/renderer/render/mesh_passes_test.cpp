// mesh_passes: the data passes written by the drawing that finds a placed mesh's owners. Without
// RGBA (draw_mesh_passes) the owners are claim_owners', every owned centre gets its owner's st
// and motion, the others (0, 0), and the coverage is 1 / 0 by owner with the boundary's exact
// cells; MeshPassTargets::clear puts (0, 0) at one pixel.

#include "renderer/render/mesh_passes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace morphox::render_detail {
namespace {

constexpr int kWidth = 30, kHeight = 70;  // three bands

// Two overlapping fans around (15, 35) (the second one's triangles lose where they overlap) and
// a boundary of the first fan's outer edges.
struct Fans {
  RestMesh mesh;
  std::vector<Vec2> canvas;
  std::vector<Vec2> source;
  std::vector<Vec2> next;
};

Fans fans() {
  Fans f;
  f.canvas.push_back({15.2, 35.3});
  for (int fan = 0; fan < 2; ++fan) {
    const double r = fan == 0 ? 12.0 : 31.0, sx = fan == 0 ? 1.0 : 0.4;
    const int first = int(f.canvas.size());
    for (int k = 0; k < 8; ++k) {
      const double a = 0.785398 * k + 0.1 * fan;
      f.canvas.push_back({15.2 + sx * r * std::cos(a), 35.3 + r * std::sin(a)});
    }
    for (int k = 0; k < 8; ++k) f.mesh.triangles.push_back({0, first + k, first + (k + 1) % 8});
  }
  for (Vec2 v : f.canvas) {
    f.source.push_back({0.8 * v.x + 0.1 * v.y + 2.0, -0.15 * v.x + 1.2 * v.y});
    f.next.push_back({v.x + 0.3 + 0.01 * v.y * v.y, v.y - 1.7});
  }
  f.mesh.vertices = f.source;
  f.mesh.inside_cage.assign(f.mesh.triangles.size(), true);
  return f;
}

TEST(MeshPasses, ClearPutsZeroIntoStAndMotionAtOnePixel) {
  std::vector<float> st(8, -1.0f), motion(8, -1.0f);
  MeshPassTargets targets;
  targets.st = st.data();
  targets.motion = motion.data();
  targets.clear(2);
  EXPECT_EQ(st, (std::vector<float>{-1, -1, -1, -1, 0, 0, -1, -1}));
  EXPECT_EQ(motion, st);
  targets.motion = nullptr;  // a plane not wanted is left alone
  targets.clear(0);
  EXPECT_EQ(st, (std::vector<float>{0, 0, -1, -1, 0, 0, -1, -1}));
  EXPECT_EQ(motion, (std::vector<float>{-1, -1, -1, -1, 0, 0, -1, -1}));
}

TEST(MeshPasses, WithoutRgbaTheOwnersAndEveryPixelsPassesAreWritten) {
  const Fans f = fans();
  std::vector<MeshBoundaryEdge> boundary;
  for (std::int32_t t = 0; t < 8; ++t) boundary.push_back({t, 1});  // the first fan's rim
  DeformedMesh deformed = place_mesh(f.mesh, f.canvas, kWidth, kHeight, true, {}, boundary);
  const std::size_t pixels = std::size_t(kWidth) * kHeight;
  std::vector<float> st(2 * pixels, -1.0f), motion(st), coverage(pixels, -1.0f);
  MeshPassTargets targets;
  targets.st = st.data();
  targets.motion = motion.data();
  targets.coverage = coverage.data();
  targets.next = f.next;
  targets.inv_width = 1.0 / 40;
  targets.inv_height = 1.0 / 90;
  targets.coverage_segments = bin_segments(deformed.boundary, kHeight, kBandRows);
  draw_mesh_passes(deformed, f.source, targets);

  ASSERT_TRUE(deformed.claimed());
  DeformedMesh reference = place_mesh(f.mesh, f.canvas, kWidth, kHeight, true, {}, boundary);
  claim_owners(reference);
  ASSERT_EQ(deformed.owners, reference.owners);
  std::vector<float> cells(pixels, -1.0f);
  for (std::size_t b = 0; b < band_count(kHeight); ++b) {
    const BandRows rows = band_rows(b, kHeight);
    for (const CoverageCell& c : coverage_cells(deformed.boundary, targets.coverage_segments[b],
                                                kWidth, rows.row0, rows.row1)) {
      cells[std::size_t(c.row) * kWidth + c.col] = c.coverage;
    }
  }
  int second_fan = 0, boundary_pixels = 0;
  for (int row = 0; row < kHeight; ++row) {
    for (int col = 0; col < kWidth; ++col) {
      const std::size_t i = std::size_t(row) * kWidth + col;
      const std::int32_t owner = deformed.owner_row(row)[col];
      const float want_coverage = cells[i] >= 0.0f ? cells[i] : owner != kNoOwner ? 1.0f : 0.0f;
      ASSERT_EQ(coverage[i], want_coverage) << col << "," << row;
      boundary_pixels += cells[i] >= 0.0f;
      if (owner == kNoOwner) {
        for (float v : {st[2 * i], st[2 * i + 1], motion[2 * i], motion[2 * i + 1]}) {
          ASSERT_EQ(v, 0.0f) << col << "," << row;
        }
        continue;
      }
      second_fan += owner >= 8;
      const double cx = col + 0.5, cy = row + 0.5;
      const Vec2 x = deformed.map_to(f.source, owner).apply(cx, cy);
      const Vec2 y = deformed.map_to(f.next, owner).apply(cx, cy);
      ASSERT_EQ(st[2 * i], float(x.x * (1.0 / 40))) << col << "," << row;
      ASSERT_EQ(st[2 * i + 1], float(1.0 - x.y * (1.0 / 90))) << col << "," << row;
      ASSERT_EQ(motion[2 * i], float(y.x - cx)) << col << "," << row;
      ASSERT_EQ(motion[2 * i + 1], float(cy - y.y)) << col << "," << row;
    }
  }
  EXPECT_GT(second_fan, 200);  // where only the second fan reaches
  EXPECT_GT(boundary_pixels, 40);
}

TEST(MeshPasses, BandCoverageIsOneAtOwnedCentresZeroElsewhereAndTheCellsOnTheBoundary) {
  DeformedMesh deformed;
  deformed.width = 4;
  deformed.height = 2;
  deformed.owners = {3, kNoOwner, 5, kNoOwner, kNoOwner, 1, 1, 1};
  // One segment crossing pixel (1, 1) from top to bottom at x = 1.25: its cell covers 0.75 of
  // the pixel (the region lies to the right, as the winding of a downward segment gives).
  deformed.boundary = {{{1.25, 1.0}, {1.25, 2.0}, 0}};
  std::vector<float> coverage(8, -1.0f);
  const std::vector<std::uint32_t> segments = {0};
  band_coverage(deformed, segments, {1, 2}, coverage.data());
  EXPECT_EQ(coverage, (std::vector<float>{-1, -1, -1, -1, 0, 0.75f, 1, 1}));
  band_coverage(deformed, {}, {0, 1}, coverage.data());
  EXPECT_EQ(coverage, (std::vector<float>{1, 0, 1, 0, 0, 0.75f, 1, 1}));
}

}  // namespace
}  // namespace morphox::render_detail

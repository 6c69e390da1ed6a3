// draw_mesh: a placed mesh drawn through its exact per-triangle maps. It finds the owners; every
// owned pixel centre shows its owner's sample, every other pixel the background, and the pixels
// the boundary crosses their exact coverage; with pass targets, st, motion and coverage are
// written for every pixel in the same drawing.

#include <gtest/gtest.h>

#include <algorithm>

#include <array>
#include <map>
#include <utility>
#include <vector>

#include "renderer/raster/mip_pyramid.h"
#include "renderer/render/render_internal.h"

namespace morphox::render_detail {
namespace {

constexpr int kWidth = 48, kHeight = 40;  // two bands
const Vec2 kShift{3.0, 2.0};              // canvas = source + kShift

// An opaque 48 × 40 source with a different colour at every pixel, nearest filtering.
PreparedScene prepared_with(std::array<float, 4> background) {
  PreparedScene prepared;
  prepared.settings.canvas_width = kWidth;
  prepared.settings.canvas_height = kHeight;
  prepared.settings.filter = Filter::nearest;
  prepared.settings.background = background;
  prepared.source = Image(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      float* p = prepared.source.at(x, y);
      p[0] = float(x) / kWidth;
      p[1] = float(y) / kHeight;
      p[2] = float((x * 7 + y * 3) % 11) / 10.0f;
      p[3] = 1.0f;
    }
  }
  prepared.pyramid = build_mip_pyramid(prepared.source);
  return prepared;
}

// A quad of two triangles over source [8.3, 36.3] × [6.6, 30.6]; its canvas copy is shifted by
// kShift, so that nearest sampling shows the source pixel (col, row) − kShift.
struct Quad {
  RestMesh mesh;
  std::vector<Vec2> canvas;
  std::vector<MeshBoundaryEdge> boundary;
};

Quad quad() {
  Quad q;
  q.mesh.vertices = {{8.3, 6.6}, {36.3, 6.6}, {36.3, 30.6}, {8.3, 30.6}};
  q.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  q.mesh.inside_cage = {true, true};
  for (Vec2 v : q.mesh.vertices) q.canvas.push_back(v + kShift);
  q.boundary = mesh_boundary_edges(q.mesh.triangles, {});
  return q;
}

// The exact coverage of the pixels the quad's boundary crosses, by (col, row).
std::map<std::pair<int, int>, float> boundary_cells(const DeformedMesh& deformed) {
  std::map<std::pair<int, int>, float> cells;
  const auto bins = bin_segments(deformed.boundary, kHeight, kBandRows);
  for (std::size_t b = 0; b < band_count(kHeight); ++b) {
    const BandRows rows = band_rows(b, kHeight);
    for (const CoverageCell& c :
         coverage_cells(deformed.boundary, bins[b], kWidth, rows.row0, rows.row1)) {
      cells[{c.col, c.row}] = c.coverage;
    }
  }
  return cells;
}

TEST(DrawMesh, OwnedCentresShowTheirSampleTheRestTheBackgroundTheBoundaryItsCoverage) {
  const Quad q = quad();
  for (const std::array<float, 4> background :
       {std::array<float, 4>{0, 0, 0, 0}, std::array<float, 4>{0.2f, 0.3f, 0.4f, 1.0f}}) {
    const PreparedScene prepared = prepared_with(background);
    DeformedMesh deformed = place_mesh(q.mesh, q.canvas, kWidth, kHeight, false, {}, q.boundary);
    const Image out = draw_mesh(prepared, deformed, q.mesh.vertices);
    ASSERT_EQ(out.width(), kWidth);
    ASSERT_EQ(out.height(), kHeight);
    // The drawing found the owners, the same as claim_owners.
    ASSERT_TRUE(deformed.claimed());
    DeformedMesh reference = place_mesh(q.mesh, q.canvas, kWidth, kHeight, false, {}, q.boundary);
    claim_owners(reference);
    EXPECT_EQ(deformed.owners, reference.owners);

    const auto cells = boundary_cells(deformed);
    int inside = 0, outside = 0, crossed = 0;
    for (int row = 0; row < kHeight; ++row) {
      for (int col = 0; col < kWidth; ++col) {
        const float* got = out.at(col, row);
        const bool owned = deformed.owner_row(row)[col] != kNoOwner;
        const auto cell = cells.find({col, row});
        if (cell != cells.end() && background[3] == 0.0f) {
          // Opaque source over nothing: the alpha is the pixel's exact coverage.
          ASSERT_EQ(got[3], cell->second) << col << "," << row;
          ++crossed;
        } else if (cell == cells.end() && owned) {
          const float* want = prepared.source.at(col - 3, row - 2);
          for (int c = 0; c < 4; ++c) ASSERT_EQ(got[c], want[c]) << col << "," << row;
          ++inside;
        } else if (cell == cells.end()) {
          for (int c = 0; c < 4; ++c) ASSERT_EQ(got[c], background[c]) << col << "," << row;
          ++outside;
        }
      }
    }
    EXPECT_GT(inside, 500);
    EXPECT_GT(outside, 500);
    if (background[3] == 0.0f) {
      EXPECT_GT(crossed, 100);
    }
  }
}

TEST(DrawMesh, WritesTheDataPassesOfEveryPixelInTheSameDrawing) {
  const Quad q = quad();
  const PreparedScene prepared = prepared_with({0, 0, 0, 0});
  DeformedMesh deformed = place_mesh(q.mesh, q.canvas, kWidth, kHeight, false, {}, q.boundary);
  // Next frame: the quad sheared and moved, so that motion varies over each triangle.
  std::vector<Vec2> next;
  for (Vec2 v : q.canvas) next.push_back({v.x + 0.05 * v.y + 1.5, v.y - 2.25});
  const std::size_t pixels = std::size_t(kWidth) * kHeight;
  std::vector<float> st(2 * pixels, -1.0f), motion(2 * pixels, -1.0f), coverage(pixels, -1.0f);
  MeshPassTargets targets;
  targets.st = st.data();
  targets.motion = motion.data();
  targets.coverage = coverage.data();
  targets.next = next;
  targets.inv_width = 1.0 / kWidth;
  targets.inv_height = 1.0 / kHeight;
  targets.coverage_segments = bin_segments(deformed.boundary, kHeight, kBandRows);
  const Image out = draw_mesh(prepared, deformed, q.mesh.vertices, &targets);

  const auto cells = boundary_cells(deformed);
  int owned = 0;
  for (int row = 0; row < kHeight; ++row) {
    for (int col = 0; col < kWidth; ++col) {
      const std::size_t i = std::size_t(row) * kWidth + col;
      const std::int32_t owner = deformed.owner_row(row)[col];
      const auto cell = cells.find({col, row});
      // Coverage: the exact area on the boundary, else 1 at owned centres and 0 elsewhere; here
      // (an opaque source over nothing) the RGBA's alpha.
      ASSERT_EQ(coverage[i], cell != cells.end() ? cell->second
                             : owner != kNoOwner ? 1.0f
                                                 : 0.0f)
          << col << "," << row;
      ASSERT_EQ(coverage[i], out.at(col, row)[3]) << col << "," << row;
      if (owner == kNoOwner) {
        for (float v : {st[2 * i], st[2 * i + 1], motion[2 * i], motion[2 * i + 1]}) {
          ASSERT_EQ(v, 0.0f) << col << "," << row;
        }
        continue;
      }
      ++owned;
      // The owner's maps, evaluated at the centre as docs/passes.md defines the passes.
      const auto& tri = q.mesh.triangles[std::size_t(owner & ~kBackFacingBit)];
      const Affine to_source = source_from_canvas(q.canvas[tri[0]], q.canvas[tri[1]],
                                                  q.canvas[tri[2]], q.mesh.vertices[tri[0]],
                                                  q.mesh.vertices[tri[1]], q.mesh.vertices[tri[2]]);
      const Affine to_next =
          source_from_canvas(q.canvas[tri[0]], q.canvas[tri[1]], q.canvas[tri[2]], next[tri[0]],
                             next[tri[1]], next[tri[2]]);
      const double cx = col + 0.5, cy = row + 0.5;
      const Vec2 x = to_source.apply(cx, cy), y = to_next.apply(cx, cy);
      ASSERT_EQ(st[2 * i], float(x.x * targets.inv_width)) << col << "," << row;
      ASSERT_EQ(st[2 * i + 1], float(1.0 - x.y * targets.inv_height)) << col << "," << row;
      ASSERT_EQ(motion[2 * i], float(y.x - cx)) << col << "," << row;
      ASSERT_EQ(motion[2 * i + 1], float(cy - y.y)) << col << "," << row;
    }
  }
  EXPECT_GT(owned, 600);
  // The RGBA is the one drawn without passes.
  DeformedMesh plain = place_mesh(q.mesh, q.canvas, kWidth, kHeight, false, {}, q.boundary);
  EXPECT_TRUE(
      std::ranges::equal(draw_mesh(prepared, plain, q.mesh.vertices).pixels(), out.pixels()));
}

}  // namespace
}  // namespace morphox::render_detail

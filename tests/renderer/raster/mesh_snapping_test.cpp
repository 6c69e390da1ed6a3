#include "renderer/raster/mesh_snapping.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <tuple>

#include "core/parallel.h"

namespace morphox {
namespace {

// Many random triangles (more than one parallel block) over a canvas 300 rows tall.
std::vector<SnappedTriangle> random_snapped(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-10.0, 110.0), y(-10.0, 310.0), d(-9.0, 9.0);
  std::vector<SnappedTriangle> out;
  for (int i = 0; out.size() < std::size_t(count); ++i) {
    const Vec2 a{x(rng), y(rng)};
    SnappedTriangle t;
    if (snap_triangle(a, a + Vec2{d(rng), d(rng)}, a + Vec2{d(rng), d(rng)}, i, 100, 300, t)) {
      out.push_back(t);
    }
  }
  return out;
}

// One slot per mesh triangle: exactly what snapping the triangle on its own gives, and empty
// where it is not drawn (outside the cage, masked) or culled (degenerate, off the canvas, a
// vertex beyond 2^21 px) — with random vertices, so more than one parallel block.
TEST(MeshSnapping, SlotsMatchSnappingEachTriangleOnItsOwn) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-20.0, 120.0), y(-20.0, 320.0);
  RestMesh mesh;
  for (int v = 0; v < 6000; ++v) mesh.vertices.push_back({x(rng), y(rng)});
  mesh.vertices[17] = {5e6, 10.0};                        // beyond 2^21 px
  mesh.vertices[18] = mesh.vertices[19] = {40.25, 60.5};  // degenerate together
  std::uniform_int_distribution<int> pick(0, 5999);
  for (int t = 0; t < 20000; ++t) {
    mesh.triangles.push_back({pick(rng), pick(rng), pick(rng)});
    mesh.inside_cage.push_back(t % 5 != 0);
  }
  mesh.triangles[3] = {17, 1, 2};
  mesh.triangles[4] = {18, 19, 5};
  std::vector<bool> mask(mesh.triangles.size());
  for (std::size_t t = 0; t < mask.size(); ++t) mask[t] = t % 3 == 0;
  for (int mode = 0; mode < 3; ++mode) {
    const bool draw_exterior = mode == 1;
    const std::vector<bool> drawn = mode == 2 ? mask : std::vector<bool>{};
    const SnappedTriangles slots =
        snap_drawn_triangles(mesh, draw_exterior, mesh.vertices, 100, 300, drawn);
    ASSERT_EQ(slots.size(), mesh.triangles.size());
    int kept = 0;
    for (std::size_t t = 0; t < slots.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const bool wanted = mode == 2 ? mask[t] : draw_exterior || mesh.inside_cage[t];
      SnappedTriangle alone;
      const bool snapped = snap_triangle(mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                         mesh.vertices[tri[2]], int(t), 100, 300, alone);
      if (!wanted || !snapped) {
        EXPECT_TRUE(slots[t].empty()) << t;
        continue;
      }
      ++kept;
      const SnappedTriangle& s = slots[t];
      EXPECT_EQ(s.x, alone.x);
      EXPECT_EQ(s.y, alone.y);
      EXPECT_EQ(s.key, alone.key);
      EXPECT_EQ(std::tie(s.row_begin, s.row_end, s.col_begin, s.col_end),
                std::tie(alone.row_begin, alone.row_end, alone.col_begin, alone.col_end));
    }
    EXPECT_GT(kept, 1000) << mode;
    EXPECT_TRUE(slots[3].empty());
    EXPECT_TRUE(slots[4].empty());
  }
}

TEST(MeshSnapping, BandsListEveryTriangleOnceInEachBandItReaches) {
  std::vector<SnappedTriangle> snapped = random_snapped(20000, 3);
  for (std::size_t i = 0; i < snapped.size(); i += 7) {
    snapped[i] = SnappedTriangle::empty_slot(int(i));  // not drawn: in no band
  }
  const TriangleBands bands = bin_triangles_by_band(snapped, 300, 32);
  ASSERT_EQ(bands.count(), 10u);  // ⌈300 / 32⌉
  std::vector<std::vector<std::uint32_t>> expected(10);
  for (std::size_t i = 0; i < snapped.size(); ++i) {
    if (i % 7 == 0) continue;
    for (int b = snapped[i].row_begin / 32; b <= (snapped[i].row_end - 1) / 32; ++b) {
      expected[b].push_back(std::uint32_t(i));  // increasing within each band
    }
  }
  for (std::size_t b = 0; b < bands.count(); ++b) {
    const auto band = bands.band(b);
    EXPECT_EQ(std::vector<std::uint32_t>(band.begin(), band.end()), expected[b]) << "band " << b;
  }
}

TEST(MeshSnapping, BinningIsTheSameForAnyThreadCount) {
  const std::vector<SnappedTriangle> snapped = random_snapped(30000, 5);
  TriangleBands one, two;
  {
    ThreadLimit limit(1);
    one = bin_triangles_by_band(snapped, 300, 16);
  }
  {
    ThreadLimit limit(2);
    two = bin_triangles_by_band(snapped, 300, 16);
  }
  EXPECT_EQ(one.items, two.items);
  EXPECT_EQ(one.start, two.start);
}

TEST(MeshSnapping, AnEmptyListGivesEmptyBands) {
  const TriangleBands bands = bin_triangles_by_band({}, 70, 32);
  ASSERT_EQ(bands.count(), 3u);
  for (std::size_t b = 0; b < 3; ++b) EXPECT_TRUE(bands.band(b).empty());
}

// source_from_canvas computes two coefficients at a time; each is the scalar formula bit for
// bit, so that rendered bytes do not depend on how it is vectorized.
TEST(MeshSnapping, SourceFromCanvasIsTheScalarFormulaBitForBit) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> coordinate(-50.0, 4000.0);
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (int trial = 0; trial < 20000; ++trial) {
    Vec2 y[3], x[3];
    for (int k = 0; k < 3; ++k) {
      y[k] = {coordinate(rng), coordinate(rng)};
      x[k] = {coordinate(rng), coordinate(rng)};
    }
    const Affine m = source_from_canvas(y[0], y[1], y[2], x[0], x[1], x[2]);
    const Vec2 dy1 = y[1] - y[0], dy2 = y[2] - y[0], dx1 = x[1] - x[0], dx2 = x[2] - x[0];
    const double det = cross(dy1, dy2);
    const double a = (dx1.x * dy2.y - dx2.x * dy1.y) / det;
    const double b = (dx2.x * dy1.x - dx1.x * dy2.x) / det;
    const double d = (dx1.y * dy2.y - dx2.y * dy1.y) / det;
    const double e = (dx2.y * dy1.x - dx1.y * dy2.x) / det;
    ASSERT_EQ(bits(m.a), bits(a)) << trial;
    ASSERT_EQ(bits(m.b), bits(b)) << trial;
    ASSERT_EQ(bits(m.c), bits(x[0].x - (a * y[0].x + b * y[0].y))) << trial;
    ASSERT_EQ(bits(m.d), bits(d)) << trial;
    ASSERT_EQ(bits(m.e), bits(e)) << trial;
    ASSERT_EQ(bits(m.f), bits(x[0].y - (d * y[0].x + e * y[0].y))) << trial;
  }
}

// Every pixel a triangle claims maps (as the renderer computes it, row terms first) into the
// triangle's source box, also for thin and steep triangles whose affine map magnifies a lot.
TEST(MeshSnapping, SourceBoxHoldsEveryClaimedPixelsSourcePosition) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> coordinate(-5.0, 45.0), jitter(-0.7, 0.7);
  int pixels = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Vec2 canvas[3], source[3];
    for (int k = 0; k < 3; ++k) {
      canvas[k] = {coordinate(rng), coordinate(rng)};
      source[k] = trial % 3 ? Vec2{canvas[k].x + jitter(rng), canvas[k].y + jitter(rng)}
                            : Vec2{coordinate(rng), coordinate(rng)};  // any affine map
    }
    SnappedTriangle t;
    if (!snap_triangle(canvas[0], canvas[1], canvas[2], trial, 40, 40, t)) continue;
    const Affine m =
        source_from_canvas(canvas[0], canvas[1], canvas[2], source[0], source[1], source[2]);
    const SourceBox box = source_box(m, t);
    for_each_claimed_span(t, 0, 40, [&](int row, int first, int last) {
      const double y = row + 0.5, u0 = m.b * y + m.c, v0 = m.e * y + m.f;
      for (int col = first; col < last; ++col) {
        const double x = col + 0.5, u = m.a * x + u0, v = m.d * x + v0;
        ++pixels;
        ASSERT_TRUE(u >= box.low.x - 1e-9 && u <= box.high.x + 1e-9 && v >= box.low.y - 1e-9 &&
                    v <= box.high.y + 1e-9)
            << "trial " << trial << " pixel " << col << "," << row;
      }
    });
  }
  EXPECT_GT(pixels, 10000);
  // A map with terms beyond 2^30 (a nearly degenerate triangle) gets a box in no image.
  SnappedTriangle t;
  ASSERT_TRUE(snap_triangle({1, 1}, {9, 1}, {1, 9}, 0, 40, 40, t));
  Affine wild;
  wild.a = 1e9;
  EXPECT_FALSE(source_box(wild, t).within(-1e300, -1e300, 1e300, 1e300));
  EXPECT_TRUE(source_box(Affine{}, t).within(-1e300, -1e300, 1e300, 1e300));
}

TEST(SourceBox, WithinKeepsAMarginAndRejectsNaN) {
  const SourceBox box{{1.0, 2.0}, {5.0, 6.0}};
  EXPECT_TRUE(box.within(0.99, 1.99, 5.01, 6.01));
  EXPECT_FALSE(box.within(1.0, 1.99, 5.01, 6.01));  // no margin left of it
  EXPECT_FALSE(box.within(0.99, 1.99, 5.0, 6.01));
  const double nan = std::nan("");
  EXPECT_FALSE((SourceBox{{nan, 2.0}, {5.0, 6.0}}.within(0.0, 0.0, 10.0, 10.0)));
  EXPECT_FALSE((SourceBox{{1.0, 2.0}, {5.0, nan}}.within(0.0, 0.0, 10.0, 10.0)));
}

}  // namespace
}  // namespace morphox

#include "renderer/raster/rasterizer.h"

#include <gtest/gtest.h>

#include <random>

namespace morphox {
namespace {

// A jittered grid over [x0, x1] × [y0, y1] split into triangles; vertices include exact
// pixel centres and pixel corners to exercise the tie rules.
struct Grid {
  std::vector<Vec2> vertices;
  std::vector<std::array<int, 3>> triangles;
};

Grid jittered_grid(int cells, double x0, double y0, double size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::uniform_int_distribution<int> snap(0, 3);
  Grid g;
  const double step = size / cells;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      Vec2 p{x0 + i * step, y0 + j * step};
      const bool border = i == 0 || j == 0 || i == cells || j == cells;
      if (!border) {
        switch (snap(rng)) {
          case 0:
            p = {std::floor(p.x) + 0.5, std::floor(p.y) + 0.5};
            break;  // on a centre
          case 1:
            p = {std::floor(p.x), std::floor(p.y)};
            break;  // on a corner
          default:
            p = {p.x + jitter(rng) * step, p.y + jitter(rng) * step};
            break;
        }
      }
      g.vertices.push_back(p);
    }
  }
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const int a = j * (cells + 1) + i, b = a + 1, c = a + cells + 1, d = c + 1;
      if ((i + j) % 2) {
        g.triangles.push_back({a, b, d});
        g.triangles.push_back({a, d, c});
      } else {
        g.triangles.push_back({a, b, c});
        g.triangles.push_back({b, d, c});
      }
    }
  }
  return g;
}

TEST(Rasterizer, SharedEdgesCoverEveryPixelCentreExactlyOnce) {
  constexpr int kSize = 64;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    // The grid's outer boundary lies on pixel centres (x = 8.5 …) to test ties there too.
    const Grid g = jittered_grid(12, 8.5, 8.5, 40.0, seed);
    std::vector<std::int32_t> counts(kSize * kSize, 0);
    for (std::size_t t = 0; t < g.triangles.size(); ++t) {
      const auto& tri = g.triangles[t];
      SnappedTriangle s;
      if (snap_triangle(g.vertices[tri[0]], g.vertices[tri[1]], g.vertices[tri[2]], int(t), kSize,
                        kSize, s)) {
        count_triangle_coverage(s, kSize, kSize, counts);
      }
    }
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        // Top-left rule on the outer square: its top and left edges are in, bottom/right out.
        const bool inside = cx >= 8.5 && cx < 48.5 && cy >= 8.5 && cy < 48.5;
        ASSERT_EQ(counts[y * kSize + x], inside ? 1 : 0)
            << "seed " << seed << " pixel " << x << "," << y;
      }
    }
  }
}

TEST(Rasterizer, BothWindingsCoverTheSamePixels) {
  const Vec2 a{3.2, 1.7}, b{20.9, 6.5}, c{7.5, 18.5};
  SnappedTriangle s1, s2;
  ASSERT_TRUE(snap_triangle(a, b, c, 0, 32, 32, s1));  // cross(b − a, c − a) > 0
  ASSERT_TRUE(snap_triangle(a, c, b, 0, 32, 32, s2));
  EXPECT_EQ(s1.key & kBackFacingBit, 0);
  EXPECT_NE(s2.key & kBackFacingBit, 0);
  std::vector<std::int32_t> c1(32 * 32, 0), c2(32 * 32, 0);
  count_triangle_coverage(s1, 32, 32, c1);
  count_triangle_coverage(s2, 32, 32, c2);
  EXPECT_EQ(c1, c2);
}

TEST(Rasterizer, OverlapsKeepFrontFacingThenLowestIndex) {
  // Triangle 5 (front), triangle 2 (front), triangle 1 (flipped) over the same pixels.
  const Vec2 a{0, 0}, b{16, 0}, c{0, 16};
  SnappedTriangle front5, front2, back1;
  ASSERT_TRUE(snap_triangle(a, b, c, 5, 16, 16, front5));  // cross(b − a, c − a) > 0
  ASSERT_TRUE(snap_triangle(a, b, c, 2, 16, 16, front2));
  ASSERT_TRUE(snap_triangle(a, c, b, 1, 16, 16, back1));
  ASSERT_EQ(front5.key & kBackFacingBit, 0);
  ASSERT_NE(back1.key & kBackFacingBit, 0);
  const SnappedTriangle* orders[2][3] = {{&front5, &front2, &back1}, {&back1, &front2, &front5}};
  for (auto& order : orders) {
    std::vector<std::int32_t> owners(16 * 16, kNoOwner);
    for (const SnappedTriangle* t : order) rasterize_triangle(*t, 16, 0, 16, owners);
    EXPECT_EQ(owners[2 * 16 + 2], 2);  // inside all three
    EXPECT_EQ(owners[15 * 16 + 15], kNoOwner);
  }
}

TEST(Rasterizer, BandsMatchTheWholeCanvas) {
  const Vec2 a{1.3, 2.2}, b{30.1, 9.7}, c{12.4, 29.9};
  SnappedTriangle s;
  ASSERT_TRUE(snap_triangle(a, b, c, 3, 32, 32, s));
  std::vector<std::int32_t> whole(32 * 32, kNoOwner);
  rasterize_triangle(s, 32, 0, 32, whole);
  for (int band = 0; band < 32; band += 8) {
    std::vector<std::int32_t> part(8 * 32, kNoOwner);
    rasterize_triangle(s, 32, band, band + 8, part);
    for (int i = 0; i < 8 * 32; ++i) ASSERT_EQ(part[i], whole[band * 32 + i]);
  }
}

// Spans are exactly the claimed pixel centres, row by row, for triangles of every shape
// (slivers, pixel-centre and pixel-corner vertices, both windings).
TEST(Rasterizer, SpansAreExactlyTheClaimedCentres) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 23.0);
  std::uniform_int_distribution<int> snap(0, 2);
  int spans = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Vec2 p[3];
    for (Vec2& v : p) {
      v = {coordinate(rng), coordinate(rng)};
      if (snap(rng) == 0) v = {std::floor(v.x) + 0.5, std::floor(v.y) + 0.5};
    }
    SnappedTriangle t;
    if (!snap_triangle(p[0], p[1], p[2], trial, 20, 20, t)) continue;
    std::vector<int> claimed(400, 0);
    count_triangle_coverage(t, 20, 20, claimed);  // per-pixel visits, built on the spans
    std::vector<int> brute(400, 0);
    for (int row = 0; row < 20; ++row) {
      for (int col = 0; col < 20; ++col) {
        // The three edge functions at the pixel centre, in fixed point.
        const std::int64_t px = std::int64_t(col) * kSubpixel + kSubpixel / 2;
        const std::int64_t py = std::int64_t(row) * kSubpixel + kSubpixel / 2;
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
          const int a = k, b = (k + 1) % 3, c = (k + 2) % 3;
          const raster_detail::Edge e =
              raster_detail::make_edge(t.x[a], t.y[a], t.x[b], t.y[b], t.x[c], t.y[c]);
          inside = inside && e.a * px + e.b * py + e.c >= 0;
        }
        brute[row * 20 + col] = inside ? 1 : 0;
      }
    }
    ASSERT_EQ(claimed, brute) << "trial " << trial;
    for_each_claimed_span(t, 0, 20, [&](int row, int first, int last) {
      ++spans;
      ASSERT_LT(first, last);
      ASSERT_TRUE(first == 0 || brute[row * 20 + first - 1] == 0);
      ASSERT_TRUE(last == 20 || brute[row * 20 + last] == 0);
    });
  }
  EXPECT_GT(spans, 1000);
}

// The pixel centres around a fixed-point coordinate, from which snapped triangles take their
// rows and columns: by their definition, on both sides of 0, on centres and far out.
TEST(Rasterizer, CentreBoundsFollowTheirDefinition) {
  using raster_detail::first_centre_at_or_after, raster_detail::last_centre_before_or_at;
  auto centre = [](std::int64_t i) { return i * kSubpixel + kSubpixel / 2; };
  std::vector<std::int64_t> values;
  for (std::int64_t v = -3000; v <= 3000; ++v) values.push_back(v);
  for (std::int64_t v : {std::int64_t(1) << 29, -(std::int64_t(1) << 29)}) {
    for (int d = -300; d <= 300; ++d) values.push_back(v + d);
  }
  for (std::int64_t v : values) {
    const std::int64_t first = first_centre_at_or_after(v), last = last_centre_before_or_at(v);
    ASSERT_TRUE(centre(first) >= v && centre(first - 1) < v) << v;
    ASSERT_TRUE(centre(last - 1) <= v && centre(last) > v) << v;
  }
}

TEST(Rasterizer, CullsDegenerateAndFarAwayTriangles) {
  SnappedTriangle s;
  EXPECT_FALSE(snap_triangle({0, 0}, {10, 10}, {20, 20}, 0, 32, 32, s));          // collinear
  EXPECT_FALSE(snap_triangle({0, 0}, {1e-4, 0}, {0, 1e-4}, 0, 32, 32, s));        // below 1/256
  EXPECT_FALSE(snap_triangle({0, 0}, {1e7, 0}, {0, 10}, 0, 32, 32, s));           // beyond 2^21
  EXPECT_FALSE(snap_triangle({100, 100}, {120, 100}, {100, 120}, 0, 32, 32, s));  // off canvas
}

}  // namespace
}  // namespace morphox

#include "renderer/trace/trace_cage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::alpha_image;
using testing::blob;
using testing::expect_cage_bounds;
using testing::expect_large_cage_bounds;

TEST(TraceCage, ContainsEveryVisiblePixelWithTheMarginAndStaysWithinTheBound) {
  const Image image = alpha_image(96, 80, blob(46, 40, 24));
  for (double margin : {0.0, 1.0, 4.0}) {
    for (double tolerance : {0.0, 1.0, 3.0}) {
      SCOPED_TRACE(::testing::Message() << "margin " << margin << " tolerance " << tolerance);
      TraceOptions options;
      options.margin = margin;
      options.tolerance = tolerance;
      const TracedCage cage = trace_cage(image, options);
      EXPECT_EQ(cage.shapes, 1);
      EXPECT_EQ(cage.bridges, 0);
      expect_cage_bounds(cage.vertices, image, kVisibleAlpha, margin, margin + tolerance + 1.0);
    }
  }
}

// The trace polls TraceOptions::cancel between its steps: set, it throws Cancelled in either
// mode (a tolerance, or the search for a vertex count); unset, the cage is the same as without.
TEST(TraceCage, ACancelFlagStopsTheTrace) {
  const Image image = alpha_image(96, 80, blob(46, 40, 24));
  std::atomic<bool> cancel{false};
  TraceOptions options;
  options.cancel = &cancel;
  EXPECT_EQ(trace_cage(image, options).vertices, trace_cage(image, TraceOptions{}).vertices);
  cancel = true;
  EXPECT_THROW(trace_cage(image, options), Cancelled);
  options.vertices = 12;
  EXPECT_THROW(trace_cage(image, options), Cancelled);
}

TEST(TraceCage, LargerToleranceNeedsFewerVerticesAndEdgesAreNotSlivers) {
  const Image image = alpha_image(96, 80, blob(46, 40, 24));
  TraceOptions fine, coarse;
  fine.tolerance = 0.5;
  coarse.tolerance = 3.0;
  const TracedCage a = trace_cage(image, fine);
  const TracedCage b = trace_cage(image, coarse);
  EXPECT_LT(b.vertices.size(), a.vertices.size());
  EXPECT_GT(b.vertices.size(), 5u);
  EXPECT_GE(b.shortest_edge, 1.0);
}

// The stated minimum edge length (docs/tracing.md, "Edge lengths"): no edge shorter than
// 1 px, or half the tolerance up to 4 px, while containment and closeness still hold (closeness is
// checked on one shape only: it does not hold along bridges), and the vertices on a lattice of 0.25
// px below a tolerance of 3 px, 0.5 px below 6 px and 1 px from 6 px on. Checked on the blob, two
// shapes and a ring, the star of examples/01 and the creature of examples/07, by tolerance
// and by vertex count. (Before the merges under exact bounds, the star at 1 px had edges of
// 0.75 px and every shape at 0 px edges of 0.25 px.)
double expected_min_edge(double tolerance) {
  return tolerance >= 8.0 ? 4.0 : tolerance >= 2.0 ? tolerance / 2 : 1.0;
}

double expected_lattice(double tolerance) {
  return tolerance >= 6.0 ? 1.0 : tolerance >= 3.0 ? 0.5 : 0.25;
}

double shortest_edge(const std::vector<Vec2>& cage) {
  double shortest = 1e300;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    shortest = std::min(shortest, length(cage[(i + 1) % cage.size()] - cage[i]));
  }
  return shortest;
}

void expect_minimum_edge(const Image& image, const TraceOptions& options, bool check_bounds) {
  const TracedCage cage = trace_cage(image, options);
  EXPECT_EQ(cage.lattice, expected_lattice(cage.tolerance));
  EXPECT_EQ(cage.min_edge, expected_min_edge(cage.tolerance));
  EXPECT_GE(shortest_edge(cage.vertices), cage.min_edge);
  EXPECT_EQ(cage.shortest_edge, shortest_edge(cage.vertices));
  for (const Vec2& v : options.vertices ? std::vector<Vec2>{} : cage.vertices) {  // lattice points
    EXPECT_EQ(v.x / cage.lattice, std::round(v.x / cage.lattice));
    EXPECT_EQ(v.y / cage.lattice, std::round(v.y / cage.lattice));
  }
  if (options.vertices) {
    EXPECT_EQ(int(cage.vertices.size()), *options.vertices);
  }
  if (check_bounds) {
    expect_cage_bounds(cage.vertices, image, options.alpha, options.margin,
                       options.margin + cage.tolerance + 1.0);
  }
}

std::vector<std::pair<std::string, Image>> edge_test_images() {
  return {{"blob", alpha_image(96, 80, blob(46, 40, 24))},
          {"two shapes", alpha_image(120, 60,
                                     [](double x, double y) {
                                       return std::max(blob(30, 30, 16)(x, y),
                                                       blob(90, 30, 14)(x, y));
                                     })},
          {"ring", alpha_image(80, 80, [](double x, double y) {
             const double r = std::hypot(x - 40, y - 40);
             return std::min(28 - r, r - 14) / 1.5 + 0.5;
           })}};
}

TEST(TraceCage, NoEdgeIsShorterThanTheMinimumAtAnyTolerance) {
  for (const auto& [name, image] : edge_test_images()) {
    for (const double margin : {0.0, 4.0}) {
      for (const double tolerance : {0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0}) {
        SCOPED_TRACE(::testing::Message()
                     << name << " margin " << margin << " tolerance " << tolerance);
        TraceOptions options;
        options.margin = margin;
        options.tolerance = tolerance;
        expect_minimum_edge(image, options, margin == 4.0 && name != "two shapes");
      }
    }
  }
}

TEST(TraceCage, NoEdgeIsShorterThanTheMinimumWithAnExactCount) {
  for (const auto& [name, image] : edge_test_images()) {
    for (const int n : {8, 24}) {
      SCOPED_TRACE(::testing::Message() << name << " vertices " << n);
      TraceOptions options;
      options.vertices = n;
      expect_minimum_edge(image, options, name != "two shapes");
    }
  }
}

Image example_image(const std::string& name) {
  return read_source_image(std::string(MORPHOX_SOURCE_DIR) + "/examples/" + name);
}

Image crop(const Image& image, int x0, int y0, int width, int height) {
  Image part(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 4; ++c) part.at(x, y)[c] = image.at(x0 + x, y0 + y)[c];
    }
  }
  return part;
}

TEST(TraceCage, StarOfExampleOneKeepsTheMinimumEdge) {
  const Image image = example_image("01_star_to_circle/star.png");  // 512², ≈ 0.4 s a trace
  for (const double tolerance : {0.0, 1.0, 3.0, 6.0}) {
    SCOPED_TRACE(tolerance);
    TraceOptions options;
    options.tolerance = tolerance;
    expect_minimum_edge(image, options, false);
  }
  // Its sharp points, where the simplification left edges of 0.75 px, with the bounds checked.
  const Image tip = crop(image, 224, 40, 64, 96);
  for (const double margin : {0.0, 4.0}) {
    for (const double tolerance : {0.0, 1.0}) {
      SCOPED_TRACE(::testing::Message() << "tip, margin " << margin << " tolerance " << tolerance);
      TraceOptions options;
      options.margin = margin;
      options.tolerance = tolerance;
      expect_minimum_edge(tip, options, true);
    }
  }
}

TEST(TraceCage, CreatureOfExampleSevenKeepsTheMinimumEdge) {
  const Image image = example_image("07_traced/creature.png");
  for (const double tolerance : {0.0, 0.5, 1.0, 3.0, 6.0}) {
    SCOPED_TRACE(tolerance);
    TraceOptions options;
    options.tolerance = tolerance;
    expect_minimum_edge(image, options, tolerance == 1.0);
  }
  TraceOptions as_in_the_example;  // cage: {trace: {margin: 4, vertices: 24}}
  as_in_the_example.vertices = 24;
  expect_minimum_edge(image, as_in_the_example, true);
}

// Shapes that make slivers: thin slanted lines, speckle, spiky stars, thin crosses and
// checkerboard discs (diagonal-only contacts), each with random parameters.
Image sliver_prone_shape(int kind, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = u(rng), b = u(rng);
  const std::uint32_t seed = rng();
  return alpha_image(48, 40, [=](double x, double y) {
    const double dx = x - 24, dy = y - 20, r = std::hypot(dx, dy);
    switch (kind) {
      case 0:
        return std::abs(dy - dx * (a - 0.5) * 3) < 0.5 + b ? 1.0 : 0.0;
      case 1: {
        const std::uint32_t h =
            (std::uint32_t(x) * 2654435761u) ^ (std::uint32_t(y) * 40503u) ^ seed;
        return (h >> 7) % 7 == 0 && std::abs(dx) < 14 && std::abs(dy) < 12 ? 1.0 : 0.0;
      }
      case 2:
        return r < 6 + 10 * std::pow(std::abs(std::cos(3.5 * std::atan2(dy, dx))), 8 + 20 * a)
                   ? 1.0
                   : 0.0;
      case 3:
        return (std::abs(dx) < 1 + 3 * a && std::abs(dy) < 12) ||
                       (std::abs(dy) < 0.5 + b && std::abs(dx) < 15)
                   ? 1.0
                   : 0.0;
      default:
        return (long(x) + long(y)) % 2 == 0 && r < 5 + 8 * a ? 1.0 : 0.0;
    }
  });
}

TEST(TraceCage, NoEdgeIsShorterThanTheMinimumOnSliverProneShapes) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 10; ++trial) {
    const Image image = sliver_prone_shape(trial % 5, rng);
    for (const double margin : {0.0, 0.3, 4.0}) {
      for (const double tolerance : {0.0, 1.0, 2.0, 5.0, 8.0}) {
        SCOPED_TRACE(::testing::Message()
                     << "shape " << trial << " margin " << margin << " tolerance " << tolerance);
        TraceOptions options;
        options.margin = margin;
        options.tolerance = tolerance;
        const TracedCage cage = trace_cage(image, options);
        expect_minimum_edge(image, options, cage.shapes == 1);
      }
    }
  }
}

TEST(TraceCage, TooManyVerticesForTheMinimumEdgeIsAnError) {
  // A 3 px dot: its cage is a few px around, far too short for 400 edges of 1 px or more.
  const Image image = alpha_image(
      16, 16, [](double x, double y) { return std::hypot(x - 8, y - 8) < 1.6 ? 1.0 : 0.0; });
  TraceOptions options;
  options.margin = 0.0;
  options.vertices = 400;
  try {
    trace_cage(image, options);
    FAIL() << "expected a TraceError";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("too many for this shape; edges of at least 1 px allow"),
              std::string::npos)
        << e.what();
  }
}

TEST(TraceCage, ExactVertexCount) {
  const Image image = alpha_image(96, 80, blob(46, 40, 24));
  for (int n : {6, 12, 24, 80}) {
    SCOPED_TRACE(n);
    TraceOptions options;
    options.vertices = n;
    const TracedCage cage = trace_cage(image, options);
    ASSERT_EQ(int(cage.vertices.size()), n);
    expect_cage_bounds(cage.vertices, image, kVisibleAlpha, options.margin,
                       options.margin + cage.tolerance + 1.0);
  }
}

TEST(TraceCage, VertexCountOutOfRangeIsAnError) {
  const Image image = alpha_image(32, 32, blob(16, 16, 8));
  TraceOptions options;
  options.vertices = 2;
  EXPECT_THROW(trace_cage(image, options), TraceError);
  // Fewer than the simplification reaches at the widest tolerance searched: a clear error.
  options.vertices = 3;
  try {
    trace_cage(image, options);
    FAIL() << "expected TraceError";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("too few for this shape"), std::string::npos);
  }
  options.vertices = 8;
  const TracedCage cage = trace_cage(image, options);
  ASSERT_EQ(cage.vertices.size(), 8u);
  expect_cage_bounds(cage.vertices, image, kVisibleAlpha, 4.0, 4.0 + cage.tolerance + 1.0);
}

TEST(TraceCage, IsDeterministic) {
  const Image image = alpha_image(96, 80, blob(46, 40, 24));
  TraceOptions options;
  options.vertices = 17;
  const TracedCage a = trace_cage(image, options);
  const TracedCage b = trace_cage(image, options);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i], b.vertices[i]);
  }
  // Vertices lie on the quarter-pixel lattice or halfway (split edges): exact decimals.
  for (const Vec2& v : a.vertices) {
    EXPECT_EQ(v.x * 8, std::round(v.x * 8));
    EXPECT_EQ(v.y * 8, std::round(v.y * 8));
  }
}

// The alpha plane alone (read_alpha) traces the image's cage, bit for bit.
TEST(TraceCage, AnAlphaPlaneTracesAsItsImage) {
  for (const auto& [name, image] : edge_test_images()) {
    SCOPED_TRACE(name);
    AlphaPlane alpha{image.width(), image.height(), {}};
    for (std::size_t i = 3; i < image.pixels().size(); i += 4) {
      alpha.alpha.push_back(image.pixels()[i]);
    }
    TraceOptions options;
    options.vertices = 12;
    const TracedCage a = trace_cage(image, options), b = trace_cage(alpha, options);
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.tolerance, b.tolerance);
    EXPECT_EQ(a.shapes, b.shapes);
  }
  AlphaPlane short_plane{4, 4, std::vector<float>(15, 1.0f)};
  EXPECT_THROW(trace_cage(short_plane, {}), TraceError);
}

// The regions are computed in parallel row blocks: the cage is the same on one thread.
TEST(TraceCage, IsTheSameForAnyThreadCount) {
  const Image image = alpha_image(120, 60, [](double x, double y) {
    return std::max(blob(30, 30, 16)(x, y), blob(90, 30, 14)(x, y));
  });
  for (const int vertices : {0, 10}) {
    TraceOptions options;
    options.tolerance = 2.0;
    if (vertices) options.vertices = vertices;
    TracedCage one, two;
    TaskArena(1).run([&] { one = trace_cage(image, options); });
    TaskArena(2).run([&] { two = trace_cage(image, options); });
    EXPECT_EQ(one.vertices, two.vertices);
  }
}

// Large images (what the run-length regions are for): a 2048² ten-pointed star with a 1 px
// anti-aliased edge, one shape, and seven wobbly blobs apart, bridged into one cage, as alpha
// planes. The promises are checked as on the small images (expect_large_cage_bounds), by
// tolerance and with --vertices as init asks (16) and at the top of the usual range (256).
AlphaPlane large_star(int size) {
  std::vector<Vec2> star;
  for (int k = 0; k < 10; ++k) {
    const double a = -std::numbers::pi / 2 + std::numbers::pi * k / 5,
                 r = size * (k % 2 ? 0.164 : 0.39);
    star.push_back({size / 2.0 + r * std::cos(a), size / 2.0 + r * std::sin(a)});
  }
  AlphaPlane plane{size, size, std::vector<float>(std::size_t(size) * std::size_t(size))};
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      double d = 1e300;
      for (std::size_t i = 0; i < star.size(); ++i) {
        d = std::min(d, distance_to_segment(p, star[i], star[(i + 1) % star.size()]));
      }
      if (point_in_polygon(star, p)) d = -d;
      plane.alpha[std::size_t(y) * std::size_t(size) + std::size_t(x)] =
          float(std::clamp(0.5 - d, 0.0, 1.0));
    }
  }
  return plane;
}

AlphaPlane large_blobs(int size) {
  const std::array<std::array<double, 3>, 7> blobs{{{0.2, 0.2, 0.12},
                                                    {0.55, 0.18, 0.09},
                                                    {0.84, 0.26, 0.1},
                                                    {0.24, 0.62, 0.14},
                                                    {0.6, 0.55, 0.11},
                                                    {0.86, 0.78, 0.08},
                                                    {0.45, 0.88, 0.05}}};
  AlphaPlane plane{size, size, std::vector<float>(std::size_t(size) * std::size_t(size))};
  for (const auto& [bx, by, br] : blobs) {
    const auto alpha = blob(bx * size, by * size, br * size);
    const int x0 = int((bx - 1.4 * br) * size), x1 = int((bx + 1.4 * br) * size);
    const int y0 = int((by - 1.4 * br) * size), y1 = int((by + 1.4 * br) * size);
    for (int y = std::max(0, y0); y < std::min(size, y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(size, x1); ++x) {
        float& a = plane.alpha[std::size_t(y) * std::size_t(size) + std::size_t(x)];
        a = std::max(a, float(std::clamp(alpha(x + 0.5, y + 0.5), 0.0, 1.0)));
      }
    }
  }
  return plane;
}

TEST(TraceCage, LargeImagesKeepEveryPromise) {
  const AlphaPlane star = large_star(2048), blobs = large_blobs(2048);
  for (const auto& [name, plane, shapes] :
       {std::tuple{"star", &star, 1}, std::tuple{"blobs", &blobs, 7}}) {
    for (const int vertices : {0, 16, 256}) {
      for (const double margin : {0.0, 4.0}) {
        SCOPED_TRACE(::testing::Message()
                     << name << " vertices " << vertices << " margin " << margin);
        TraceOptions options;
        options.margin = margin;
        if (vertices) options.vertices = vertices;
        const TracedCage cage = trace_cage(*plane, options);
        EXPECT_EQ(cage.shapes, shapes);
        EXPECT_EQ(cage.bridges, shapes - 1);
        if (vertices) {
          EXPECT_EQ(int(cage.vertices.size()), vertices);
        }
        EXPECT_EQ(cage.lattice, expected_lattice(cage.tolerance));
        EXPECT_EQ(cage.min_edge, expected_min_edge(cage.tolerance));
        EXPECT_GE(shortest_edge(cage.vertices), cage.min_edge);
        expect_large_cage_bounds(cage.vertices, *plane, options.alpha, margin,
                                 shapes == 1 ? margin + cage.tolerance + 1.0 : 0.0);
      }
    }
  }
}

// The row blocks of a large image's regions are computed in parallel: the same cage on one
// thread, bridges and bisection included.
TEST(TraceCage, LargeImagesAreTheSameForAnyThreadCount) {
  const AlphaPlane blobs = large_blobs(2048);
  TraceOptions options;
  options.vertices = 16;
  TracedCage one, two;
  TaskArena(1).run([&] { one = trace_cage(blobs, options); });
  TaskArena(2).run([&] { two = trace_cage(blobs, options); });
  EXPECT_EQ(one.vertices, two.vertices);
  EXPECT_EQ(one.tolerance, two.tolerance);
}

TEST(TraceCage, SeparateShapesAreBridgedIntoOneCage) {
  auto two = [a = blob(20, 24, 10), b = blob(70, 40, 14)](double x, double y) {
    return std::max(a(x, y), b(x, y));
  };
  const Image image = alpha_image(96, 64, two);
  TraceOptions options;
  const TracedCage cage = trace_cage(image, options);
  EXPECT_EQ(cage.shapes, 2);
  EXPECT_EQ(cage.bridges, 1);
  ASSERT_TRUE(is_simple_polygon(cage.vertices));
  const auto v = testing::visible_pixels(image, kVisibleAlpha);
  for (const auto& [x, y] : v.rim) {
    ASSERT_TRUE(point_in_polygon(cage.vertices, {x + 0.5, y + 0.5}));
    ASSERT_GE(testing::clearance(cage.vertices, x, y), options.margin - 1e-9);
  }
}

TEST(TraceCage, LargestKeepsOnlyTheBiggestShape) {
  auto two = [a = blob(20, 24, 10), b = blob(70, 40, 14)](double x, double y) {
    return std::max(a(x, y), b(x, y));
  };
  const Image image = alpha_image(96, 64, two);
  const Image big = alpha_image(96, 64, blob(70, 40, 14));
  TraceOptions options;
  options.largest = true;
  const TracedCage cage = trace_cage(image, options);
  EXPECT_EQ(cage.shapes, 2);
  EXPECT_EQ(cage.bridges, 0);
  EXPECT_FALSE(point_in_polygon(cage.vertices, {20, 24}));
  expect_cage_bounds(cage.vertices, big, kVisibleAlpha, options.margin,
                     options.margin + options.tolerance + 1.0);
}

TEST(TraceCage, HolesAreFilled) {
  auto ring = [](double x, double y) {
    const double r = std::hypot(x - 32, y - 32);
    return (r > 10 && r < 24) ? 1.0 : 0.0;
  };
  const Image image = alpha_image(64, 64, ring);
  const TracedCage cage = trace_cage(image, {});
  EXPECT_TRUE(point_in_polygon(cage.vertices, {32, 32}));
  expect_cage_bounds(cage.vertices, image, kVisibleAlpha, 4.0, 6.0);
}

TEST(TraceCage, AThresholdAboveTheSoftEdgeTracesInside) {
  const Image image = alpha_image(96, 80, blob(46, 40, 24));
  TraceOptions options;
  options.alpha = 0.9;
  const TracedCage cage = trace_cage(image, options);
  expect_cage_bounds(cage.vertices, image, 0.9, 4.0, 6.0);
  EXPECT_LT(cage.visible_pixels, trace_cage(image, {}).visible_pixels);
}

TEST(TraceCage, TransparentImageIsAClearError) {
  const Image image(20, 10);
  try {
    trace_cage(image, {});
    FAIL() << "expected TraceError";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("fully transparent"), std::string::npos) << e.what();
  }
}

TEST(TraceCage, BadOptionsNameTheOption) {
  TraceOptions options;
  options.margin = -1;
  EXPECT_NE(trace_options_error(options).find("margin:"), std::string::npos);
  options = {};
  options.alpha = 1.0;
  EXPECT_NE(trace_options_error(options).find("alpha:"), std::string::npos);
  options = {};
  options.tolerance = -0.5;
  EXPECT_NE(trace_options_error(options).find("tolerance:"), std::string::npos);
  EXPECT_EQ(trace_options_error({}), "");
}

TEST(TraceCage, EightAndSixteenBitFiles) {
  testing::TempDir dir;
  // 16-bit: alpha 200/65535 is visible (it rounds to 1/255), 100/65535 is not.
  Image image(40, 30);
  for (int y = 8; y < 20; ++y) {
    for (int x = 10; x < 26; ++x) image.at(x, y)[3] = 1.0f;
  }
  image.at(30, 12)[3] = 200.0f / 65535.0f;
  image.at(34, 25)[3] = 100.0f / 65535.0f;
  write_frame(dir.file("a16.png"), image, {.depth = OutputDepth::uint16, .fps = {24, 1}});
  const Image read16 = read_source_image(dir.file("a16.png"));
  const TracedCage c16 = trace_cage(read16, {});
  EXPECT_TRUE(point_in_polygon(c16.vertices, {30.5, 12.5}));
  EXPECT_FALSE(point_in_polygon(c16.vertices, {34.5, 25.5}));
  expect_cage_bounds(c16.vertices, read16, kVisibleAlpha, 4.0, 6.0);

  write_frame(dir.file("a8.png"), image, {.depth = OutputDepth::uint8, .fps = {24, 1}});
  const Image read8 = read_source_image(dir.file("a8.png"));
  const TracedCage c8 = trace_cage(read8, {});
  EXPECT_EQ(c8.visible_pixels, 12 * 16 + 1);
  EXPECT_EQ(c8.vertices, c16.vertices);
}

}  // namespace
}  // namespace morphox

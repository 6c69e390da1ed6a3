// Data passes: st (Nuke STMap convention), coverage and forward motion vectors, and their EXR
// layout. The st pass is checked from outside with OpenImageIO's own st_warp.

#include "renderer/render/frame_passes.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <string>

#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/sequence.h"
#include "scene/scene_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

// A smooth source (so that two bilinear reconstructions agree closely), opaque.
Image smooth_image(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      p[0] = 0.5f + 0.4f * float(std::sin(x * 0.15) * std::cos(y * 0.11));
      p[1] = float(x) / float(width);
      p[2] = float(y) / float(height);
      p[3] = 1.0f;
    }
  }
  return image;
}

// A scene over a 96 × 80 source: a 4-vertex cage (or `cage`, YAML), frame 1 at rest, frame 2
// `pose2` (YAML).
Scene passes_scene(const std::string& pose2, const std::string& extra = "",
                   const std::string& output = "out.####.exr",
                   const std::string& cage = "[[16, 14], [78, 18], [82, 66], [12, 62]]") {
  const std::string text = "morphox: 1\nimage: src.png\ncage: " + cage +
                           "\ncoordinates: {exterior: clear, mesh: {spacing: 6}}\n"
                           "timeline:\n  keys:\n    - {frame: 1, pose: rest}\n"
                           "    - {frame: 2, pose: " +
                           pose2 + "}\n" + extra + "output: {path: " + output +
                           ", passes: [rgba, st, coverage, motion]}\n";
  SceneLoadResult r = load_scene_string(text, "s.yaml", ".");
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : format_diagnostic(r.errors[0]));
  return r.scene;
}

TEST(FramePasses, StOfTheRestPoseIsTheStMapIdentity) {
  Scene scene = passes_scene("rest");
  scene.coordinates.exterior = Exterior::deform;
  const PreparedScene prepared = prepare_scene(scene, smooth_image(96, 80));
  const RenderedFrame frame = render_frame_with_passes(prepared, 1.0);
  const FramePasses& p = frame.passes;
  ASSERT_EQ(p.st.size(), 2u * 96 * 80);
  for (int j = 0; j < 80; ++j) {
    for (int i = 0; i < 96; ++i) {
      const std::size_t at = 2 * (std::size_t(j) * 96 + i);
      ASSERT_NEAR(p.st[at], (i + 0.5) / 96.0, 1e-6) << i << "," << j;
      ASSERT_NEAR(p.st[at + 1], 1.0 - (j + 0.5) / 80.0, 1e-6) << i << "," << j;
    }
  }
}

TEST(FramePasses, StWarpOfTheSourceReproducesTheRenderedFrame) {
  const Scene scene =
      passes_scene("{from: rest, rotate: {degrees: 12}, move: {0: [6, -3], 2: [-5, 4]}}");
  const Image source = smooth_image(96, 80);
  const PreparedScene prepared = prepare_scene(scene, source);
  const RenderedFrame frame = render_frame_with_passes(prepared, 2.0);
  const int w = frame.rgba.width(), h = frame.rgba.height();
  ASSERT_EQ(frame.passes.st.size(), std::size_t(w) * h * 2);

  OIIO::ImageBuf src(OIIO::ImageSpec(source.width(), source.height(), 4, OIIO::TypeDesc::FLOAT),
                     const_cast<float*>(source.pixels().data()));
  OIIO::ImageBuf st(OIIO::ImageSpec(w, h, 2, OIIO::TypeDesc::FLOAT),
                    const_cast<float*>(frame.passes.st.data()));
  OIIO::ImageBuf warped;
  // flip_t: the map is Nuke-style (t up); OIIO's st_warp reads t down unless told.
  ASSERT_TRUE(OIIO::ImageBufAlgo::st_warp(warped, src, st, "triangle", 0.0f, 0, 1, false, true))
      << warped.geterror();

  // Interior pixels: every pixel of their 5×5 neighbourhood covered, so no silhouette edge
  // (where st_warp's footprint reaches uncovered st values) is involved.
  const std::vector<std::int32_t> counts =
      coverage_counts(prepared, prepared.timeline.pose_at(2.0));
  auto covered = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && counts[std::size_t(y) * w + x] > 0;
  };
  double worst = 0.0;
  int compared = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bool interior = true;
      for (int dy = -2; dy <= 2 && interior; ++dy) {
        for (int dx = -2; dx <= 2 && interior; ++dx) interior = covered(x + dx, y + dy);
      }
      if (!interior) continue;
      float expected[4];
      warped.getpixel(x, y, expected, 4);
      const float* got = frame.rgba.at(x, y);
      for (int c = 0; c < 4; ++c) worst = std::max(worst, double(std::abs(got[c] - expected[c])));
      ++compared;
    }
  }
  EXPECT_GT(compared, 1500);
  // Both sides reconstruct the same smooth source at the same positions; what remains is the
  // difference between OIIO's filtered lookup and morphox's bilinear one.
  EXPECT_LT(worst, 0.01) << "over " << compared << " pixels";
}

TEST(FramePasses, MotionOfAPureTranslationIsTheTranslation) {
  const Scene scene = passes_scene("{from: rest, translate: [7.25, -3.5]}");
  const PreparedScene prepared = prepare_scene(scene, smooth_image(96, 80));
  const RenderedFrame frame = render_frame_with_passes(prepared, 1.0);
  const std::vector<std::int32_t> counts =
      coverage_counts(prepared, prepared.timeline.pose_at(1.0));
  const FramePasses::Plane& m = frame.passes.motion;
  ASSERT_EQ(m.size(), counts.size() * 2);
  int moving = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] > 0) {
      // u right; v up in Nuke's orientation: the image moves 3.5 px up the screen.
      ASSERT_NEAR(m[2 * i], 7.25, 1e-4) << i;
      ASSERT_NEAR(m[2 * i + 1], 3.5, 1e-4) << i;
      ++moving;
    } else {
      ASSERT_EQ(m[2 * i], 0.0f);
      ASSERT_EQ(m[2 * i + 1], 0.0f);
    }
  }
  EXPECT_GT(moving, 2000);
  // At the last key nothing moves any more (the timeline holds the last pose).
  const RenderedFrame last = render_frame_with_passes(prepared, 2.0);
  for (float v : last.passes.motion) ASSERT_EQ(v, 0.0f);
}

// The area of `polygon` inside pixel (x, y) ([x, x + 1] × [y, y + 1]): the polygon clipped to
// each side of the pixel in turn (Sutherland–Hodgman, which leaves the right area for any
// simple polygon against a convex window), then the shoelace formula.
double area_in_pixel(std::vector<Vec2> polygon, int x, int y) {
  // Keeps the part of `polygon` where dot(n, p) ≤ c.
  auto keep = [&polygon](Vec2 n, double c) {
    std::vector<Vec2> kept;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      const double da = dot(n, a) - c, db = dot(n, b) - c;
      if (da <= 0.0) kept.push_back(a);
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
        kept.push_back(a + (da / (da - db)) * (b - a));
    }
    polygon = std::move(kept);
  };
  keep({-1, 0}, -x);
  keep({1, 0}, x + 1.0);
  keep({0, -1}, -y);
  keep({0, 1}, y + 1.0);
  return polygon.size() < 3 ? 0.0 : std::abs(signed_area(polygon));
}

// The coverage pass against an independent count: the exact area of the warped region in every
// pixel. For an affine pose, mean value coordinates reproduce the map exactly (linear
// precision, docs/math.md §4.2), so the warped region is the affine image of the cage, a polygon
// the test computes itself. The cage is not convex, so reflex corners are included.
//
// Tolerance. Pixels the region's boundary does not reach lie wholly inside or outside it, and
// the pass gives them 1 or 0 from their centre, exactly (snapping moves vertices by at most
// 1/512 px, far less than the 0.5 px between a centre and the pixel's sides). Boundary pixels get
// the exact area inside the deformed boundary (math.md §4.6), computed in double and stored as
// float (≤ 3·10⁻⁸), so what remains is where that boundary lies. The float coordinate table
// moves deformed vertices by at most 2⁻²⁴·Σ|c|·max motion (math.md §4.2, "The table in 32-bit
// floats"): 8·10⁻⁷ px for this pose's 14 px (Σ|c| = 1 inside this cage, whose mean value
// coordinates are positive there); the pose-basis table (§4.8) applies an affine pose in double,
// exactly. A boundary moved by δ changes a pixel's area by at most √2·δ: 1.2·10⁻⁶, so 10⁻⁵.
// (Pixel-centre coverage alone is off by up to 0.5 on the boundary.)
TEST(FramePasses, CoverageIsTheExactAreaOfTheWarpedRegionInEachPixel) {
  const std::vector<Vec2> cage = {{14, 12}, {80, 16}, {84, 64}, {50, 40}, {12, 62}};
  // A(p) = M·p + t, orientation kept (det M = 1.04 > 0), image inside the 96 × 80 canvas.
  auto affine = [](Vec2 p) {
    return Vec2{0.9 * p.x + 0.25 * p.y - 6.3, -0.2 * p.x + 1.1 * p.y + 5.45};
  };
  std::vector<Vec2> region;
  std::ostringstream cage_text, pose_text;
  cage_text << std::setprecision(17) << "[";
  pose_text << std::setprecision(17) << "[";
  for (const Vec2 p : cage) {
    region.push_back(affine(p));
    cage_text << (region.size() > 1 ? ", " : "") << "[" << p.x << ", " << p.y << "]";
    pose_text << (region.size() > 1 ? ", " : "") << "[" << region.back().x << ", "
              << region.back().y << "]";
  }
  cage_text << "]";
  pose_text << "]";
  const Scene scene = passes_scene(pose_text.str(), "", "out.####.exr", cage_text.str());
  const PreparedScene prepared = prepare_scene(scene, smooth_image(96, 80));
  const RenderedFrame frame = render_frame_with_passes(prepared, 2.0);
  const auto& coverage = frame.passes.coverage;
  ASSERT_EQ(coverage.size(), std::size_t(96) * 80);

  double worst = 0.0, covered = 0.0;
  int partial = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 96; ++x) {
      const double exact = area_in_pixel(region, x, y);
      const float c = coverage[std::size_t(y) * 96 + x];
      worst = std::max(worst, std::abs(c - exact));
      partial += exact > 0.0 && exact < 1.0;
      covered += c;
    }
  }
  EXPECT_GT(partial, 200);  // the boundary (~260 px long) crosses that many pixels
  EXPECT_NEAR(covered, std::abs(signed_area(region)), 0.01);
  EXPECT_LE(worst, 1e-5);
}

TEST(FramePasses, OnlyTheRequestedPassesAreRendered) {
  Scene scene = passes_scene("rest");
  scene.output.passes = {Pass::st};
  const PreparedScene prepared = prepare_scene(scene, smooth_image(96, 80));
  const RenderedFrame frame = render_frame_with_passes(prepared, 1.0);
  EXPECT_TRUE(frame.rgba.pixels().empty());
  EXPECT_EQ(frame.rgba.width(), 96);
  EXPECT_FALSE(frame.passes.st.empty());
  EXPECT_TRUE(frame.passes.coverage.empty());
  EXPECT_TRUE(frame.passes.motion.empty());
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(FramePasses, ExrHoldsNamedFloatLayersInOnePart) {
  TempDir dir;
  Scene scene = passes_scene("{from: rest, translate: [4, 2]}");
  scene.output.path = dir.file("out.####.exr");
  const PreparedScene prepared = prepare_scene(scene, smooth_image(96, 80));
  SequenceJob options;
  options.frames = {1};
  options.output_pattern = scene.output.path;
  render_sequence(prepared, options);

  auto in = OIIO::ImageInput::open(dir.file("out.0001.exr"));
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  const std::vector<std::string> expected = {"R",         "G",         "B",    "A",   "coverage.A",
                                             "forward.u", "forward.v", "st.s", "st.t"};
  ASSERT_EQ(spec.channelnames, expected);
  for (int c = 0; c < spec.nchannels; ++c) {
    EXPECT_EQ(spec.channelformat(c), c < 4 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT)
        << spec.channelnames[c];
  }
  EXPECT_EQ(spec.alpha_channel, 3);
  EXPECT_FALSE(in->seek_subimage(1, 0));  // a single part
  std::vector<float> pixels(std::size_t(spec.width) * spec.height * 9);
  ASSERT_TRUE(in->seek_subimage(0, 0));
  ASSERT_TRUE(in->read_image(0, 0, 0, 9, OIIO::TypeDesc::FLOAT, pixels.data()));
  in->close();
  // The data survive exactly (float), in the documented channels.
  const RenderedFrame frame = render_frame_with_passes(prepared, 1.0);
  for (std::size_t i = 0; i < std::size_t(spec.width) * spec.height; ++i) {
    ASSERT_EQ(pixels[9 * i + 4], frame.passes.coverage[i]);
    ASSERT_EQ(pixels[9 * i + 5], frame.passes.motion[2 * i]);
    ASSERT_EQ(pixels[9 * i + 6], frame.passes.motion[2 * i + 1]);
    ASSERT_EQ(pixels[9 * i + 7], frame.passes.st[2 * i]);
    ASSERT_EQ(pixels[9 * i + 8], frame.passes.st[2 * i + 1]);
  }

  // Same bytes with one thread as with all of them.
  const std::string all_threads = file_bytes(dir.file("out.0001.exr"));
  {
    ThreadLimit serial(1);
    options.output_pattern = dir.file("serial.####.exr");
    render_sequence(prepared, options);
  }
  EXPECT_EQ(file_bytes(dir.file("serial.0001.exr")), all_threads);
}

TEST(FramePasses, PngOutputRefusesDataPasses) {
  const std::string text =
      "morphox: 1\nimage: src.png\ncage: [[0, 0], [9, 0], [0, 9]]\n"
      "output:\n  path: out.####.png\n  passes: [rgba, st]\n";
  SceneLoadResult r = load_scene_string(text, "s.yaml", ".");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].location.line, 6);
  EXPECT_EQ(r.errors[0].location.column, 18);
  EXPECT_NE(r.errors[0].message.find("needs an .exr output"), std::string::npos);
  // The writer refuses too, for code that skips the scene checks.
  TempDir dir;
  const std::vector<float> values(2, 0.0f);
  const DataLayer layer{"st", {"s", "t"}, values};
  EXPECT_THROW(write_frame(dir.file("x.png"), Image(1, 1), {}, nullptr, {&layer, 1}), ImageIoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.png")));
}

TEST(FramePasses, InverseMappingRefusesDataPasses) {
  const std::string text =
      "morphox: 1\nimage: src.png\ncage: [[0, 0], [9, 0], [0, 9]]\n"
      "coordinates: {mapping: inverse}\n"
      "output: {path: out.####.exr, passes: [rgba, motion]}\n";
  SceneLoadResult r = load_scene_string(text, "s.yaml", ".");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].location.line, 5);
  EXPECT_NE(r.errors[0].message.find("needs coordinates.mapping: forward"), std::string::npos)
      << r.errors[0].message;
}

}  // namespace
}  // namespace morphox

// Filters through the whole frame renderer: identity poses, a squashed checkerboard against
// the box-filtered reference, and linear-light averaging down to the 8-bit PNG byte.

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::make_scene;

// Opaque black/white checkerboard with square cells of `cell` pixels.
Image checkerboard(int width, int height, int cell) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float v = ((x / cell + y / cell) % 2) ? 1.0f : 0.0f;
      float* p = image.at(x, y);
      p[0] = p[1] = p[2] = v;
      p[3] = 1.0f;
    }
  }
  return image;
}

// A smooth opaque image: the identity test's ewa tolerance is for band-limited content.
Image smooth_image(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      p[0] = float(x) / float(width);
      p[1] = float(y) / float(height);
      p[2] = 0.5f + 0.25f * float(std::sin(0.15 * x) * std::cos(0.11 * y));
      p[3] = 1.0f;
    }
  }
  return image;
}

std::vector<Vec2> rectangle(double w, double h) {
  return {{0, 0}, {w, 0}, {w, h}, {0, h}};
}

// Scene: the whole `w` × `h` source inside a rectangular cage (exterior clear), posed by
// scaling it by 1/squash about the origin onto a (w/squash) × (h/squash) canvas.
Scene squash_scene(int w, int h, int squash, Filter filter) {
  Scene scene = make_scene(rectangle(w, h), Exterior::clear, filter);
  scene.canvas.size = std::array<int, 2>{w / squash, h / squash};
  return scene;
}

Pose squashed(const std::vector<Vec2>& cage, int squash) {
  Pose pose;
  for (Vec2 v : cage) pose.push_back((1.0 / squash) * v);
  return pose;
}

// RMS over all pixels and channels 0–2 of the frame against the box-filtered reference:
// each output pixel's value is the source averaged over its preimage (squash × squash texels).
double aliasing_rms(const Image& frame, const Image& source, int squash) {
  double sum = 0.0;
  std::size_t count = 0;
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        double box = 0.0;
        for (int j = 0; j < squash; ++j) {
          for (int i = 0; i < squash; ++i) box += source.at(x * squash + i, y * squash + j)[c];
        }
        box /= squash * squash;
        const double d = frame.at(x, y)[c] - box;
        sum += d * d;
        ++count;
      }
    }
  }
  return std::sqrt(sum / double(count));
}

// Identity pose, every filter, forward mean value over the whole image (exterior deform):
// nearest, bilinear and bicubic are interpolating, so they return the source at pixel centres
// (1e-6: the mesh map is the identity only up to rounding); ewa's unit reconstruction Gaussian
// blurs, which on smooth content stays within 2e-3.
TEST(FilterRender, IdentityPoseReproducesTheSourceWithEveryFilter) {
  const Image source = smooth_image(64, 48);
  const std::vector<Vec2> cage = {{6, 8},   {30, 4},  {58, 10}, {50, 24},
                                  {59, 42}, {32, 36}, {20, 44}, {10, 30}};
  const struct {
    Filter filter;
    double tolerance;
  } cases[] = {{Filter::nearest, 1e-6},
               {Filter::bilinear, 1e-6},
               {Filter::bicubic, 1e-6},
               {Filter::ewa, 2e-3}};
  for (const auto& c : cases) {
    SCOPED_TRACE(int(c.filter));
    const Scene scene = make_scene(cage, Exterior::deform, c.filter);
    const PreparedScene prepared = prepare_scene(scene, source);
    const Image out = render_pose(prepared, scene.cage);
    double worst = 0.0;
    for (int y = 1; y < 47; ++y) {
      for (int x = 1; x < 63; ++x) {
        for (int k = 0; k < 4; ++k) {
          worst = std::max(worst, double(std::abs(out.at(x, y)[k] - source.at(x, y)[k])));
        }
      }
    }
    EXPECT_LE(worst, c.tolerance);
    // The outermost ring too: alpha stays 1 at the image's edge (no fade at identity).
    for (int x = 0; x < 64; ++x) EXPECT_NEAR(out.at(x, 0)[3], 1.0f, 1e-6) << x;
  }
}

// A 3-px checkerboard squashed 8× (both axes): each output pixel's preimage is an 8 × 8 block
// that holds a varying mix of black and white. ewa is within 0.03 RMS of the box-filtered
// reference; bilinear point-samples the pattern and aliases (RMS ≈ 0.4), more than 4× worse.
TEST(FilterRender, EwaOnASquashedCheckerboardMatchesTheBoxFilteredReference) {
  const int w = 256, h = 256, squash = 8;
  const Image source = checkerboard(w, h, 3);
  double rms[2] = {0, 0};
  const Filter filters[2] = {Filter::ewa, Filter::bilinear};
  for (int k = 0; k < 2; ++k) {
    const Scene scene = squash_scene(w, h, squash, filters[k]);
    const PreparedScene prepared = prepare_scene(scene, source);
    const Image out = render_pose(prepared, squashed(scene.cage, squash));
    rms[k] = aliasing_rms(out, source, squash);
  }
  RecordProperty("ewa_rms", std::to_string(rms[0]));
  RecordProperty("bilinear_rms", std::to_string(rms[1]));
  EXPECT_LE(rms[0], 0.03) << "bilinear " << rms[1];
  EXPECT_GE(rms[1], 4.0 * rms[0]);
}

double srgb_from_linear(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

// The colour test (issue 6): a 1-px black/white checkerboard squashed 8× is mid-grey in linear
// light (0.5), which is 8-bit sRGB 188 — not 128, the result of averaging sRGB codes. Written
// through the PNG path and read back; the byte is recovered exactly from the decoded value
// (read_source_image linearises the sRGB file).
TEST(FilterRender, SquashedFineCheckerboardIsLinearMidGreyInThePng) {
  const int w = 256, h = 256, squash = 8;
  const Scene scene = squash_scene(w, h, squash, Filter::ewa);
  const PreparedScene prepared = prepare_scene(scene, checkerboard(w, h, 1));
  const Image out = render_pose(prepared, squashed(scene.cage, squash));
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) ASSERT_NEAR(out.at(x, y)[0], 0.5f, 0.01f) << x << "," << y;
  }
  testing::TempDir dir;
  const std::string path = dir.file("grey.png");
  write_frame(path, out, FrameWriteSettings{});
  const Image back = read_source_image(path);
  for (int y = 0; y < back.height; ++y) {
    for (int x = 0; x < back.width; ++x) {
      const long byte = std::lround(255.0 * srgb_from_linear(back.at(x, y)[0]));
      ASSERT_NEAR(byte, 188, 1) << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace morphox

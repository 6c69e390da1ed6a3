// Filters through the whole frame renderer: identity poses, a squashed checkerboard against
// the box-filtered reference, and linear-light averaging down to the 8-bit PNG byte.

#include <gtest/gtest.h>

#include <cmath>

#include "core/polygon.h"
#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::make_scene;

// The filter a scene gets when it names none.
const Filter kDefaultFilter = Scene{}.sampling.filter;

double srgb_from_linear(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}
double linear_from_srgb(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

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
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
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
// (1e-6: the mesh map is the identity only up to rounding); adaptive snaps onto texel centres
// and is exact; ewa's unit reconstruction Gaussian blurs, which on smooth content stays within
// 2e-3.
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
               {Filter::ewa, 2e-3},
               {Filter::adaptive, 0.0}};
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

// The colour test (issue 6): a 1-px black/white checkerboard squashed is mid-grey in linear
// light (0.5), which is 8-bit sRGB 188 — not 128, the result of averaging sRGB codes. With the
// default filter, squashed 8× and 3× on both axes and 4× along one: mean within 0.02 of 188/255
// and standard deviation ≤ 0.01 (sRGB units), written through the PNG path and read back (the
// byte is recovered exactly from the decoded value: read_source_image linearises the sRGB file).
TEST(FilterRender, SquashedFineCheckerboardIsLinearMidGreyInThePng) {
  const int size = 240;
  const struct { int sx, sy; } squashes[] = {{8, 8}, {3, 3}, {4, 1}};
  for (const auto& q : squashes) {
    SCOPED_TRACE(std::to_string(q.sx) + "x" + std::to_string(q.sy));
    Scene scene = make_scene(rectangle(size, size), Exterior::clear, kDefaultFilter);
    scene.canvas.size = std::array<int, 2>{size / q.sx, size / q.sy};
    const PreparedScene prepared = prepare_scene(scene, checkerboard(size, size, 1));
    Pose pose;
    for (Vec2 v : scene.cage) pose.push_back({v.x / q.sx, v.y / q.sy});
    const Image out = render_pose(prepared, pose);
    testing::TempDir dir;
    const std::string path = dir.file("grey.png");
    write_frame(path, out, FrameWriteSettings{});
    const Image back = read_source_image(path);
    double sum = 0.0, sum2 = 0.0;
    for (int y = 0; y < back.height(); ++y) {
      for (int x = 0; x < back.width(); ++x) {
        const double v = srgb_from_linear(back.at(x, y)[0]);
        sum += v, sum2 += v * v;
      }
    }
    const double n = double(back.width()) * back.height(), mean = sum / n;
    const double sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    RecordProperty("mean_" + std::to_string(q.sx) + "x" + std::to_string(q.sy),
                   std::to_string(mean * 255));
    EXPECT_NEAR(mean, 188.0 / 255.0, 0.02);
    EXPECT_LE(sd, 0.01);
  }
}

// An opaque-and-transparent "icon" with hard edges and every byte value: an 8-bit sRGB PNG
// written from bytes (straight alpha), so the test goes through the real colour path.
std::string write_icon_png(const testing::TempDir& dir, int size) {
  Image image(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      float* p = image.at(x, y);
      const int dx = x - size / 2, dy = y - size / 2;
      const bool disc = dx * dx + dy * dy < (size / 3) * (size / 3);
      const bool bar = std::abs(dx + dy) < size / 10;
      const int alpha = disc ? 255 : (bar ? (x * 37 + y) % 256 : 0);
      const int bytes[3] = {(x * 5 + y * 3) % 256, (x * y) % 256, (255 - x) % 256};
      for (int c = 0; c < 3; ++c) p[c] = float(linear_from_srgb(bytes[c] / 255.0) * alpha / 255.0);
      p[3] = float(alpha / 255.0);
    }
  }
  const std::string path = dir.file("icon.png");
  write_frame(path, image, FrameWriteSettings{});
  return path;
}

// The rest pose with the default filter gives back the source: a 128 × 128 icon PNG, cage
// with a 4 px margin. Inside the cage (exterior: clear) and everywhere (exterior: deform) the
// frame equals the decoded source bit for bit, and its PNG decodes to the same values (so the
// bytes are those of the source; fully transparent pixels have no colour in premultiplied
// form and come out as 0, 0, 0, 0).
TEST(FilterRender, RestPoseWithTheDefaultFilterReproducesAnEightBitSourceExactly) {
  const int size = 128, margin = 4;
  testing::TempDir dir;
  const Image source = read_source_image(write_icon_png(dir, size));
  const std::vector<Vec2> boxed = {{double(margin), double(margin)},
                                   {double(size - margin), double(margin)},
                                   {double(size - margin), double(size - margin)},
                                   {double(margin), double(size - margin)}};
  const std::vector<Vec2> star = {{20, 10},   {64, 30},  {110, 8},  {96, 64},
                                  {118, 120}, {64, 100}, {12, 116}, {30, 64}};
  for (const Exterior exterior : {Exterior::clear, Exterior::deform}) {
    SCOPED_TRACE(exterior == Exterior::clear ? "clear" : "deform");
    const Scene scene =
        make_scene(exterior == Exterior::clear ? boxed : star, exterior, kDefaultFilter);
    const PreparedScene prepared = prepare_scene(scene, source);
    const Image out = render_pose(prepared, scene.cage);
    const int lo = exterior == Exterior::clear ? margin : 0;
    const int hi = exterior == Exterior::clear ? size - margin : size;
    const std::string path = dir.file("frame.png");
    write_frame(path, out, FrameWriteSettings{});
    const Image back = read_source_image(path);
    long differing = 0;
    for (int y = lo; y < hi; ++y) {
      for (int x = lo; x < hi; ++x) {
        for (int c = 0; c < 4; ++c) {
          differing += out.at(x, y)[c] != source.at(x, y)[c];
          differing += back.at(x, y)[c] != source.at(x, y)[c];
        }
      }
    }
    EXPECT_EQ(differing, 0);
  }
}

// The same for a float source (linear, premultiplied, values over the whole [0, 1] range and
// partial alpha): within 1e-6 inside the cage and, with exterior: deform, everywhere.
TEST(FilterRender, RestPoseWithTheDefaultFilterReproducesAFloatSource) {
  const int size = 96;
  Image source = testing::pattern_image(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      if ((x / 7 + y / 5) % 3 == 0) source.at(x, y)[3] = source.at(x, y)[0] = 0.0f;
      if ((x / 7 + y / 5) % 3 == 0) source.at(x, y)[1] = source.at(x, y)[2] = 0.0f;
    }
  }
  const std::vector<Vec2> cage = {{8, 6},   {50, 20}, {90, 4}, {80, 50},
                                  {92, 90}, {48, 76}, {6, 88}, {20, 48}};
  for (const Exterior exterior : {Exterior::clear, Exterior::deform}) {
    SCOPED_TRACE(exterior == Exterior::clear ? "clear" : "deform");
    const Scene scene = make_scene(cage, exterior, kDefaultFilter);
    const PreparedScene prepared = prepare_scene(scene, source);
    const Image out = render_pose(prepared, scene.cage);
    double worst = 0.0;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        // Inside the cage: the pixel's four corners are.
        const bool inside =
            exterior == Exterior::deform || (point_in_polygon(cage, {double(x), double(y)}) &&
                                             point_in_polygon(cage, {x + 1.0, double(y)}) &&
                                             point_in_polygon(cage, {double(x), y + 1.0}) &&
                                             point_in_polygon(cage, {x + 1.0, y + 1.0}));
        if (!inside) continue;
        for (int c = 0; c < 4; ++c) {
          worst = std::max(worst, double(std::abs(out.at(x, y)[c] - source.at(x, y)[c])));
        }
      }
    }
    EXPECT_LE(worst, 1e-6);
  }
}

// An integer translation and a rotation by 90° (about a texel corner) with the default filter
// reproduce the moved source exactly: pixel centres land on texel centres.
TEST(FilterRender, IntegerTranslationAndQuarterTurnAreExactWithTheDefaultFilter) {
  const int size = 64;
  const Image source = testing::pattern_image(size, size);
  const std::vector<Vec2> cage = {{4, 6}, {40, 2}, {60, 10}, {56, 58}, {30, 50}, {3, 60}};
  const Scene scene = make_scene(cage, Exterior::deform, kDefaultFilter);
  const PreparedScene prepared = prepare_scene(scene, source);
  const int tx = 7, ty = -3;
  Pose moved, turned;
  for (Vec2 v : cage) {
    moved.push_back({v.x + tx, v.y + ty});
    turned.push_back({double(size) - v.y, v.x});  // (x, y) → (64 − y, x)
  }
  const Image out_moved = render_pose(prepared, moved);
  const Image out_turned = render_pose(prepared, turned);
  long differing = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      // Pixel (x, y) of the source lands on (x + tx, y + ty) and on (63 − y, x).
      const int mx = x + tx, my = y + ty;
      for (int c = 0; c < 4; ++c) {
        if (mx < size && my >= 0) differing += out_moved.at(mx, my)[c] != source.at(x, y)[c];
        differing += out_turned.at(size - 1 - y, x)[c] != source.at(x, y)[c];
      }
    }
  }
  EXPECT_EQ(differing, 0);
}

// Sum of squared forward differences (channels 0–2) over the pixels [b, size − b)².
double gradient_energy(const Image& image, int border) {
  double sum = 0.0;
  for (int y = border; y < image.height() - border; ++y) {
    for (int x = border; x < image.width() - border; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double dx = image.at(x + 1, y)[c] - image.at(x, y)[c];
        const double dy = image.at(x, y + 1)[c] - image.at(x, y)[c];
        sum += dx * dx + dy * dy;
      }
    }
  }
  return sum;
}

// 2× magnification: the default filter is as sharp as bicubic — gradient energy (the sum of
// squared pixel differences) within 5 % of bicubic's — and rings no more than its clamp allows:
// every output value lies within the source's range, colour at most alpha.
TEST(FilterRender, TwiceMagnifiedIsAsSharpAsBicubicWithoutRinging) {
  const int size = 48;
  Image source = testing::pattern_image(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      if ((x / 6 + y / 6) % 2) continue;  // hard-edged blocks of white over the pattern
      float* p = source.at(x, y);
      p[0] = p[1] = p[2] = p[3] = 1.0f;
    }
  }
  double energy[2];
  const Filter filters[2] = {kDefaultFilter, Filter::bicubic};
  for (int k = 0; k < 2; ++k) {
    Scene scene = make_scene(rectangle(size, size), Exterior::deform, filters[k]);
    scene.canvas.size = std::array<int, 2>{2 * size, 2 * size};
    const PreparedScene prepared = prepare_scene(scene, source);
    Pose pose;
    for (Vec2 v : scene.cage) pose.push_back(2.0 * v);
    const Image out = render_pose(prepared, pose);
    energy[k] = gradient_energy(out, 4);
    float lo = 1.0f, hi = 0.0f;
    for (float v : source.pixels()) lo = std::min(lo, v), hi = std::max(hi, v);
    for (int y = 0; y < out.height(); ++y) {
      for (int x = 0; x < out.width(); ++x) {
        const float* p = out.at(x, y);
        for (int c = 0; c < 4; ++c) {
          ASSERT_GE(p[c], lo) << x << "," << y;
          ASSERT_LE(p[c], hi) << x << "," << y;
          if (c < 3) {
            ASSERT_LE(p[c], p[3] + 1e-6f) << x << "," << y;
          }
        }
      }
    }
  }
  RecordProperty("energy_ratio_to_bicubic", std::to_string(energy[0] / energy[1]));
  EXPECT_NEAR(energy[0] / energy[1], 1.0, 0.05);
}

// A zone plate 0.5 + 0.5·cos(π(x² + y²)/1024) (local frequency x/1024 cycles per texel along x,
// up to 0.5 at x = 512) squashed 4× along x. Where the source's frequency along x is above
// 1.25× the output's Nyquist (0.125 cycles per texel), an ideal filter gives the mean, so the
// RMS deviation from 0.5 there measures aliasing. The default aliases no more than ewa, and
// both far less than bilinear.
TEST(FilterRender, ZonePlateSquashedAlongOneAxisAliasesNoMoreThanEwa) {
  const int w = 512, h = 128, squash = 4;
  Image source(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double v =
          0.5 + 0.5 * std::cos(3.14159265358979323846 * (double(x) * x + double(y) * y) / 1024.0);
      float* p = source.at(x, y);
      p[0] = p[1] = p[2] = float(v);
      p[3] = 1.0f;
    }
  }
  const Filter filters[3] = {kDefaultFilter, Filter::ewa, Filter::bilinear};
  double rms[3];
  for (int k = 0; k < 3; ++k) {
    Scene scene = make_scene(rectangle(w, h), Exterior::deform, filters[k]);
    scene.canvas.size = std::array<int, 2>{w / squash, h};
    const PreparedScene prepared = prepare_scene(scene, source);
    Pose pose;
    for (Vec2 v : scene.cage) pose.push_back({v.x / squash, v.y});
    const Image out = render_pose(prepared, pose);
    double sum = 0.0;
    long count = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < out.width() - 1; ++x) {
        const double fx = (squash * (x + 0.5)) / 1024.0;
        if (fx <= 1.25 * 0.125) continue;
        const double d = out.at(x, y)[0] - 0.5;
        sum += d * d, ++count;
      }
    }
    rms[k] = std::sqrt(sum / double(count));
  }
  RecordProperty("alias_rms_default", std::to_string(rms[0]));
  RecordProperty("alias_rms_ewa", std::to_string(rms[1]));
  RecordProperty("alias_rms_bilinear", std::to_string(rms[2]));
  EXPECT_LE(rms[0], rms[1]) << "ewa " << rms[1] << ", bilinear " << rms[2];
  EXPECT_LE(rms[1], 0.5 * rms[2]);
}

// A smoothly varying squash: vertical stripes (0.3 cycles per texel) in an animation whose
// horizontal footprint σ goes from 0.8 (stretched 1.25×) to 1.6 (squashed; the stripes are then
// just below the output's Nyquist) in steps of 0.01, through the transition at σ = 1. The
// stripes' amplitude (RMS about the mean over the frame's middle) relative to bicubic's in the
// same frame — the sharp reference, which also has the same phase effects, e.g. full amplitude
// at σ = 1 exactly where pixels land on texel centres — must be 1 until the filter starts and
// then change smoothly from frame to frame: a switch from interpolation to ewa anywhere in the
// range would jump by more than 0.2.
TEST(FilterRender, StripeAmplitudeChangesSmoothlyThroughTheTransition) {
  const int w = 256, h = 40;
  Image source(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double v = 0.5 + 0.5 * std::cos(2.0 * 3.14159265358979323846 * 0.3 * (x + 0.5));
      float* p = source.at(x, y);
      p[0] = p[1] = p[2] = float(v);
      p[3] = 1.0f;
    }
  }
  auto amplitudes = [&](Filter filter) {
    Scene scene = make_scene(rectangle(w, h), Exterior::deform, filter);
    scene.canvas.size = std::array<int, 2>{int(w / 0.8) + 1, h};
    const PreparedScene prepared = prepare_scene(scene, source);
    std::vector<double> amplitude;
    for (int step = 0; step <= 80; ++step) {
      const double sigma = 0.8 + 0.01 * step;
      Pose pose;
      for (Vec2 v : scene.cage) pose.push_back({v.x / sigma, v.y});
      const Image out = render_pose(prepared, pose);
      const int x0 = int(0.1 * w / sigma), x1 = int(0.9 * w / sigma);
      double sum = 0.0, sum2 = 0.0;
      for (int y = 4; y < h - 4; ++y) {
        for (int x = x0; x < x1; ++x) {
          const double v = out.at(x, y)[0];
          sum += v, sum2 += v * v;
        }
      }
      const double n = double(x1 - x0) * (h - 8), mean = sum / n;
      amplitude.push_back(std::sqrt(std::max(0.0, sum2 / n - mean * mean)));
    }
    return amplitude;
  };
  const std::vector<double> ours = amplitudes(kDefaultFilter);
  const std::vector<double> sharp = amplitudes(Filter::bicubic);
  std::vector<double> ratio(ours.size());
  for (std::size_t i = 0; i < ours.size(); ++i) ratio[i] = ours[i] / sharp[i];
  double largest_step = 0.0;
  for (std::size_t i = 1; i < ratio.size(); ++i) {
    largest_step = std::max(largest_step, std::abs(ratio[i] - ratio[i - 1]));
  }
  RecordProperty("largest_frame_step", std::to_string(largest_step));
  RecordProperty("ratio_first_last",
                 std::to_string(ratio.front()) + " " + std::to_string(ratio.back()));
  for (int i = 0; i <= 30; ++i) EXPECT_NEAR(ratio[std::size_t(i)], 1.0, 1e-3) << i;  // σ ≤ 1.1
  EXPECT_LT(ratio.back(), 0.9);  // filtered by σ = 1.6
  EXPECT_LT(largest_step, 0.03);
}

}  // namespace
}  // namespace morphox

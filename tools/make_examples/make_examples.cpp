// Draws the example source images: a textured five-pointed star and a textured L shape on
// transparent backgrounds, antialiased by 8×8 supersampling.
//
//   morphox_make_examples EXAMPLES_DIR
//
// writes EXAMPLES_DIR/01_star_to_circle/star.png, EXAMPLES_DIR/02_l_to_rectangle/l.png,
// EXAMPLES_DIR/03_green_partial/figure.png, EXAMPLES_DIR/07_traced/creature.png and the plate
// and parts of EXAMPLES_DIR/08_shot.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "core/polygon.h"
#include "renderer/image/image_io.h"

namespace {

using morphox::Image;
using morphox::Vec2;

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec2> star_outline(Vec2 c, double outer, double inner) {
  std::vector<Vec2> star;
  for (int k = 0; k < 10; ++k) {
    // Tip 0 points straight up (−y on screen); vertices go clockwise on screen.
    const double angle = -kPi / 2 + k * kPi / 5;
    const double r = k % 2 == 0 ? outer : inner;
    star.push_back({c.x + r * std::cos(angle), c.y + r * std::sin(angle)});
  }
  return star;
}

// Flat bands and grid lines: easy to read under deformation, small as a PNG.
using Texture = std::function<void(Vec2, float rgb[3])>;

void band_texture(Vec2 p, Vec2 centre, float rgb[3]) {
  static const float kPalette[6][3] = {{0.90f, 0.20f, 0.15f}, {0.95f, 0.60f, 0.10f},
                                       {0.95f, 0.85f, 0.20f}, {0.30f, 0.70f, 0.30f},
                                       {0.20f, 0.45f, 0.85f}, {0.50f, 0.25f, 0.70f}};
  const double r = std::hypot(p.x - centre.x, p.y - centre.y);
  const float* c = kPalette[int(r / 24.0) % 6];
  const bool grid = std::fmod(std::abs(p.x), 32.0) < 2.0 || std::fmod(std::abs(p.y), 32.0) < 2.0;
  for (int k = 0; k < 3; ++k) rgb[k] = grid ? 0.05f : c[k];
}

// Linear-light premultiplied image of `shape` filled with `texture`.
Image draw(int width, int height, const std::vector<Vec2>& shape, const Texture& texture) {
  Image image(width, height);
  constexpr int kSub = 8;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float sum[4] = {0, 0, 0, 0};
      for (int sy = 0; sy < kSub; ++sy) {
        for (int sx = 0; sx < kSub; ++sx) {
          const Vec2 p{x + (sx + 0.5) / kSub, y + (sy + 0.5) / kSub};
          if (!morphox::point_in_polygon(shape, p)) continue;
          float rgb[3];
          texture(p, rgb);
          for (int k = 0; k < 3; ++k) sum[k] += std::pow(rgb[k], 2.2f);  // sRGB-ish → linear
          sum[3] += 1.0f;
        }
      }
      float* px = image.at(x, y);
      for (int k = 0; k < 4; ++k) px[k] = sum[k] / (kSub * kSub);
    }
  }
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: morphox_make_examples EXAMPLES_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    const Vec2 centre{256, 256};
    const Image star = draw(512, 512, star_outline(centre, 200, 84),
                            [&](Vec2 p, float rgb[3]) { band_texture(p, centre, rgb); });
    morphox::write_frame(dir + "/01_star_to_circle/star.png", star, {});

    const std::vector<Vec2> l_shape = {{44, 44},   {106, 44},  {106, 154},
                                       {212, 154}, {212, 212}, {44, 212}};
    const Image l = draw(256, 256, l_shape, [&](Vec2 p, float rgb[3]) {
      band_texture(p, Vec2{44, 212}, rgb);
    });
    morphox::write_frame(dir + "/02_l_to_rectangle/l.png", l, {});

    // A figure (head, torso, one arm reaching right) for the Green partial-cage example.
    const std::vector<Vec2> figure = {{95, 55},   {125, 55},  {125, 88},  {140, 90},
                                      {140, 110}, {230, 110}, {230, 130}, {140, 130},
                                      {140, 200}, {80, 200},  {80, 90},   {95, 88}};
    const Image f = draw(256, 256, figure, [&](Vec2 p, float rgb[3]) {
      band_texture(p, Vec2{110, 120}, rgb);
    });
    morphox::write_frame(dir + "/03_green_partial/figure.png", f, {});

    // An organic shape for the traced-cage example: a wobbly body and a round head that
    // overlaps it (one shape, curved all round, with a neck), the head drawn over the body.
    auto polar = [](Vec2 c, double r, double sy, auto wobble) {
      std::vector<Vec2> outline;
      for (int i = 0; i < 720; ++i) {
        const double t = 2 * std::numbers::pi * i / 720;
        const double radius = r * wobble(t);
        outline.push_back({c.x + radius * std::cos(t), c.y + sy * radius * std::sin(t)});
      }
      return outline;
    };
    const auto creature_texture = [&](Vec2 p, float rgb[3]) {
      band_texture(p, Vec2{160, 170}, rgb);
    };
    Image c =
        draw(320, 320,
             polar(Vec2{160, 206}, 100, 0.8,
                   [](double t) { return 1 + 0.12 * std::sin(3 * t) + 0.06 * std::cos(5 * t); }),
             creature_texture);
    const Image head =
        draw(320, 320,
             polar(Vec2{146, 96}, 56, 1.0, [](double t) { return 1 + 0.06 * std::sin(4 * t); }),
             creature_texture);
    for (std::size_t i = 0; i < c.pixels().size(); i += 4) {
      const float a = head.pixels()[i + 3];
      for (int k = 0; k < 4; ++k)
        c.pixels()[i + k] = head.pixels()[i + k] + (1 - a) * c.pixels()[i + k];
    }
    morphox::write_frame(dir + "/07_traced/creature.png", c, {});

    // A shot: a plate (sky bands over a gridded ground) and three parts, each on its own image:
    // a body, a head and an arm, drawn apart so that each layer moves on its own.
    const Image plate =
        draw(640, 360, {{0, 0}, {640, 0}, {640, 360}, {0, 360}}, [](Vec2 p, float rgb[3]) {
          static const float kSky[3][3] = {
              {0.55f, 0.75f, 0.95f}, {0.65f, 0.82f, 0.97f}, {0.75f, 0.88f, 0.98f}};
          if (p.y < 260) {
            const float* c = kSky[std::min(2, int(p.y / 90))];
            for (int k = 0; k < 3; ++k) rgb[k] = c[k];
            return;
          }
          const bool grid = std::fmod(p.x, 40.0) < 2.0 || std::fmod(p.y - 260, 25.0) < 2.0;
          const float ground[3] = {0.35f, 0.6f, 0.3f};
          for (int k = 0; k < 3; ++k) rgb[k] = grid ? 0.2f : ground[k];
        });
    morphox::write_frame(dir + "/08_shot/plate.png", plate, {});
    const auto part_texture = [](Vec2 centre) {
      return [centre](Vec2 p, float rgb[3]) { band_texture(p, centre, rgb); };
    };
    const Image body =
        draw(160, 200,
             polar(Vec2{80, 104}, 70, 1.3, [](double t) { return 1 + 0.05 * std::sin(3 * t); }),
             part_texture(Vec2{80, 104}));
    morphox::write_frame(dir + "/08_shot/body.png", body, {});
    const Image head_part = draw(
        100, 100, polar(Vec2{50, 50}, 44, 1.0, [](double t) { return 1 + 0.04 * std::sin(5 * t); }),
        part_texture(Vec2{50, 50}));
    morphox::write_frame(dir + "/08_shot/head.png", head_part, {});
    const Image arm =
        draw(128, 32, {{4, 6}, {110, 4}, {124, 16}, {110, 28}, {4, 26}}, part_texture(Vec2{4, 16}));
    morphox::write_frame(dir + "/08_shot/arm.png", arm, {});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "morphox_make_examples: %s\n", e.what());
    return 1;
  }
  return 0;
}

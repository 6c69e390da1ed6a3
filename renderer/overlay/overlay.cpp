#include "renderer/overlay/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/geometry.h"

namespace morphox {
namespace {

void blend_over(float* pixel, Colour colour, float coverage) {
  const float a = colour[3] * coverage;
  if (a <= 0.0f) return;
  for (int c = 0; c < 4; ++c) pixel[c] = colour[c] * coverage + pixel[c] * (1.0f - a);
}

// Draws `coverage(p)` (p a pixel centre) of `colour` over the pixels of the box [lo, hi].
template <typename Coverage>
void shade(Image& image, Vec2 lo, Vec2 hi, Colour colour, Coverage coverage) {
  const int x0 = std::max(0, int(std::floor(lo.x))), x1 = std::min(image.width() - 1, int(hi.x));
  const int y0 = std::max(0, int(std::floor(lo.y))), y1 = std::min(image.height() - 1, int(hi.y));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double c = std::clamp(coverage(Vec2{x + 0.5, y + 0.5}), 0.0, 1.0);
      if (c > 0.0) blend_over(image.at(x, y), colour, float(c));
    }
  }
}

// 3 × 5 dot glyphs, one row per 3 bits (top row first, leftmost dot the high bit).
struct Glyph {
  char c;
  std::uint8_t rows[5];
};
constexpr Glyph kGlyphs[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 2, 2}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'-', {0, 0, 7, 0, 0}}, {'.', {0, 0, 0, 0, 2}},
    {' ', {0, 0, 0, 0, 0}}, {'f', {3, 4, 6, 4, 4}}, {'/', {1, 1, 2, 4, 4}},
};

const Glyph* glyph_for(char c) {
  for (const Glyph& g : kGlyphs) {
    if (g.c == c) return &g;
  }
  return nullptr;
}

}  // namespace

void put_over_checkerboard(Image& image, int square) {
  const float light = 0.8f, dark = 0.55f;  // linear greys
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      float* p = image.at(x, y);
      const float grey = ((x / square + y / square) % 2 == 0) ? light : dark;
      const float under = 1.0f - p[3];
      for (int c = 0; c < 3; ++c) p[c] += grey * under;
      p[3] = 1.0f;
    }
  }
}

Image resized(const Image& image, double scale) {
  const int w = std::max(1, int(std::lround(image.width() * scale)));
  const int h = std::max(1, int(std::lround(image.height() * scale)));
  Image out(w, h);
  const double sx = double(image.width()) / w, sy = double(image.height()) / h;
  for (int oy = 0; oy < h; ++oy) {
    const double y0 = oy * sy, y1 = (oy + 1) * sy;
    for (int ox = 0; ox < w; ++ox) {
      const double x0 = ox * sx, x1 = (ox + 1) * sx;
      double sum[4] = {0, 0, 0, 0}, total = 0.0;
      for (int y = int(y0); y < std::min(image.height(), int(std::ceil(y1))); ++y) {
        const double wy = std::min(y1, y + 1.0) - std::max(y0, double(y));
        if (wy <= 0) continue;
        for (int x = int(x0); x < std::min(image.width(), int(std::ceil(x1))); ++x) {
          const double wxy = wy * (std::min(x1, x + 1.0) - std::max(x0, double(x)));
          if (wxy <= 0) continue;
          const float* p = image.at(x, y);
          for (int c = 0; c < 4; ++c) sum[c] += wxy * p[c];
          total += wxy;
        }
      }
      float* q = out.at(ox, oy);
      for (int c = 0; c < 4; ++c) q[c] = total > 0 ? float(sum[c] / total) : 0.0f;
    }
  }
  return out;
}

void paste(Image& image, const Image& top, int x, int y) {
  for (int j = std::max(0, -y); j < top.height() && y + j < image.height(); ++j) {
    for (int i = std::max(0, -x); i < top.width() && x + i < image.width(); ++i) {
      const float* p = top.at(i, j);
      blend_over(image.at(x + i, y + j), {p[0], p[1], p[2], p[3]}, 1.0f);
    }
  }
}

void draw_line(Image& image, Vec2 a, Vec2 b, double width, Colour colour) {
  const double r = width / 2;
  const Vec2 lo{std::min(a.x, b.x) - r - 1, std::min(a.y, b.y) - r - 1};
  const Vec2 hi{std::max(a.x, b.x) + r + 1, std::max(a.y, b.y) + r + 1};
  shade(image, lo, hi, colour, [&](Vec2 p) { return r + 0.5 - distance_to_segment(p, a, b); });
}

void draw_dot(Image& image, Vec2 centre, double radius, Colour colour) {
  const Vec2 span{radius + 1, radius + 1};
  shade(image, centre - span, centre + span, colour,
        [&](Vec2 p) { return radius + 0.5 - length(p - centre); });
}

std::array<int, 2> label_size(const std::string& text, int size) {
  return {(int(text.size()) * 4 + 1) * size, 7 * size};
}

void draw_label(Image& image, int x, int y, const std::string& text, int size, Colour colour,
                Colour background) {
  const auto [w, h] = label_size(text, size);
  auto fill = [&](int x0, int y0, int x1, int y1, Colour c) {
    for (int j = std::max(0, y0); j < std::min(image.height(), y1); ++j) {
      for (int i = std::max(0, x0); i < std::min(image.width(), x1); ++i) {
        blend_over(image.at(i, j), c, 1.0f);
      }
    }
  };
  fill(x, y, x + w, y + h, background);
  for (std::size_t k = 0; k < text.size(); ++k) {
    const Glyph* g = glyph_for(text[k]);
    if (!g) continue;
    for (int row = 0; row < 5; ++row) {
      for (int col = 0; col < 3; ++col) {
        if (!(g->rows[row] & (4 >> col))) continue;
        const int px = x + (int(k) * 4 + 1 + col) * size, py = y + (row + 1) * size;
        fill(px, py, px + size, py + size, colour);
      }
    }
  }
}

}  // namespace morphox

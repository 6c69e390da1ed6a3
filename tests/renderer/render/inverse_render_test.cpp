// render_inverse (coordinates.mapping: inverse): every output pixel centre is mapped back into
// the source through coordinates against the posed cage. Mean value at the rest pose is the
// identity map (linear precision), everywhere with `exterior: deform` and inside the pose polygon,
// antialiased along it, with `exterior: clear`; harmonic draws only the polygon's interior.

#include <gtest/gtest.h>

#include <algorithm>

#include <array>

#include "core/polygon.h"
#include "renderer/render/coverage.h"
#include "renderer/render/render_internal.h"
#include "tests/test_support.h"

namespace morphox::render_detail {
namespace {

using testing::arrow_cage;
using testing::make_scene;

// A non-convex 8-vertex cage inside a 64 × 48 image.
// An opaque copy of the test pattern: a boundary pixel's alpha is then its coverage alone.
Image opaque_pattern() {
  Image image = testing::pattern_image(64, 48);
  for (std::size_t i = 3; i < image.pixels().size(); i += 4) image.pixels()[i] = 1.0f;
  return image;
}

PreparedScene prepared_inverse(CoordinateMethod method, Exterior exterior,
                               std::array<float, 4> background = {0, 0, 0, 0}) {
  Scene scene = make_scene(arrow_cage(), exterior, Filter::nearest);
  scene.coordinates.method = method;
  scene.coordinates.mapping = Mapping::inverse;
  scene.canvas.background = background;
  return prepare_scene(scene, opaque_pattern());
}

TEST(InverseRender, MeanValueAtRestWithExteriorDeformIsTheSourceEverywhere) {
  const PreparedScene prepared = prepared_inverse(CoordinateMethod::mean_value, Exterior::deform);
  const Image out = render_inverse(prepared, arrow_cage());
  ASSERT_EQ(out.width(), 64);
  ASSERT_EQ(out.height(), 48);
  EXPECT_TRUE(std::ranges::equal(out.pixels(), prepared.source.pixels()));
}

TEST(InverseRender, MeanValueWithExteriorClearDrawsThePolygonAntialiasedOverTheBackground) {
  const std::array<float, 4> background{0.2f, 0.3f, 0.4f, 1.0f};
  const PreparedScene prepared =
      prepared_inverse(CoordinateMethod::mean_value, Exterior::clear, background);
  const Pose pose = arrow_cage();
  const Image out = render_inverse(prepared, pose);
  // render_coverage of an inverse render: the pose polygon's exact area per pixel.
  const std::vector<float> coverage = render_coverage(prepared, pose);
  const Rgba under = load_rgba(background.data());
  int inside = 0, outside = 0, edge = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const float c = coverage[std::size_t(y) * 64 + x];
      // The source (the identity map) weighted by the coverage, over the background.
      const Rgba sample = c * load_rgba(prepared.source.at(x, y));
      const Rgba want = c == 1.0f ? sample : sample + (1.0f - sample[3]) * under;
      for (int k = 0; k < 4; ++k) ASSERT_EQ(out.at(x, y)[k], want[k]) << x << "," << y;
      inside += c == 1.0f;
      outside += c == 0.0f;
      edge += c > 0.0f && c < 1.0f;
    }
  }
  EXPECT_GT(inside, 800);
  EXPECT_GT(outside, 600);
  EXPECT_GT(edge, 100);
}

TEST(InverseRender, HarmonicAtRestIsTheSourceInsideThePolygon) {
  const PreparedScene prepared = prepared_inverse(CoordinateMethod::harmonic, Exterior::clear);
  const Image out = render_inverse(prepared, arrow_cage());
  const std::vector<float> coverage = render_coverage(prepared, arrow_cage());
  int inside = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (coverage[std::size_t(y) * 64 + x] != 1.0f) continue;
      for (int k = 0; k < 4; ++k) ASSERT_EQ(out.at(x, y)[k], prepared.source.at(x, y)[k]);
      ++inside;
    }
  }
  EXPECT_GT(inside, 800);
}

TEST(InverseRender, HarmonicDrawsOnlyThePosePolygonsInterior) {
  const PreparedScene prepared = prepared_inverse(CoordinateMethod::harmonic, Exterior::clear);
  // A pose moved off its rest position: the map is no longer the identity.
  Pose pose = arrow_cage();
  for (Vec2& v : pose) v += Vec2{2.0, 1.5};
  pose[3] += Vec2{-3.0, 2.0};
  const Image out = render_inverse(prepared, pose);
  int drawn = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool in = point_in_polygon(pose, Vec2{x + 0.5, y + 0.5});
      const float alpha = out.at(x, y)[3];
      // Centres outside the polygon get at most the antialiased edge, centres inside at least.
      if (in) {
        ASSERT_GT(alpha, 0.0f) << x << "," << y;
      } else {
        ASSERT_LT(alpha, 1.0f) << x << "," << y;
      }
      drawn += alpha == 1.0f;
    }
  }
  EXPECT_GT(drawn, 800);
}

}  // namespace
}  // namespace morphox::render_detail

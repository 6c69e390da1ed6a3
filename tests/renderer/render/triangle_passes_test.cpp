// triangle_passes: one triangle's st and motion passes, computed two lanes at a time, are bit for
// bit the scalar expressions of docs/passes.md (st = (x / W, 1 − y / H) of the source position,
// motion = (to.x − x, y − to.y) of the next frame's position) at every pixel of a row, as the
// RGBA loop steps through it; each pass set writes its own planes and nothing else.

#include "renderer/render/triangle_passes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

namespace morphox::render_detail {
namespace {

constexpr int kWidth = 40, kHeight = 30;

std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}
std::uint32_t bits(float v) {
  return std::bit_cast<std::uint32_t>(v);
}

// One triangle placed on the canvas, with its source and next-frame positions.
struct OneTriangle {
  RestMesh mesh;
  DeformedMesh deformed;
  std::vector<Vec2> source, next;
};

OneTriangle random_triangle(std::mt19937& rng) {
  std::uniform_real_distribution<double> canvas(-30.0, 2000.0), offset(-200.0, 200.0),
      scale(0.2, 3.0);
  OneTriangle t;
  t.mesh.triangles = {{0, 1, 2}};
  t.deformed.mesh = &t.mesh;
  t.deformed.width = kWidth;
  t.deformed.height = kHeight;
  const double s = scale(rng);
  for (int k = 0; k < 3; ++k) {
    const Vec2 c{canvas(rng), canvas(rng)};
    t.deformed.canvas_vertices.push_back(c);
    t.source.push_back({s * c.x + offset(rng), 1.7 * c.y - s * c.x + offset(rng)});
    t.next.push_back({c.x + offset(rng) / 9, c.y + offset(rng) / 7});
  }
  return t;
}

TEST(TrianglePasses, RowsGiveTheScalarExpressionsBitForBit) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> row_of(0, 2000), col_of(-5, 2000), span(1, 9);
  MeshPassTargets targets;
  std::vector<float> st(2), motion(2);  // never written: st_at and motion_at only
  targets.st = st.data();
  targets.motion = motion.data();
  targets.inv_width = 1.0 / 1917;
  targets.inv_height = 1.0 / 1079;
  int pixels = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const OneTriangle t = random_triangle(rng);
    targets.next = t.next;
    const TrianglePasses<true, true> passes(targets, t.deformed, t.source, 0);
    const Affine source = t.deformed.map_to(t.source, 0), moved = t.deformed.map_to(t.next, 0);
    const int row = row_of(rng), first = col_of(rng), last = first + span(rng);
    auto r = passes.row(row, first);
    const double y = row + 0.5;
    for (int col = first; col < last; ++col, r.step(), ++pixels) {
      const double x = col + 0.5;
      const Double2 got_st = r.st_at(source.a * x, source.d * x), got_motion = r.motion_at();
      const Vec2 at_source = source.apply(x, y), at_next = moved.apply(x, y);
      ASSERT_EQ(bits(got_st[0]), bits(at_source.x * targets.inv_width)) << trial << " " << col;
      ASSERT_EQ(bits(got_st[1]), bits(1.0 - at_source.y * targets.inv_height)) << trial;
      ASSERT_EQ(bits(got_motion[0]), bits(at_next.x - x)) << trial << " " << col;
      ASSERT_EQ(bits(got_motion[1]), bits(y - at_next.y)) << trial << " " << col;
    }
  }
  EXPECT_GT(pixels, 9000);
}

// write() stores the float of each value into the planes of its pass set, at its pixel only.
template <bool kSt, bool kMotion>
void check_write(const OneTriangle& t) {
  std::vector<float> st(2 * kWidth * kHeight, -1.0f), motion(st);
  MeshPassTargets targets;
  targets.st = kSt ? st.data() : nullptr;
  targets.motion = kMotion ? motion.data() : nullptr;
  targets.next = t.next;
  targets.inv_width = 1.0 / 64;
  targets.inv_height = 1.0 / 48;
  const TrianglePasses<kSt, kMotion> passes(targets, t.deformed, t.source, 0);
  passes.write(17, 20);
  const Affine source = t.deformed.map_to(t.source, 0), moved = t.deformed.map_to(t.next, 0);
  const Vec2 x = source.apply(17.5, 20.5), y = moved.apply(17.5, 20.5);
  const std::size_t at = 2 * (20 * kWidth + 17);
  for (std::size_t i = 0; i < st.size(); ++i) {
    float want_st = -1.0f, want_motion = -1.0f;
    if (i == at) {
      want_st = kSt ? float(x.x * targets.inv_width) : -1.0f;
      want_motion = kMotion ? float(y.x - 17.5) : -1.0f;
    } else if (i == at + 1) {
      want_st = kSt ? float(1.0 - x.y * targets.inv_height) : -1.0f;
      want_motion = kMotion ? float(20.5 - y.y) : -1.0f;
    }
    ASSERT_EQ(bits(st[i]), bits(want_st)) << kSt << kMotion << " " << i;
    ASSERT_EQ(bits(motion[i]), bits(want_motion)) << kSt << kMotion << " " << i;
  }
}

TEST(TrianglePasses, EachPassSetWritesItsPlanesAtItsPixelOnly) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const OneTriangle t = random_triangle(rng);
    check_write<true, true>(t);
    check_write<true, false>(t);
    check_write<false, true>(t);
  }
}

TEST(TrianglePasses, WithPassSetNamesThePlanesTheTargetsHave) {
  float plane[2];
  auto set_of = [](const MeshPassTargets& targets) {
    int set = -1;
    with_pass_set(targets, [&](auto st, auto motion) { set = 2 * st + motion; });
    return set;
  };
  MeshPassTargets targets;
  EXPECT_EQ(set_of(targets), 0);
  targets.motion = plane;
  EXPECT_EQ(set_of(targets), 1);
  targets.st = plane;
  EXPECT_EQ(set_of(targets), 3);
  targets.motion = nullptr;
  EXPECT_EQ(set_of(targets), 2);
}

}  // namespace
}  // namespace morphox::render_detail

#include "renderer/trace/cage_regions.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/renderer/trace/trace_support.h"

namespace morphox::trace {
namespace {

using testing::alpha_image;
using testing::blob;

// The regions' promises by brute force: every cell within the margin of a visible pixel is
// required, every required cell is an outline cell (whole lattice blocks on a coarser
// lattice), and every outline cell lies within the outline radius of a visible cell centre.
TEST(CageRegions, RequiredCellsCoverTheMarginAndTheOutlineStaysWithinItsGap) {
  const Image image = alpha_image(48, 40, blob(24, 20, 12));
  const PixelMask mask = visible_pixels(image, 0.5 / 255);
  ASSERT_GT(mask.count, 100);
  const Frame frame = make_frame(mask, 8);
  for (const int lattice : {1, 2, 4}) {
    SCOPED_TRACE(lattice);
    const double margin = 2.0, gap = 1.0 + lattice * kRootTwo / kFine;
    const std::optional<Regions> regions = grow(frame, margin, gap, lattice, true);
    ASSERT_TRUE(regions);
    EXPECT_EQ(regions->shapes, 1);
    for (int y = 0; y < frame.visible.height; ++y) {
      for (int x = 0; x < frame.visible.width; ++x) {
        const Vec2 centre{frame.origin_x + (x + 0.5) / kFine, frame.origin_y + (y + 0.5) / kFine};
        double nearest = 1e300;
        for (int py = mask.y0; py < mask.y1; ++py) {
          for (int px = mask.x0; px < mask.x1; ++px) {
            if (mask.visible[std::size_t(py) * mask.width + px]) {
              nearest = std::min(nearest, testing::distance_to_pixel(centre, px, py));
            }
          }
        }
        // A cell's points are within √2/8 px of its centre.
        if (nearest + kRootTwo / (2 * kFine) <= margin) {
          ASSERT_TRUE(regions->required.in(x, y)) << x << "," << y;
        }
        if (regions->required.in(x, y)) {
          ASSERT_TRUE(regions->outline.in(x, y)) << x << "," << y;
        }
        if (regions->outline.in(x, y)) {
          ASSERT_LE(nearest, margin + gap + kRootTwo / kFine + 1e-9) << x << "," << y;
          const int bx = x / lattice * lattice, by = y / lattice * lattice;
          for (int j = 0; j < lattice; ++j) {
            for (int i = 0; i < lattice; ++i) ASSERT_TRUE(regions->outline.in(bx + i, by + j));
          }
        }
      }
    }
  }
}

TEST(CageRegions, SeparateShapesAreBridged) {
  const Image image = alpha_image(64, 32, [](double x, double y) {
    return std::max(blob(14, 16, 8)(x, y), blob(48, 16, 8)(x, y));
  });
  const Frame frame = make_frame(visible_pixels(image, 0.5 / 255), 6);
  const Regions bridged = *grow(frame, 1.0, 1.0, 1, true);
  EXPECT_EQ(bridged.shapes, 2);
  EXPECT_EQ(bridged.bridges, 1);
  int count = 0;
  label_components(bridged.required, count);
  EXPECT_EQ(count, 1);
  const Regions apart = *grow(frame, 1.0, 1.0, 1, false);
  EXPECT_EQ(apart.bridges, 0);
  label_components(apart.required, count);
  EXPECT_EQ(count, 2);
}

// Three shapes are joined by the minimum spanning tree of their nearest pixels: the shortest
// gap (between the two upper squares) is bridged straight across, from rim pixel centre to
// rim pixel centre, and the lower square by one of its two equal gaps.
TEST(CageRegions, BridgesJoinTheNearestPixelsOfNeighbouringShapes) {
  auto square = [](double cx, double cy) {
    return [cx, cy](double x, double y) {
      return std::abs(x - cx) < 6 && std::abs(y - cy) < 6 ? 1.0 : 0.0;
    };
  };
  const Image image = alpha_image(100, 80, [&](double x, double y) {
    return std::max({square(14, 16)(x, y), square(50, 16)(x, y), square(32, 62)(x, y)});
  });
  const Frame frame = make_frame(visible_pixels(image, 0.5 / 255), 6);
  const Regions regions = *grow(frame, 1.0, 1.0, 1, true);
  EXPECT_EQ(regions.shapes, 3);
  ASSERT_EQ(regions.bridges, 2);
  int straight = 0;
  for (const auto& [a, b] : regions.bridge_lines) {
    const Vec2 pa{a.x / kFine + frame.origin_x, a.y / kFine + frame.origin_y};
    const Vec2 pb{b.x / kFine + frame.origin_x, b.y / kFine + frame.origin_y};
    // The upper squares span pixels [8, 20) and [44, 56): centres 19.5 and 44.5 face each other.
    if (pa.y == pb.y) {
      ++straight;
      EXPECT_EQ(std::min(pa.x, pb.x), 19.5);
      EXPECT_EQ(std::max(pa.x, pb.x), 44.5);
    } else {
      EXPECT_GT(length(pb - pa), 25.0);  // down to the lower square
    }
  }
  EXPECT_EQ(straight, 1);
}

}  // namespace
}  // namespace morphox::trace

#include "renderer/preview/preview.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/parallel.h"
#include "renderer/overlay/overlay.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/render_pose.h"

namespace morphox {
namespace {

constexpr Colour kCage{0.9f, 0.75f, 0.05f, 1.0f};    // yellow
constexpr Colour kMesh{0.05f, 0.45f, 0.9f, 0.6f};    // translucent blue
constexpr Colour kEarlier{0.05f, 0.3f, 0.9f, 1.0f};  // onion skins before the frame
constexpr Colour kLater{0.9f, 0.1f, 0.05f, 1.0f};    // and after it

Colour faded(Colour c, float alpha) {
  return {c[0] * alpha, c[1] * alpha, c[2] * alpha, alpha};
}

void draw_outline(Image& image, const std::vector<Vec2>& points, double scale, Vec2 offset,
                  double width, Colour colour) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 a = (points[i] + offset) * scale;
    const Vec2 b = (points[(i + 1) % points.size()] + offset) * scale;
    draw_line(image, a, b, width, colour);
  }
}

}  // namespace

std::array<int, 2> preview_size(const PreparedScene& prepared, double scale) {
  return {std::max(1, int(std::lround(prepared.settings.canvas_width * scale))),
          std::max(1, int(std::lround(prepared.settings.canvas_height * scale)))};
}

Image preview_frame(const PreparedScene& prepared, int frame, const PreviewLook& look) {
  Image image = resized(render_frame(prepared, frame), look.scale);
  put_over_checkerboard(image, 8);
  const Vec2 offset = prepared.settings.canvas_offset;
  if (look.overlay == PreviewOverlay::mesh && !prepared.mesh.triangles.empty()) {
    const std::vector<Vec2> canvas =
        deformed_canvas_vertices(prepared, prepared.timeline.pose_at(frame));
    for (const auto& t : prepared.mesh.triangles) {
      draw_outline(image, {canvas[t[0]], canvas[t[1]], canvas[t[2]]}, look.scale, {0, 0}, 0.6,
                   kMesh);
    }
  }
  for (int k = look.onion; k >= 1; --k) {
    const float alpha = 0.7f * float(look.onion - k + 1) / float(look.onion + 1);
    if (frame - k >= look.first_frame) {
      draw_outline(image, prepared.timeline.pose_at(frame - k), look.scale, offset, 1.0,
                   faded(kEarlier, alpha));
    }
    if (frame + k <= look.last_frame) {
      draw_outline(image, prepared.timeline.pose_at(frame + k), look.scale, offset, 1.0,
                   faded(kLater, alpha));
    }
  }
  if (look.overlay != PreviewOverlay::none) {
    draw_outline(image, prepared.timeline.pose_at(frame), look.scale, offset, 1.5, kCage);
  }
  return image;
}

bool render_preview_frames(const PreparedScene& prepared, const std::vector<int>& frames,
                           const PreviewLook& look,
                           const std::function<void(std::size_t, Image&&)>& sink,
                           const std::atomic<bool>* cancel) {
  // A batch as wide as the thread pool keeps every core busy and at most that many frames in
  // memory, and the sink still sees them in order.
  const std::size_t batch = std::size_t(std::max(1, current_concurrency()));
  std::vector<Image> images;
  for (std::size_t start = 0; start < frames.size(); start += batch) {
    if (cancel && cancel->load()) return false;
    const std::size_t end = std::min(frames.size(), start + batch);
    images.assign(end - start, Image());
    parallel_for(start, end, [&](std::size_t i) {
      images[i - start] = preview_frame(prepared, frames[i], look);
    });
    for (std::size_t i = start; i < end; ++i) sink(i, std::move(images[i - start]));
  }
  return true;
}

std::vector<int> evenly_spaced(const std::vector<int>& frames, int count) {
  if (int(frames.size()) <= count) return frames;
  std::vector<int> picked;
  for (int i = 0; i < count; ++i) {
    const std::size_t at =
        count == 1 ? 0
                   : std::size_t(std::llround(double(i) * double(frames.size() - 1) / (count - 1)));
    picked.push_back(frames[at]);
  }
  return picked;
}

Image contact_sheet(const std::vector<Image>& tiles, const std::vector<int>& frames, int columns) {
  constexpr int kGap = 4;
  const int n = int(tiles.size());
  if (n == 0) return Image();
  columns = std::clamp(columns, 1, n);
  const int rows = (n + columns - 1) / columns;
  const int tw = tiles[0].width(), th = tiles[0].height();
  Image sheet(columns * tw + (columns + 1) * kGap, rows * th + (rows + 1) * kGap);
  for (std::size_t i = 0; i < sheet.pixels().size(); i += 4) {
    sheet.pixels()[i] = sheet.pixels()[i + 1] = sheet.pixels()[i + 2] = 0.02f;
    sheet.pixels()[i + 3] = 1.0f;
  }
  const int label = std::max(1, std::min(tw, th) / 80);
  for (int i = 0; i < n; ++i) {
    const int x = kGap + (i % columns) * (tw + kGap), y = kGap + (i / columns) * (th + kGap);
    paste(sheet, tiles[i], x, y);
    draw_label(sheet, x, y, std::to_string(frames[i]), label, {1, 1, 1, 1}, {0, 0, 0, 0.7f});
  }
  return sheet;
}

}  // namespace morphox

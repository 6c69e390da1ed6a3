#include "renderer/preview/preview.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "renderer/overlay/overlay.h"
#include "renderer/preview/video_pipe.h"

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

void draw_outlines(Image& image, const std::vector<PreviewOutline>& outlines, double scale,
                   double width, Colour colour) {
  for (const PreviewOutline& o : outlines) {
    draw_outline(image, o.points, scale, o.offset, width, colour);
  }
}

std::array<int, 2> preview_size(const PreviewSubject& subject, double scale) {
  return {std::max(1, int(std::lround(subject.width * scale))),
          std::max(1, int(std::lround(subject.height * scale)))};
}

Image preview_frame(const PreviewSubject& subject, int frame, const PreviewLook& look) {
  Image image = resized(subject.render(frame), look.scale);
  put_over_checkerboard(image, 8);
  if (look.overlay == PreviewOverlay::mesh) {
    for (const PreviewMesh& mesh : subject.meshes(frame)) {
      const std::vector<Vec2>& canvas = mesh.vertices;
      for (const auto& t : mesh.triangles) {
        draw_outline(image, {canvas[t[0]], canvas[t[1]], canvas[t[2]]}, look.scale, {0, 0}, 0.6,
                     kMesh);
      }
    }
  }
  for (int k = look.onion; k >= 1; --k) {
    const float alpha = 0.7f * float(look.onion - k + 1) / float(look.onion + 1);
    if (frame - k >= look.first_frame) {
      draw_outlines(image, subject.cages(frame - k), look.scale, 1.0, faded(kEarlier, alpha));
    }
    if (frame + k <= look.last_frame) {
      draw_outlines(image, subject.cages(frame + k), look.scale, 1.0, faded(kLater, alpha));
    }
  }
  if (look.overlay != PreviewOverlay::none) {
    draw_outlines(image, subject.cages(frame), look.scale, 1.5, kCage);
  }
  return image;
}

bool render_preview_frames(const PreviewSubject& subject, const std::vector<int>& frames,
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
      images[i - start] = preview_frame(subject, frames[i], look);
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

std::optional<PreviewKind> preview_kind(const std::string& path) {
  if (is_video_path(path)) return PreviewKind::video;
  std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".gif") return PreviewKind::gif;
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return PreviewKind::sheet;
  return std::nullopt;
}

namespace {

constexpr double kFitWidth = 1280.0;

// The look of the frames: the scale that fits kFitWidth unless one is given, the onion skins
// kept within the frames previewed.
PreviewLook look_for(const PreviewSubject& subject, const std::vector<int>& frames,
                     PreviewKind kind, int columns, const PreviewSettings& settings) {
  PreviewLook look;
  const double fit =
      kind == PreviewKind::sheet ? (kFitWidth - 4.0 * (columns + 1)) / columns : kFitWidth;
  look.scale = settings.scale > 0 ? settings.scale : std::min(1.0, fit / subject.width);
  look.overlay = settings.overlay;
  look.onion = settings.onion;
  look.first_frame = *std::min_element(frames.begin(), frames.end());
  look.last_frame = *std::max_element(frames.begin(), frames.end());
  return look;
}

}  // namespace

PreviewReport write_preview(const PreviewSubject& subject, const std::vector<int>& frames,
                            const std::string& path, const PreviewSettings& settings) {
  const std::optional<PreviewKind> kind = preview_kind(path);
  if (!kind) {
    throw std::invalid_argument("'" + path +
                                "' is not a preview format (.png or .jpg contact sheet, .gif, "
                                ".mp4, .mov, .webm)");
  }
  if (frames.empty()) throw std::invalid_argument("no frames to preview");
  if (settings.scale < 0.0 || settings.onion < 0 || settings.columns < 0) {
    throw std::invalid_argument("the scale, onion and columns of a preview must not be negative");
  }
  const std::atomic<bool>* cancel = settings.cancel;
  const int total = int(frames.size());
  const int columns = settings.columns ? settings.columns : std::min(4, total);
  const PreviewLook look = look_for(subject, frames, *kind, columns, settings);
  const auto [width, height] = preview_size(subject, look.scale);
  PreviewReport report{total, width, height, false};
  auto frame_done = [&](std::size_t i) {
    if (!settings.on_frame_done) return;
    FrameDone done;
    done.frame = frames[i];
    done.done = int(i) + 1;
    done.total = total;
    settings.on_frame_done(done);
  };
  if (*kind == PreviewKind::sheet) {
    std::vector<Image> tiles(frames.size());
    report.cancelled = !render_preview_frames(
        subject, frames, look,
        [&](std::size_t i, Image&& tile) {
          tiles[i] = std::move(tile);
          frame_done(i);
        },
        cancel);
    if (!report.cancelled) {
      report.cancelled = !write_frame(path, contact_sheet(tiles, frames, columns), {}, cancel);
    }
  } else if (*kind == PreviewKind::gif) {
    // OIIO asks for frames in order; render them a batch at a time as it does.
    std::vector<Image> batch;
    std::size_t batch_start = 0;
    const std::size_t batch_size = std::size_t(std::max(1, current_concurrency()));
    try {
      write_animated_gif(path, width, height, total, subject.fps, [&](int i) {
        if (cancel && cancel->load()) throw Cancelled();
        if (std::size_t(i) >= batch_start + batch.size()) {
          batch_start = std::size_t(i);
          const std::size_t end = std::min(frames.size(), batch_start + batch_size);
          const std::vector<int> part(frames.begin() + std::ptrdiff_t(batch_start),
                                      frames.begin() + std::ptrdiff_t(end));
          batch.assign(part.size(), Image());
          render_preview_frames(subject, part, look,
                                [&](std::size_t k, Image&& image) { batch[k] = std::move(image); });
        }
        frame_done(std::size_t(i));
        return std::move(batch[std::size_t(i) - batch_start]);
      });
    } catch (const Cancelled&) {  // the GIF writer removed its temp file
      report.cancelled = true;
    }
  } else {
    const std::string ffmpeg = settings.ffmpeg.empty() ? find_ffmpeg() : settings.ffmpeg;
    VideoPipe pipe(ffmpeg, path, width, height, subject.fps);
    report.cancelled = !render_preview_frames(
        subject, frames, look,
        [&](std::size_t i, Image&& image) {
          pipe.write(image);
          frame_done(i);
        },
        cancel);
    if (!report.cancelled) report.cancelled = !pipe.finish(cancel);
  }
  return report;
}

Image cage_preview(const Image& image, std::span<const Vec2> cage) {
  const double scale = std::max(1.0, std::floor(768.0 / std::max(image.width(), image.height())));
  Image out = resized(image, scale);
  put_over_checkerboard(out, 8);
  for (std::size_t i = 0; i < cage.size(); ++i) {
    draw_line(out, cage[i] * scale, cage[(i + 1) % cage.size()] * scale, 1.5,
              {0.9f, 0.75f, 0.05f, 1.0f});
  }
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const Vec2 p = cage[i] * scale;
    draw_dot(out, p, 3.0, {0.8f, 0.05f, 0.05f, 1.0f});
    draw_label(out, int(p.x) + 4, int(p.y) + 4, std::to_string(i), 2, {1, 1, 1, 1},
               {0, 0, 0, 0.75f});
  }
  return out;
}

}  // namespace morphox

// The tracer (docs/tracing.md): pixels → cells → grown regions → lattice outline → simplified
// cage → short edges merged. Distances are in cells (kFine cells per pixel side) until the
// merges, which work in pixels against the visible pixels themselves.

#include "renderer/trace/trace_cage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/cancel.h"
#include "core/geometry.h"
#include "renderer/trace/cage_polish.h"
#include "renderer/trace/cage_regions.h"

namespace morphox {
namespace {

using trace::Frame;
using trace::kFine;
using trace::kRootTwo;
using trace::PixelMask;
using trace::Regions;

// No edge is shorter (px) than this at a tolerance: 1 px, and from a tolerance of 2 px half of
// it, up to 4 px (a wider tolerance leaves room for longer edges). Short edges are merged under
// exact checks of every promise (docs/tracing.md, "Edge lengths").
double min_edge_for(double tolerance) {
  return std::clamp(tolerance / 2, 1.0, 4.0);
}

// The vertex lattice, in cells (1, 2 or 4: 0.25, 0.5 or 1 px), for a tolerance in px. Every
// vertex is a lattice point, so no edge is shorter than one lattice step. A coarser lattice
// costs simplification distance (simplification_tolerance) and so vertices; from these
// tolerances on it costs few (the star of examples/01: 22 vertices instead of 20 at 3 px, 20
// instead of 18 at 6 px), and enough distance is left that a block next to a required block
// is always whole (see block_outline).
int lattice_cells(double tolerance) {
  if (tolerance >= 6.0) return 4;
  if (tolerance >= 3.0) return 2;
  return 1;
}

// Of the promised closeness margin + tolerance + 1 px, the construction needs
// margin + tolerance + 0.884 px; this much of the rest goes to the simplification.
constexpr double kCloseSlack = 0.1;

// How far (px) the simplification may move the outline, and the outline gap beyond the
// required region (px): the gap exceeds the distance by k√2/4 px (containment), and the two
// sum to the tolerance + 0.354 px + kCloseSlack (closeness; docs/tracing.md, "Bounds").
double simplification_tolerance(double tolerance, int lattice) {
  return std::max(0.0, (tolerance + kCloseSlack - (lattice - 1) * kRootTwo / kFine) / 2);
}
double outline_gap(double simplification, int lattice) {
  return simplification + lattice * kRootTwo / kFine;
}

struct Attempt {
  std::vector<Vec2> vertices;  // pixel space
  int shapes = 0;
  int bridges = 0;
  double lattice = 0.0;  // px
};

// What the traces of one image at several tolerances share: its visible pixels, their rim
// (CageBounds) and the bridges between its shapes, which depend on the margin only.
struct Shared {
  const PixelMask& mask;
  const TraceOptions& options;
  std::shared_ptr<const trace::RunGrid> rim;
  trace::Bridging bridging;
};

// The cage on the lattice lattice_cells(tolerance), or on a finer one where a coarser one cannot
// keep every promise (safeguards: docs/tracing.md).
Attempt trace_once(Shared& shared, double tolerance) {
  const TraceOptions& options = shared.options;
  // Polled between the steps, each a few hundredths of a second at 4096².
  auto poll = [&] { throw_if_cancelled(options.cancel); };
  poll();
  const int pad = int(std::ceil(options.margin + tolerance / 2)) + 3;
  const Frame frame = trace::make_frame(shared.mask, pad);
  for (int lattice = lattice_cells(tolerance);; lattice /= 2) {
    const double simplification = simplification_tolerance(tolerance, lattice);
    poll();
    const std::optional<Regions> regions =
        trace::grow(frame, options.margin, outline_gap(simplification, lattice), lattice, true,
                    &shared.bridging);
    if (!regions) continue;
    poll();
    const std::vector<std::array<std::int64_t, 2>> outline =
        trace::trace_boundary(regions->outline);
    poll();
    std::vector<Vec2> cage = trace::simplify(outline, simplification);
    poll();
    if (!trace::contains_required(cage, regions->required)) {
      if (lattice > 1) continue;
      throw std::logic_error("trace_cage: the cage misses a required cell");
    }
    auto to_pixels = [&](Vec2 v) {
      return Vec2{frame.origin_x + v.x / kFine, frame.origin_y + v.y / kFine};
    };
    for (Vec2& v : cage) v = to_pixels(v);
    std::vector<std::array<Vec2, 2>> bridge_lines;
    for (const auto& [a, b] : regions->bridge_lines) {
      bridge_lines.push_back({to_pixels(a), to_pixels(b)});
    }
    poll();
    const trace::CageBounds bounds(shared.rim, std::move(bridge_lines), options.margin,
                                   options.margin + tolerance + 1.0);
    poll();
    const double lattice_px = double(lattice) / kFine;
    trace::merge_short_edges(cage, bounds, min_edge_for(tolerance), lattice_px);
    trace::start_at_top_left(cage);
    bool short_edge = false;
    for (std::size_t i = 0; i < cage.size(); ++i) {
      short_edge =
          short_edge || length(cage[(i + 1) % cage.size()] - cage[i]) < min_edge_for(tolerance);
    }
    if (short_edge) {  // a safeguard like the one above: the tests never see it
      if (lattice > 1) continue;
      throw std::logic_error("trace_cage: an edge shorter than the minimum could not be merged");
    }
    return {std::move(cage), regions->shapes, regions->bridges, lattice_px};
  }
}

// The visible pixels of the shape with the most of them (the first such in row order).
PixelMask largest_shape(const PixelMask& mask, double margin, int& shapes) {
  const Frame frame = trace::make_frame(mask, int(std::ceil(margin)) + 3);
  const Regions regions = *trace::grow(frame, margin, outline_gap(0.0, 1), 1, false);
  int count = 0;
  const std::vector<int> labels = trace::label_runs(regions.required, count);
  shapes = count;
  // The label of each of the frame's pixel runs (all its cells are in one required run).
  std::vector<int> run_label;
  std::vector<int> pixels(std::size_t(count), 0);
  for (int y = 0; y < frame.pixels.height; ++y) {
    for (const trace::Run& r : frame.pixels.row(y)) {
      const int label = labels[std::size_t(regions.required.run_at(kFine * r.begin, kFine * y))];
      run_label.push_back(label);
      pixels[std::size_t(label)] += r.end - r.begin;
    }
  }
  const int keep = int(std::max_element(pixels.begin(), pixels.end()) - pixels.begin());
  PixelMask kept;
  kept.width = mask.width;
  kept.height = mask.height;
  kept.runs = trace::RunGrid::building(mask.width, mask.height);
  kept.x0 = mask.width, kept.y0 = mask.height, kept.x1 = 0, kept.y1 = 0;
  std::vector<trace::Run> runs;
  std::size_t at = 0;
  for (int y = 0; y < mask.height; ++y) {
    runs.clear();
    const int fy = y - frame.origin_y;
    if (fy >= 0 && fy < frame.pixels.height) {
      for (const trace::Run& r : frame.pixels.row(fy)) {
        if (run_label[at++] != keep) continue;
        runs.push_back({r.begin + frame.origin_x, r.end + frame.origin_x});
        kept.count += r.end - r.begin;
        kept.x0 = std::min(kept.x0, runs.back().begin), kept.y0 = std::min(kept.y0, y);
        kept.x1 = std::max(kept.x1, runs.back().end), kept.y1 = std::max(kept.y1, y + 1);
      }
    }
    kept.runs.append_row(runs);
  }
  kept.runs.finish();
  return kept;
}

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::string trace_options_error(const TraceOptions& options) {
  if (!(options.alpha >= 0.0 && options.alpha < 1.0)) {
    return "alpha: must be at least 0 and below 1, got " + number_text(options.alpha);
  }
  if (!(options.margin >= 0.0 && options.margin <= 1000.0)) {
    return "margin: must be between 0 and 1000 px, got " + number_text(options.margin);
  }
  if (!(options.tolerance >= 0.0 && options.tolerance <= 1000.0)) {
    return "tolerance: must be between 0 and 1000 px, got " + number_text(options.tolerance);
  }
  if (options.vertices && (*options.vertices < 3 || *options.vertices > 100000)) {
    return "vertices: must be between 3 and 100000, got " + std::to_string(*options.vertices);
  }
  return "";
}

namespace {

// trace_cage of an alpha plane: pixel (x, y)'s alpha at alpha[(y · width + x) · stride].
TracedCage trace_alpha(const float* alpha, std::size_t stride, int width, int height,
                       const TraceOptions& options) {
  if (const std::string error = trace_options_error(options); !error.empty()) {
    throw TraceError(error);
  }
  if (!alpha && width > 0 && height > 0) throw TraceError("the image has no pixels to trace");
  throw_if_cancelled(options.cancel);
  PixelMask mask = trace::visible_pixels(alpha, stride, width, height, options.alpha);
  throw_if_cancelled(options.cancel);
  if (mask.count == 0) {
    throw TraceError("no pixel has alpha above " + number_text(options.alpha) +
                     " (the image is fully transparent there), so there is no shape to trace");
  }
  TracedCage result;
  int shapes_before = 0;
  if (options.largest) mask = largest_shape(mask, options.margin, shapes_before);
  result.visible_pixels = mask.count;
  throw_if_cancelled(options.cancel);

  Shared shared{
      mask, options, std::make_shared<const trace::RunGrid>(trace::rim_of(mask.runs)), {}};
  Attempt attempt;
  if (!options.vertices) {
    result.tolerance = options.tolerance;
    attempt = trace_once(shared, options.tolerance);
  } else {
    const int n = *options.vertices;
    // The smallest tolerance (to 1/1024 of the range) whose cage needs no more than n corners.
    double low = 0.0;
    double high = std::max(mask.x1 - mask.x0, mask.y1 - mask.y0) / 2.0 + 1.0;
    attempt = trace_once(shared, low);
    result.tolerance = low;
    if (int(attempt.vertices.size()) > n) {
      Attempt at_high = trace_once(shared, high);
      if (int(at_high.vertices.size()) > n) {
        throw TraceError("vertices: " + std::to_string(n) + " are too few for this shape; " +
                         "the fewest the tracer reaches is " +
                         std::to_string(at_high.vertices.size()));
      }
      for (int step = 0; step < 10; ++step) {
        const double mid = (low + high) / 2;
        Attempt at_mid = trace_once(shared, mid);
        if (int(at_mid.vertices.size()) <= n) {
          high = mid;
          at_high = std::move(at_mid);
        } else {
          low = mid;
        }
      }
      attempt = std::move(at_high);
      result.tolerance = high;
    }
    if (!trace::split_to(attempt.vertices, n, min_edge_for(result.tolerance))) {
      throw TraceError("vertices: " + std::to_string(n) + " are too many for this shape; " +
                       "edges of at least " + number_text(min_edge_for(result.tolerance)) +
                       " px allow at most " + std::to_string(attempt.vertices.size()));
    }
  }
  result.vertices = std::move(attempt.vertices);
  result.shapes = options.largest ? shapes_before : attempt.shapes;
  result.bridges = attempt.bridges;
  result.lattice = attempt.lattice;
  result.min_edge = min_edge_for(result.tolerance);
  result.shortest_edge = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < result.vertices.size(); ++i) {
    result.shortest_edge =
        std::min(result.shortest_edge,
                 length(result.vertices[(i + 1) % result.vertices.size()] - result.vertices[i]));
  }
  return result;
}

}  // namespace

TracedCage trace_cage(const Image& image, const TraceOptions& options) {
  return trace_alpha(image.pixels().empty() ? nullptr : image.pixels().data() + 3, 4, image.width(),
                     image.height(), options);
}

TracedCage trace_cage(const AlphaPlane& alpha, const TraceOptions& options) {
  if (alpha.alpha.size() != std::size_t(alpha.width) * std::size_t(alpha.height)) {
    throw TraceError("the alpha plane holds " + std::to_string(alpha.alpha.size()) +
                     " values, not width × height = " + std::to_string(alpha.width) + " × " +
                     std::to_string(alpha.height));
  }
  return trace_alpha(alpha.alpha.data(), 1, alpha.width, alpha.height, options);
}

}  // namespace morphox

#pragma once
/// Tracing a cage from an image's alpha (docs/tracing.md).

#include <atomic>
#include <optional>
#include <vector>

#include "morphox/errors.h"
#include "morphox/export.h"
#include "morphox/image.h"
#include "morphox/vec2.h"

namespace morphox {

/// The default alpha threshold: a pixel is visible when its alpha does not round to 0 in 8 bits.
inline constexpr double kVisibleAlpha = 0.5 / 255.0;

struct TraceOptions {
  /// Pixels with alpha > this are traced (0 ≤ alpha < 1).
  double alpha = kVisibleAlpha;
  /// Clearance between the visible pixels and the cage, in px (≥ 0).
  double margin = 4.0;
  /// How far the simplified cage may stray beyond the grown outline, in px (≥ 0); used when
  /// `vertices` is unset.
  double tolerance = 1.0;
  /// Exactly this many vertices (≥ 3): the smallest tolerance that needs no more is found, and
  /// the longest edges are split if fewer remain.
  std::optional<int> vertices;
  /// Trace only the largest shape (most visible pixels) instead of bridging all of them.
  bool largest = false;
  /// Set from any thread to stop: polled between the trace's steps (a 4096² image's take a
  /// few hundredths of a second each); trace_cage then throws Cancelled. Not part of the
  /// result (nor of the traced-cage cache's key).
  const std::atomic<bool>* cancel = nullptr;
};

struct TracedCage {
  std::vector<Vec2> vertices;  ///< clockwise on screen, first the topmost-leftmost corner
  double tolerance = 0.0;      ///< the tolerance the cage was simplified with, px
  double shortest_edge = 0.0;  ///< px; never below `min_edge`
  /// The guaranteed minimum edge length, px (docs/tracing.md, "Edge lengths").
  double min_edge = 0.0;
  /// The vertex lattice step, px: every vertex of the traced outline is a multiple of it
  /// (split midpoints halve it).
  double lattice = 0.0;
  int shapes = 0;          ///< separate shapes found (after growing by the margin)
  int bridges = 0;         ///< bridges joining them (shapes − 1, or 0 with `largest`)
  int visible_pixels = 0;  ///< pixels the cage was traced around
};

/// A cage for `image` (linear premultiplied, as read_image gives it): every pixel with alpha
/// above options.alpha lies inside it with at least options.margin px to spare, and it stays
/// within margin + tolerance + 1 px of them (docs/tracing.md). Several shapes are bridged into
/// one simple polygon (or only the largest is traced), holes are filled. Deterministic.
/// Only alpha is read. Throws TraceError for invalid options, an image with no visible pixel,
/// or `vertices` too few for the shape.
MORPHOX_API TracedCage trace_cage(const Image& image, const TraceOptions& options = {});

/// The same from an image's alpha plane (read_alpha, morphox/image_file.h): bit for bit the
/// cage of trace_cage(image) for the image it was read from. Tracing costs time and memory in
/// proportion to the shape's outline and the rows, not to the pixels (docs/tracing.md,
/// "Cost"): a 4096² image traces in well under a second, in a few tens of MB besides its
/// alpha plane.
MORPHOX_API TracedCage trace_cage(const AlphaPlane& alpha, const TraceOptions& options = {});

}  // namespace morphox

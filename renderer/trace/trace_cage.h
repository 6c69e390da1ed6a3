#pragma once
/// Tracing a cage from an image's alpha (docs/tracing.md): the visible pixels (alpha above a
/// threshold), grown by a margin, holes filled, several shapes bridged into one, outlined and
/// simplified into one simple polygon that
/// - contains every visible pixel's square with at least `margin` px to spare (so a rest-pose
///   render with `exterior: clear` shows every visible pixel unchanged),
/// - stays within margin + tolerance + 1 px of the visible pixels, except along bridges, and
/// - has no edge shorter than 1 px, or half the tolerance up to 4 px.
/// Integer grid work and one serial simplification: the same cage on every machine.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/vec2.h"
#include "morphox/image.h"

namespace morphox {

/// Bad tracing input (a fully transparent image, impossible options): exit 2.
struct TraceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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

/// Empty if `options` are valid, else a message naming the bad option.
std::string trace_options_error(const TraceOptions& options);

/// Traces `image` (premultiplied RGBA; only alpha is read). Throws TraceError when no pixel
/// is visible, when the options are invalid, or when `vertices` is too few for the shape.
TracedCage trace_cage(const Image& image, const TraceOptions& options);

}  // namespace morphox

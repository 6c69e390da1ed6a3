#pragma once
/// Internal to renderer/trace: the cell regions a cage is traced between (docs/tracing.md,
/// "How", steps 1-4). The visible pixels become cells (kFine per pixel side); `grow` marks the
/// cells the cage must contain and the wider region whose lattice outline is simplified. The
/// regions are run-length grids (run_grid.h): their cost follows the rows and runs, not the
/// cells.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "morphox/image.h"
#include "morphox/vec2.h"
#include "renderer/trace/run_grid.h"

namespace morphox::trace {

// Cells per pixel side. A cell's half-diagonal (√2/2 cells = 0.18 px) and the slack of the
// tolerance sum to 0.884 px, inside the promised +1 px (docs/tracing.md, "Bounds").
inline constexpr int kFine = 4;
inline const double kRootTwo = std::sqrt(2.0);

/// The pixels with alpha above the threshold, and their bounding box.
struct PixelMask {
  int width = 0;
  int height = 0;
  RunGrid runs;  ///< the visible pixels, as runs: what the tracer reads
  /// The same as a byte per pixel, row-major: filled by visible_pixels(const Image&, …) for
  /// checks only (empty otherwise: at 8192² it would be 64 MB written for nothing).
  std::vector<std::uint8_t> visible;
  int count = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< bounding box of the visible pixels, [x0, x1) × [y0, y1)
};

PixelMask visible_pixels(const Image& image, double alpha);
/// The runs of visible pixels of an alpha plane (pixel (x, y)'s alpha at
/// alpha[(y · width + x) · stride]), without the bytes.
PixelMask visible_pixels(const float* alpha, std::size_t stride, int width, int height,
                         double threshold);

/// The cell grid over the visible pixels' bounding box grown by `pad` pixels.
struct Frame {
  int origin_x = 0;  ///< pixel position of cell (0, 0)'s top-left corner
  int origin_y = 0;
  RunGrid pixels;   ///< the visible pixels, frame pixel (0, 0) at the origin
  RunGrid visible;  ///< their cells (kFine × kFine per pixel)
};

Frame make_frame(const PixelMask& mask, int pad);

/// The region the cage must contain (`required`: every point within the margin of a visible
/// pixel lies in one of its cells) and the wider region whose outline is simplified
/// (`outline`: required plus the slack the simplification may cut back), and the centre line
/// of each bridge between shapes (cell coordinates), which the polish keeps clear of too.
struct Regions {
  RunGrid required;
  RunGrid outline;
  std::vector<std::array<Vec2, 2>> bridge_lines;
  int shapes = 0;
  int bridges = 0;
};

/// The bridges a grow chose, in image pixels: they depend on the pixels and the margin only,
/// so the grows of other gaps (other tolerances) reuse them instead of choosing them again.
struct Bridging {
  bool chosen = false;
  std::vector<std::array<Vec2, 2>> lines;  ///< from pixel centre to pixel centre
};

/// The regions for an outline `gap` px beyond the required one, on a `lattice`-cell lattice
/// (1, 2 or 4), the shapes bridged into one when `bridge` (with the bridges of `reuse` once it
/// holds them, else chosen and kept there); nothing if the lattice cannot keep the required
/// region whole.
std::optional<Regions> grow(const Frame& frame, double margin, double gap, int lattice, bool bridge,
                            Bridging* reuse = nullptr);

/// label_components of cell_grid.h for a run grid: a label per run (label_runs).
inline std::vector<int> label_components(const RunGrid& grid, int& count) {
  return label_runs(grid, count);
}

}  // namespace morphox::trace

#pragma once
/// One pose's mesh on the canvas, built once per frame and read by everything that draws it:
/// the RGBA (draw_mesh), the st and motion passes, the coverage pass and `verify`. Reading the
/// same snapped triangles and the same owner of every pixel centre is what makes them agree
/// pixel for pixel, and building it once is what keeps a frame with data passes from deforming
/// and rasterizing the mesh once per pass.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/parallel.h"
#include "morphox/detail/default_init_allocator.h"
#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/raster/coverage_cells.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/raster/silhouette.h"
#include "renderer/render/prepare.h"
#include "scene/timeline.h"

namespace morphox {

/// Rows per band: frames are drawn band by band in parallel.
constexpr int kBandRows = 32;

/// The canvas rows [row0, row1) of one band.
struct BandRows {
  int row0 = 0;
  int row1 = 0;
};

/// The number of bands of kBandRows rows of a `height`-row canvas (the last may be shorter).
inline std::size_t band_count(int height) {
  return std::size_t(std::max(0, (height + kBandRows - 1) / kBandRows));
}

/// The rows of band `band` of a `height`-row canvas.
inline BandRows band_rows(std::size_t band, int height) {
  const int row0 = int(band) * kBandRows;
  return {row0, std::min(height, row0 + kBandRows)};
}

/// Calls body(band, band_rows(band, height)) for every band of a `height`-row canvas, possibly
/// concurrently (one task per band). `cancel` (core/cancel.h) is polled before each band
/// (milliseconds of work even at 8K): set, Cancelled is thrown.
template <typename Body>
void for_each_band(int height, Body body, const std::atomic<bool>* cancel = nullptr) {
  parallel_for(
      0, band_count(height), [&](std::size_t band) { body(band, band_rows(band, height)); },
      cancel);
}

/// A mesh placed on a width × height canvas (place_mesh), and the owner of every pixel centre
/// once a drawing has found them.
struct DeformedMesh {
  using Owners = std::vector<std::int32_t, detail::DefaultInitAllocator<std::int32_t>>;

  const RestMesh* mesh = nullptr;  ///< the triangles (not owned)
  int width = 0;
  int height = 0;
  /// Per mesh vertex, its canvas position (pixel space).
  std::vector<Vec2> canvas_vertices;
  /// Per mesh triangle, snapped for the canvas (an empty slot where it is not drawn).
  SnappedTriangles snapped;
  /// The drawn triangles of each band of kBandRows rows.
  TriangleBands bands;
  /// The boundary of the drawn region at canvas_vertices, keyed by triangle (antialiased
  /// silhouette and coverage).
  std::vector<BoundarySegment> boundary;
  /// width × height keys, row-major: per pixel centre the lowest key (claim_pixel: front-facing
  /// before back-facing, then the lower triangle index) among the drawn triangles claiming it,
  /// kNoOwner where none does. Every pass shows that triangle's map at the pixel. Found while
  /// the mesh is drawn (draw_mesh, the data passes) or by claim_owners; empty before.
  Owners owners;
  /// Polled by everything that draws it, per band (for_each_band); may be null.
  const std::atomic<bool>* cancel = nullptr;

  /// Whether `owners` has been found.
  bool claimed() const { return owners.size() == std::size_t(width) * std::size_t(height); }

  /// The owners of canvas row `row`, `width` keys.
  const std::int32_t* owner_row(int row) const {
    return owners.data() + std::size_t(row) * std::size_t(width);
  }

  /// For a drawing that finds the owners band by band: sizes `owners` (call once, before the
  /// bands), then per band unclaim_rows sets the rows' owners to kNoOwner and returns them
  /// ((row1 − row0) × width keys, row row0 first) for claim_pixel.
  void start_claiming() { owners.resize(std::size_t(width) * std::size_t(height)); }
  std::int32_t* unclaim_rows(BandRows rows) {
    std::int32_t* const first = owners.data() + std::size_t(rows.row0) * std::size_t(width);
    std::fill(first, first + std::size_t(rows.row1 - rows.row0) * std::size_t(width), kNoOwner);
    return first;
  }

  /// The affine map taking the canvas triangle of `key` (its back-facing bit ignored) onto the
  /// same triangle of `targets` (one position per mesh vertex): canvas → source with the
  /// source vertices, canvas → the next frame's canvas with those vertices.
  Affine map_to(std::span<const Vec2> targets, std::int32_t key) const {
    const std::array<int, 3>& tri = mesh->triangles[std::size_t(key & ~kBackFacingBit)];
    return source_from_canvas(canvas_vertices[tri[0]], canvas_vertices[tri[1]],
                              canvas_vertices[tri[2]], targets[tri[0]], targets[tri[1]],
                              targets[tri[2]]);
  }
};

/// Calls visit(i) for every pixel of `rows` whose centre no triangle owns (`deformed.owners`
/// found there), i counted from the first pixel of rows.row0. Checks 16 owners at a time (a
/// loop the compiler vectorizes): most rows are fully covered.
template <typename Visit>
void for_each_unowned(const DeformedMesh& deformed, BandRows rows, Visit visit) {
  const std::int32_t* const owners = deformed.owner_row(rows.row0);
  const std::size_t count = std::size_t(rows.row1 - rows.row0) * std::size_t(deformed.width);
  constexpr std::size_t kChunk = 16;
  for (std::size_t begin = 0; begin < count; begin += kChunk) {
    const std::size_t end = std::min(count, begin + kChunk);
    bool any = false;
    if (end - begin == kChunk) {
      for (std::size_t i = 0; i < kChunk; ++i) any |= owners[begin + i] == kNoOwner;
    } else {
      for (std::size_t i = begin; i < end; ++i) any |= owners[i] == kNoOwner;
    }
    if (!any) continue;
    for (std::size_t i = begin; i < end; ++i) {
      if (owners[i] == kNoOwner) visit(i);
    }
  }
}

/// Places `mesh` with its vertices at `canvas_vertices` on a width × height canvas: snaps the
/// drawn triangles (snap_drawn_triangles: those inside the rest cage, all with draw_exterior,
/// or those `drawn` marks when it is not empty), bins them into bands and places the
/// `boundary` edges; the owners are not found yet. The same for any thread count.
DeformedMesh place_mesh(const RestMesh& mesh, std::vector<Vec2> canvas_vertices, int width,
                        int height, bool draw_exterior, const std::vector<bool>& drawn,
                        std::span<const MeshBoundaryEdge> boundary);

/// Finds the owners of `deformed` without drawing anything (the passes that only read them:
/// coverage); nothing to do once claimed.
void claim_owners(DeformedMesh& deformed);

/// Deformed mesh vertices for `pose` in canvas pixel space (forward mapping only): the
/// coordinate table applied to the pose, shifted by the canvas offset and by `shift` (where a
/// shot places a layer: a translation applied after the map, which every method reproduces, so
/// that a pose-basis table still renders the pose).
std::vector<Vec2> deformed_canvas_vertices(const PreparedScene& prepared, const Pose& pose,
                                           Vec2 shift = {0.0, 0.0});

/// The prepared mesh deformed to `pose`, shifted by `shift` and placed on the scene's canvas,
/// drawn as the settings say (exterior, Green's drawn triangles, the boundary edges). Forward
/// mapping only (throws std::invalid_argument otherwise). `cancel` goes to DeformedMesh::cancel.
DeformedMesh deformed_mesh(const PreparedScene& prepared, const Pose& pose, Vec2 shift = {0.0, 0.0},
                           const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox

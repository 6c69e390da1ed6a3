#pragma once
/// How much memory a render of a scene will take, estimated before anything large is
/// allocated, and the budget it is checked against (`morphox render --memory-limit`).

#include <cstdint>
#include <string>
#include <vector>

#include "morphox/report.h"
#include "renderer/deform/pose_basis.h"
#include "renderer/render/render_settings.h"
#include "scene/timeline.h"

namespace morphox {

/// The parts of a render's peak memory, in bytes, and the mesh they assume.
struct MemoryEstimate {
  std::size_t mesh_vertices = 0;   ///< estimated; the a-posteriori check may add some
  std::size_t mesh_triangles = 0;  ///< ≈ 2 per vertex
  std::uint64_t source = 0;        ///< the linear float source (and its mip pyramid)
  std::uint64_t frames = 0;        ///< the canvases of the frames in flight, one per thread
  std::uint64_t mesh = 0;          ///< the mesh, and what building it holds at its peak
  std::uint64_t table = 0;         ///< the coordinate table (and the harmonic solver)
  /// Of mesh + table, the share that grows with the domain area over mesh.spacing² (the rest
  /// grows with the cage: its edges and vertices).
  double spacing_share = 0.0;
  std::uint64_t total() const { return source + frames + mesh + table; }
  /// The field a refusal points at: "canvas.size" (or "image" without one) when the frames or
  /// the source dominate, else "coordinates.mesh.spacing" or "cage".
  std::string responsible_field(bool canvas_size_given) const;
};

/// Values per mesh vertex the refinement holds while building: 2 per refinement pose (the map
/// criterion), the cage size for the coordinate criterion, none for harmonic meshes (a-priori
/// sizes only, mesh_options_for).
std::size_t criterion_values(const RenderSettings& settings, const std::vector<Pose>& poses);

/// Bytes per mesh vertex of the finished mesh plus its table (Green: φ and ψ), for a cage of
/// `cage_size` vertices; and what building it holds per vertex with `criterion_values` values
/// evaluated per vertex (2 per refinement pose, or cage_size). With `basis`, the table is the
/// pose-basis table of that basis (2 floats per direction).
std::uint64_t bytes_per_mesh_vertex(CoordinateMethod method, std::size_t cage_size,
                                    std::size_t criterion_values, const PoseBasis* basis = nullptr);

/// The estimate for a forward render of `settings` (with their source size), refined for
/// `poses` (refinement_poses.h; empty = the coordinate criterion), `threads` frames at once,
/// with the pose-basis table of `basis` when given (table_basis_for) and the coordinate table
/// otherwise. O(n · poses): no coordinate is evaluated, so it answers in milliseconds.
MemoryEstimate estimate_memory(const RenderSettings& settings, const std::vector<Pose>& poses,
                               int threads, const PoseBasis* basis = nullptr);

/// The default budget: kDefaultMemoryFraction of physical memory, or of the address-space
/// limit (ulimit -v) when that is lower.
inline constexpr double kDefaultMemoryFraction = 0.75;
std::uint64_t default_memory_limit();

// format_bytes is declared in morphox/report.h.

}  // namespace morphox

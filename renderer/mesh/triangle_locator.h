#pragma once
/// Point location in a RestMesh: which triangle holds a point, and its barycentric
/// coordinates there. A uniform bucket grid over the triangles' bounding boxes.

#include <array>
#include <cstdint>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {

struct TriangleLocation {
  int triangle = -1;                    ///< index into mesh.triangles; −1 = not in the mesh
  std::array<double, 3> barycentric{};  ///< weights of the triangle's three vertices, Σ = 1
};

class TriangleLocator {
 public:
  /// Indexes the triangles of `mesh` (pixel space) with inside_cage = true, or all of them
  /// when `inside_only` is false. Keeps a reference to `mesh`: it must outlive the locator.
  explicit TriangleLocator(const RestMesh& mesh, bool inside_only = true);

  /// The triangle holding p. Points on shared edges go to the lowest-index triangle;
  /// points within 1e-12 × (triangle's bounding-box size) of the mesh boundary still count
  /// as inside (barycentrics then clamped to ≥ 0 and renormalised). Thread-safe.
  TriangleLocation locate(Vec2 p) const;

 private:
  const RestMesh& mesh_;
  Vec2 origin_{};
  double cell_ = 1.0;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<std::uint32_t> cell_start_;  ///< rows × columns + 1 offsets into cell_items_
  std::vector<std::uint32_t> cell_items_;
};

}  // namespace morphox

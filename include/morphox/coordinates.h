#pragma once
/// Cage coordinates at arbitrary points (docs/math.md §2–§3): mean value, harmonic and Green.
/// Points and cages are in pixel space (x right, y down); cages are simple polygons in the
/// user's vertex order, either orientation.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "morphox/export.h"
#include "morphox/settings.h"
#include "morphox/vec2.h"

namespace morphox {

/// True when `cage` can carry coordinates: a simple polygon of at least 3 vertices, in either
/// orientation, with non-zero area, where no two edges that are not neighbours touch and no two
/// neighbours overlap. CoordinateField and mean_value_coordinates need one.
MORPHOX_API bool is_simple_cage(std::span<const Vec2> cage);

/// The mean value coordinates of `point` against `cage` (n ≥ 3 vertices): n values that sum to
/// 1 and reproduce the point (Σ c_i v_i = point), exact at vertices and on edges, defined
/// everywhere in the plane (docs/math.md §2).
MORPHOX_API std::vector<double> mean_value_coordinates(std::span<const Vec2> cage, Vec2 point);

/// The methods as scene files spell them (`coordinates.method`), in the order messages and the
/// docs list them: "mean-value", "harmonic", "green".
MORPHOX_API std::vector<std::string_view> coordinate_method_spellings();

/// The method spelled `name` (exactly, as in coordinate_method_spellings), or nullopt.
MORPHOX_API std::optional<CoordinateMethod> coordinate_method_named(std::string_view name);

/// What a CoordinateField evaluates.
struct CoordinateSpec {
  CoordinateMethod method = CoordinateMethod::mean_value;
  std::vector<Vec2> cage;
  /// Green: edges j (v_j → v_{j+1}) the map continues through (docs/math.md §3.5).
  std::vector<int> green_open_edges;
  /// Harmonic: the FEM mesh's spacing and tolerance (the renderer's own rest mesh).
  MeshSettings mesh;
};

/// A cage's coordinate family, ready to evaluate at any number of points; thread-safe.
/// - mean-value: the exact formula, everywhere.
/// - harmonic: the FEM solution on the rest mesh the renderer uses (solved once, here), by
///   barycentric interpolation in the triangle holding the point; undefined outside the cage.
/// - green: φ_0…φ_{n−1} then ψ_0…ψ_{n−1} (ψ_j of edge j), inside the cage and beyond each
///   open edge (continued); elsewhere the raw Green coordinates, reported as undefined.
/// Throws std::invalid_argument for a cage that is not simple or has fewer than 3 vertices.
class MORPHOX_API CoordinateField {
 public:
  explicit CoordinateField(const CoordinateSpec& spec);
  ~CoordinateField();
  CoordinateField(CoordinateField&&) noexcept;
  CoordinateField& operator=(CoordinateField&&) noexcept;

  /// Values per point: n, or 2n for green.
  std::size_t size() const;

  /// Writes size() values for `point` to `out` (size() long). Returns false where the family is
  /// undefined there (harmonic outside the cage: zeros; green outside its domain: the raw
  /// Green coordinates).
  bool evaluate(Vec2 point, std::span<double> out) const;

  /// Green only: the exact Jacobian ∂F/∂x of the deformation F to `pose` (one position per cage
  /// vertex) at `point`, row-major {∂Fx/∂x, ∂Fx/∂y, ∂Fy/∂x, ∂Fy/∂y}: always a similarity
  /// [[a, −b], [b, a]] (docs/math.md §3.6). On the branch evaluate uses at `point` (inside the
  /// cage, or beyond an open edge), else on the interior branch (the raw Green map). Throws
  /// std::logic_error for the other methods, std::invalid_argument for a pose of another size.
  std::array<double, 4> jacobian(Vec2 point, std::span<const Vec2> pose) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphox

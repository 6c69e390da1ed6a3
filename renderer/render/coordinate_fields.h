#pragma once
/// Coordinates of a scene's cage at arbitrary points, and images of each coordinate field
/// (the seed's figures): for `morphox coords` and `morphox fields`.

#include <memory>
#include <span>
#include <vector>

#include "renderer/image/image.h"
#include "scene/scene.h"

namespace morphox {

/// Evaluates the scene's coordinate family (scene.coordinates.method, against the rest cage
/// scene.cage) at points of source pixel space.
/// - mean-value: the exact formula, everywhere in the plane.
/// - harmonic: the FEM solution on the rest mesh of scene.coordinates.mesh (built once, in
///   the constructor), evaluated by point location + barycentric interpolation; zeros
///   outside the cage.
/// - green: not available yet (throws std::invalid_argument). To add it, give the
///   constructor a branch that fills `psi` as well and extend evaluate() (see the .cpp).
class CoordinateSampler {
 public:
  explicit CoordinateSampler(const Scene& scene);
  ~CoordinateSampler();
  CoordinateSampler(CoordinateSampler&&) noexcept;

  /// Number of values per point: the cage size.
  std::size_t size() const;

  /// Writes size() values for point p (user vertex order) to out. Returns false where the
  /// family is undefined (harmonic outside the cage; out is then all zeros). Thread-safe.
  bool evaluate(Vec2 p, std::span<double> out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// All coordinates on a pixel grid: grid pixel (x, y) samples source point
/// ((x + 0.5) / scale, (y + 0.5) / scale).
struct CoordinateFieldGrid {
  int width = 0;
  int height = 0;
  std::size_t cage_size = 0;
  double scale = 1.0;
  std::vector<float> values;  ///< width × height × cage_size, pixel-major
  std::vector<bool> defined;  ///< width × height: false where the family is undefined
};

/// Samples every coordinate on a grid of round(scale × source size) pixels, in parallel.
/// Pixels outside the rest cage are left undefined when scene.coordinates.exterior is clear.
CoordinateFieldGrid sample_coordinate_fields(const Scene& scene, int source_width,
                                             int source_height, double scale);

/// The image of coordinate `vertex`: viridis over [0, 1] (values outside are clamped),
/// transparent where undefined, the cage drawn over it in white (1.5 px lines) with
/// `vertex` marked by a dot. Linear, premultiplied RGBA (write it with write_frame).
Image coordinate_field_image(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             std::size_t vertex);

/// All field images in one sheet, row-major in vertex order, `columns` tiles across
/// (0 = ⌈√n⌉), separated by 2 transparent pixels.
Image coordinate_field_sheet(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             int columns = 0);

}  // namespace morphox

#pragma once
/// The exact coordinates and the exact deformation of a scene's coordinate method at arbitrary
/// rest points: the reference the piecewise-linear render is measured against (map error,
/// `morphox verify`) and what `morphox coords` and `morphox fields` show.

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "morphox/coordinates.h"
#include "renderer/deform/green_map.h"

namespace morphox {

/// Evaluates a coordinate family (spec.method, against the rest cage spec.cage) at points of
/// source pixel space.
/// - mean-value: the exact formula, everywhere in the plane.
/// - harmonic: the FEM solution on the interior rest mesh of spec.mesh
///   (coordinate_mesh_options; built once, in the constructor), evaluated by point location +
///   barycentric interpolation; zeros outside the cage.
/// - green: the partial-cage map the renderer draws (green_map.h): φ_0…φ_{n−1} then
///   ψ_0…ψ_{n−1} (ψ_j for edge j = v_j → v_{j+1}), the Green coordinates inside the cage and
///   their continuation beyond each of spec.green_open_edges; undefined (zeros)
///   outside the cage and beyond no open edge, where renders are transparent.
class CoordinateSampler {
 public:
  explicit CoordinateSampler(const CoordinateSpec& spec);
  ~CoordinateSampler();
  CoordinateSampler(CoordinateSampler&&) noexcept;

  /// Number of values per point: the cage size n, or 2n for green (φ then ψ).
  std::size_t size() const;

  /// Writes size() values for point p (user vertex order) to out. Returns false where the
  /// family is undefined (harmonic outside the cage, green outside the drawn partial-cage
  /// domain; out is then all zeros). Thread-safe.
  bool evaluate(Vec2 p, std::span<double> out) const;

  /// As evaluate, except that where green is undefined out holds the raw Green coordinates
  /// of p (the interior branch, Σφ = 0 outside the cage): what `morphox coords` prints.
  /// Returns the same as evaluate.
  bool evaluate_or_raw(Vec2 p, std::span<double> out) const;

  /// Green: the branch evaluate uses at p (green_branch of the scene's open edges), or
  /// kGreenNotDrawn where undefined. Other methods: kGreenInterior.
  int branch(Vec2 p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The exact deformation F of the rest cage spec.cage for any pose (same vertex order):
/// F(x) = Σ c_i(x) v'_i for mean-value and harmonic (c from CoordinateSampler), green_map of
/// x's branch for green. Built once per scene (harmonic solves on the renderer's mesh), then
/// evaluated for any pose and point; thread-safe.
class ExactMap {
 public:
  explicit ExactMap(const CoordinateSpec& spec);

  /// F(x) in source pixel space (no canvas offset), or nullopt where the map is not defined:
  /// harmonic outside the cage, green outside the cage and beyond every open edge. For green,
  /// `green_branch` overrides x's own branch (e.g. a mesh triangle's; not kGreenNotDrawn).
  /// `scratch` is a per-thread buffer for the coordinates (resized here).
  std::optional<Vec2> operator()(Vec2 x, std::span<const Vec2> pose, std::vector<double>& scratch,
                                 std::optional<int> green_branch = std::nullopt) const;

  /// Green only: the exact Jacobian of F at x (green_jacobian) on x's branch, or on the
  /// interior branch (the raw Green map) where the partial-cage map is undefined.
  Jacobian2 jacobian(Vec2 x, std::span<const Vec2> pose) const;

  /// The coordinates the map is made of.
  const CoordinateSampler& coordinates() const { return coordinates_; }

 private:
  CoordinateMethod method_;
  std::vector<Vec2> cage_;
  CoordinateSampler coordinates_;
};

}  // namespace morphox

#pragma once
/// As-rigid-as-possible (ARAP) shape interpolation of a cage (docs/math.md §5.3, after Alexa,
/// Cohen-Or and Levin 2000): the rest polygon is triangulated once; every key pose is described
/// per triangle by a rotation angle and a symmetric stretch (polar decomposition of the
/// triangle's rest → key linear map), plus the vertex average as an anchor. Those parameters are
/// splined in time by the caller; `pose_from_parameters` turns interpolated parameters back
/// into a cage with one prefactored least-squares solve.

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "morphox/vec2.h"

namespace morphox {

/// Triangulates a simple polygon (either orientation) by ear clipping: n − 2 triangles of
/// vertex indices, each with the polygon's orientation. Ears whose three corners lie on one
/// line are avoided while any other ear exists, so collinear cage vertices give no
/// zero-area triangles in practice. Fewer than 3 vertices give no triangles.
std::vector<std::array<int, 3>> ear_clip_triangulation(std::span<const Vec2> polygon);

class ArapInterpolation {
 public:
  /// Precomputes the triangulation of `rest`, the factorised normal equations and every key's
  /// parameters. Each key pose must have rest.size() vertices.
  ArapInterpolation(std::span<const Vec2> rest, std::span<const std::vector<Vec2>> key_poses);
  ~ArapInterpolation();
  ArapInterpolation(const ArapInterpolation&) = delete;
  ArapInterpolation& operator=(const ArapInterpolation&) = delete;

  /// False when the rest cage could not be set up (degenerate triangulation); callers then
  /// interpolate linearly instead.
  bool usable() const;

  /// Per key, the channel vector [θ_T, s00_T, s01_T, s11_T for each triangle T, anchor x, y]:
  /// θ in radians, unwrapped across keys (|θ_k − θ_{k−1}| ≤ π per triangle) and across
  /// neighbouring triangles at the first key; S = [[s00, s01], [s01, s11]]; A_T = R(θ_T)·S_T.
  const std::vector<std::vector<double>>& key_parameters() const;

  /// The cage minimising Σ_T |T|·‖B_T(V) − R(θ_T)·S_T‖²_F (B_T = linear part of the rest → V
  /// map on T) whose vertex average is the anchor. `parameters` is laid out as
  /// key_parameters()[k]; a key's own parameters give back that key's pose (to rounding).
  std::vector<Vec2> pose_from_parameters(std::span<const double> parameters) const;

  const std::vector<std::array<int, 3>>& triangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphox

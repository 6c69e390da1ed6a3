#pragma once
/// The poses a scene's frames can take, as a few directions (docs/math.md §4.8). Every
/// interpolation but ARAP makes a frame's pose an affine combination of the key poses
/// (Σ weights = 1), and every coordinate method's map is linear in the pose, so a frame's
/// deformed mesh is the same combination of the keys' deformed meshes: a table of the map of a
/// basis of the key displacements (point count × 2 × basis size) replaces the table of
/// coordinates (point count × cage size) and renders every frame of the timeline.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/affine_fit.h"
#include "morphox/vec2.h"
#include "morphox/settings.h"
#include "morphox/vec2.h"

namespace morphox {

/// A key whose displacement, after removing what the basis so far holds, moves no vertex by
/// more than this (pixels) adds no direction: its frames stay within kPoseSpanTolerance.
inline constexpr double kDependentKeyTolerance = 1e-7;
/// A pose is in the basis's span when no vertex of its remainder exceeds this (pixels). The
/// remainder is dropped; what that moves a point is at most Σ|c_i| times it (≈1e-6 px, against
/// the renderer's 1/256 px vertex grid).
inline constexpr double kPoseSpanTolerance = 1e-6;

/// Orthonormal directions in pose space (2·cage_size values each: x₀, y₀, x₁, y₁, …).
struct PoseBasis {
  std::size_t cage_size = 0;
  /// Whether a pose's least-squares affine fit to the rest cage is removed first (mean value
  /// and harmonic coordinates reproduce affine maps, so that part is applied exactly in double
  /// and the directions carry only the rest; Green reproduces similarities only: false).
  bool remove_affine = false;
  /// dimension() × 2·cage_size, row-major.
  std::vector<double> directions;
  std::size_t dimension() const { return cage_size == 0 ? 0 : directions.size() / (2 * cage_size); }
  std::span<const double> direction(std::size_t j) const {
    return std::span<const double>(directions).subspan(j * 2 * cage_size, 2 * cage_size);
  }
};

/// The pose's least-squares affine fit to the rest cage; none for the rest pose itself (so that
/// it comes back bit for bit) or a degenerate fit (a collinear cage).
std::optional<AffineFit> pose_affine_fit(std::span<const Vec2> rest, std::span<const Vec2> pose);

/// The basis of the displacements pose − rest (less their affine fits when remove_affine) of
/// `poses`: Gram–Schmidt with reorthogonalisation in the order given, skipping poses within
/// kDependentKeyTolerance of the span so far. Rest and affine poses add no direction.
PoseBasis pose_basis(std::span<const Vec2> rest, std::span<const Pose> poses, bool remove_affine);

/// A pose in a basis: pose = fit(rest) + Σ_j coefficients[j] · direction j (fit = identity
/// when `affine` is empty).
struct PoseDecomposition {
  std::optional<AffineFit> affine;
  std::vector<double> coefficients;
};

/// The decomposition of `pose`, or nullopt when it leaves the span (kPoseSpanTolerance).
std::optional<PoseDecomposition> decompose_pose(const PoseBasis& basis, std::span<const Vec2> rest,
                                                std::span<const Vec2> pose);

/// The basis a render's table uses when every frame is a combination of the `key_poses`, or
/// nullopt when the coordinates themselves are smaller: the basis of the key poses when its
/// 2·dimension values per point are fewer than the coordinate table's (cage size, twice that
/// for Green). The caller decides whether the frames are such combinations (not with an ARAP
/// segment).
std::optional<PoseBasis> table_pose_basis(CoordinateMethod method, std::span<const Vec2> rest,
                                          std::span<const Pose> key_poses);

}  // namespace morphox

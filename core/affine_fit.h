#pragma once
/// The least-squares affine map of one point set onto another (about their centroids).

#include <optional>
#include <span>

#include "morphox/vec2.h"

namespace morphox {

/// q ↦ to_centroid + L (q − from_centroid).
struct AffineFit {
  Vec2 from_centroid;
  Vec2 to_centroid;
  double lxx, lxy, lyx, lyy;  // L
  Vec2 operator()(Vec2 q) const {
    const Vec2 d = q - from_centroid;
    return to_centroid + Vec2{lxx * d.x + lxy * d.y, lyx * d.x + lyy * d.y};
  }
};

/// The affine map taking a[k] closest to b[k] in least squares; nullopt when the points of `a`
/// are (nearly) collinear, so that no linear part is determined. a and b have the same size.
inline std::optional<AffineFit> fit_affine(std::span<const Vec2> a, std::span<const Vec2> b) {
  const std::size_t m = a.size();
  if (m == 0) return std::nullopt;
  Vec2 ca{0.0, 0.0}, cb{0.0, 0.0};
  for (std::size_t k = 0; k < m; ++k) {
    ca += a[k];
    cb += b[k];
  }
  ca = (1.0 / double(m)) * ca;
  cb = (1.0 / double(m)) * cb;
  // Normal equations of the linear part L: L·S = T, S = Σ da daᵀ, T = Σ db daᵀ.
  double sxx = 0.0, sxy = 0.0, syy = 0.0, txx = 0.0, txy = 0.0, tyx = 0.0, tyy = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 da = a[k] - ca, db = b[k] - cb;
    sxx += da.x * da.x;
    sxy += da.x * da.y;
    syy += da.y * da.y;
    txx += db.x * da.x;
    txy += db.x * da.y;
    tyx += db.y * da.x;
    tyy += db.y * da.y;
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(det > 1e-12 * (sxx + syy) * (sxx + syy))) return std::nullopt;
  // L = T·S⁻¹.
  const double ixx = syy / det, ixy = -sxy / det, iyy = sxx / det;
  return AffineFit{ca,
                   cb,
                   txx * ixx + txy * ixy,
                   txx * ixy + txy * iyy,
                   tyx * ixx + tyy * ixy,
                   tyx * ixy + tyy * iyy};
}

}  // namespace morphox

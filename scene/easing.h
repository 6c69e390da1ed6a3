#pragma once
/// CSS-style easing of a segment's local time (docs/math.md §5.2).

#include <optional>
#include <string_view>

#include "morphox/scene.h"

namespace morphox {

/// The easing for a CSS keyword: `linear`, `ease`, `ease-in`, `ease-out`, `ease-in-out`;
/// nothing for any other word.
std::optional<Easing> easing_from_keyword(std::string_view keyword);

/// The curve parameter u ∈ [0, 1] with x(u) = t for the cubic Bézier (0,0), (x1,y1), (x2,y2),
/// (1,1); x1, x2 must lie in [0, 1] so that x is monotone. t is clamped to [0, 1].
double solve_bezier_x(double x1, double x2, double t);

/// Eased local time: y(u) where x(u) = t. Linear easing returns t unchanged. The result may
/// leave [0, 1] when y1 or y2 do (overshoot).
double apply_easing(const Easing& easing, double t);

}  // namespace morphox

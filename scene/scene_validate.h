#pragma once
/// Internal to scene/: cross-field validation, told which fields the loader could not parse
/// (so that a malformed cage is reported once, not again as "too few vertices").

#include <set>
#include <string>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/scene.h"

namespace morphox {

/// Paths (as in Scene::locations) whose values were malformed or missing; checks that depend
/// on them are skipped.
using UnparsedPaths = std::set<std::string>;

/// The largest |x| or |y| of any position, offset or radius a scene may give or its key poses
/// may reach, in pixels (docs/scene-format.md): far beyond any canvas, yet small enough that
/// the rasterizer's fixed point (rasterizer.h, |x| < 2^21 px) and the coordinate sums stay
/// exact and finite.
constexpr double kMaxCoordinate = 1e6;

std::vector<Diagnostic> validate_scene(const Scene& scene, const UnparsedPaths& unparsed);

/// The skeleton's checks (skeleton_validate.cpp): bone names and parents (unknown, cycles),
/// bones of zero length, key frames, bones named by keys, weights and `attach`.
std::vector<Diagnostic> validate_skeleton(const Scene& scene, const UnparsedPaths& unparsed);

}  // namespace morphox

#pragma once
/// Internal to scene/: cross-field validation, told which fields the loader could not parse
/// (so that a malformed cage is reported once, not again as "too few vertices").

#include <set>
#include <string>
#include <vector>

#include "scene/diagnostic.h"
#include "scene/scene.h"

namespace morphox {

/// Paths (as in Scene::locations) whose values were malformed or missing; checks that depend
/// on them are skipped.
using UnparsedPaths = std::set<std::string>;

std::vector<Diagnostic> validate_scene(const Scene& scene, const UnparsedPaths& unparsed);

}  // namespace morphox

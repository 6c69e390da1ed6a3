#pragma once
// The fixed keys the cache fuzz targets decode entries against, shared with fuzz_seeds, which
// writes real entries for them with the caches' own writers: a fuzzed entry gets past the key
// comparison only when it is for one of these, so its payload is what gets exercised.

#include <vector>

#include "morphox/image.h"
#include "morphox/scene.h"
#include "morphox/trace.h"
#include "renderer/image/image_io.h"
#include "renderer/render/preflight.h"

namespace morphox::fuzz {

/// The source size the cache scenes are planned and prepared for.
inline constexpr ImageSize kCacheSource{40, 32};

/// Scenes whose mesh and table make differently shaped coordinate cache entries: mean value
/// with a pose-basis table, mean value per coordinate (ARAP: no basis), Green with an open
/// edge (ψ, branches, exterior), harmonic.
std::vector<Scene> coordinate_cache_scenes();

/// The plan of each scene for kCacheSource: what its cache key points into.
std::vector<RenderPlan> coordinate_cache_plans();

/// The alpha plane the trace cache entries are for: two discs on 24 × 20 pixels.
AlphaPlane trace_cache_alpha();

/// Trace options of the entries: by tolerance, by vertex count, the largest shape alone.
std::vector<TraceOptions> trace_cache_options();

}  // namespace morphox::fuzz

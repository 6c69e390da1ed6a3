#pragma once
/// The morphox library: animate an image with a keyframed polygon cage (docs/api.md).
///
///   morphox::LoadOptions options{.overrides = {"sampling.filter=ewa"}};
///   morphox::Scene scene = morphox::load_scene("shot.yaml", options);
///   morphox::Shot shot = morphox::prepare(scene);
///   morphox::Image frame = shot.render(12);  // linear premultiplied float RGBA
///   morphox::write_frame(frame, "out/f.0012.exr", {.depth = morphox::OutputDepth::float32});

#include "morphox/check.h"
#include "morphox/coordinates.h"
#include "morphox/diagnostic.h"
#include "morphox/errors.h"
#include "morphox/fields.h"
#include "morphox/files.h"
#include "morphox/frames.h"
#include "morphox/image.h"
#include "morphox/image_file.h"
#include "morphox/load.h"
#include "morphox/poses.h"
#include "morphox/preview.h"
#include "morphox/report.h"
#include "morphox/scene.h"
#include "morphox/scene_value.h"
#include "morphox/sequence.h"
#include "morphox/settings.h"
#include "morphox/shot.h"
#include "morphox/spelling.h"
#include "morphox/threads.h"
#include "morphox/trace.h"
#include "morphox/vec2.h"
#include "morphox/verify.h"

namespace morphox {

/// The library's version, "MAJOR.MINOR.PATCH".
MORPHOX_API const char* version();

}  // namespace morphox

#pragma once
/// How scene files spell the settings' values (docs/scene-format.md): the words load_scene
/// reads, for programs that print or write them (`morphox check`, scene generators).

#include <string>
#include <string_view>

#include "morphox/export.h"
#include "morphox/settings.h"

namespace morphox {

/// "mean-value", "harmonic", "green".
MORPHOX_API std::string_view spelling(CoordinateMethod method);
/// "forward", "inverse".
MORPHOX_API std::string_view spelling(Mapping mapping);
/// "deform", "clear".
MORPHOX_API std::string_view spelling(Exterior exterior);
/// "nearest", "bilinear", "bicubic", "ewa", "adaptive".
MORPHOX_API std::string_view spelling(Filter filter);
/// "step", "linear", "catmull-rom", "tcb", "arap".
MORPHOX_API std::string_view spelling(Interpolation interpolation);
/// "rgba", "st", "coverage", "motion".
MORPHOX_API std::string_view spelling(Pass pass);
/// "8", "16", "half", "float" (`output.depth`).
MORPHOX_API std::string_view spelling(OutputDepth depth);
/// `output.compression` as written for its format: "zips", "dwaa:45" (.exr); "1:paeth:rle"
/// (.png: zlib level, row filter, zlib strategy).
MORPHOX_API std::string spelling(const Compression& compression);

}  // namespace morphox

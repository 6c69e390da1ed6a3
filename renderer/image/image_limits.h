#pragma once
/// The largest source image morphox reads, checked against the file's header before any pixel
/// memory is allocated, so that a corrupt or hostile header cannot make a render allocate
/// terabytes (a PNG may claim up to 2^31 − 1 pixels a side).

#include <cstdint>
#include <string>

namespace morphox {

/// A side of at most 1,000,000 px: libpng's own default limit, far beyond any plate.
inline constexpr std::int64_t kMaxSourceSide = 1000000;
/// At most 2^28 pixels (16384 × 16384): 4 GiB as the renderer's float RGBA, before its
/// mip pyramid and mesh.
inline constexpr std::int64_t kMaxSourcePixels = std::int64_t(1) << 28;

/// Empty if a width × height source may be read; otherwise why not, stating the limit.
std::string source_size_error(std::int64_t width, std::int64_t height);

}  // namespace morphox

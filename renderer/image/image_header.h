#pragma once
/// Image sizes read from a file's header without OpenImageIO, so that `morphox check` and
/// other commands that only need a size do not load the image module.

#include <istream>
#include <optional>
#include <string>

#include "renderer/image/image_io.h"

namespace morphox {

/// The size of a PNG (its IHDR chunk) or OpenEXR file (the first part's dataWindow), read from
/// its first bytes. Nothing if the file cannot be opened, is in another format, or its header
/// is truncated or malformed: the caller then asks OIIO, which reports the problem in its own
/// words. Throws ImageIoError for an EXR header that OpenEXR, in morphox or in OIIO, would
/// read with allocations beyond the file's size (an attribute claiming more bytes than the
/// file holds, or a value of another size or structure than its type's): such a file is
/// refused here, naming the attribute.
std::optional<ImageSize> read_header_size(const std::string& path);

/// With a `layer` (not empty): that layer's size from the layered file's structure
/// (layered_image.h), no pixels read; nothing if it cannot be read (read_image_size then says
/// why). An empty `layer`: read_header_size(path).
std::optional<ImageSize> read_header_size(const std::string& path, const std::string& layer);

/// The same from a stream's current position, `name` naming it in messages (what the path
/// form reads; a PNG or EXR inside another file, the fuzz target
/// tools/fuzz/fuzz_image_header.cpp's bytes). Leaves the stream where it stopped.
std::optional<ImageSize> read_header_size(std::istream& in, const std::string& name);

}  // namespace morphox

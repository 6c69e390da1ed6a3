// libFuzzer target: the PNG and OpenEXR header reader (image_header.h), which sizes sources
// for `check` and for the limits checked before any pixel is read, and refuses EXR headers
// that would make OpenEXR allocate beyond the file.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>

#include "renderer/image/image_header.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const std::optional<morphox::ImageSize> header = morphox::read_header_size(in, "<fuzz>");
    if (header && (header->width <= 0 || header->height <= 0)) __builtin_trap();
  } catch (const morphox::ImageIoError&) {  // a header refused, naming what is wrong
  }
  return 0;
}

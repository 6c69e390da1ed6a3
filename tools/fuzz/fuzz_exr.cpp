// libFuzzer target: OpenEXR files through the direct reader (direct_io.h: read_source_image
// and read_source_alpha over exr_file.cpp and OpenEXR; see direct_read.h for what is checked).

#include <cstddef>
#include <cstdint>
#include <string>

#include "tools/fuzz/direct_read.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  morphox::fuzz::read_directly(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}

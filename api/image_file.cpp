#include "morphox/image_file.h"

#include "renderer/image/image_io.h"

namespace morphox {

Image read_image(const std::filesystem::path& path, const std::string& colour_space,
                 const std::atomic<bool>* cancel) {
  return read_source_image(path.string(), colour_space, "", cancel);
}

AlphaPlane read_alpha(const std::filesystem::path& path, const std::string& colour_space,
                      const std::atomic<bool>* cancel) {
  return read_source_alpha(path.string(), colour_space, "", cancel);
}

Image read_image(const std::filesystem::path& path, const std::string& colour_space,
                 const std::string& layer, const std::atomic<bool>* cancel) {
  return read_source_image(path.string(), colour_space, layer, cancel);
}

AlphaPlane read_alpha(const std::filesystem::path& path, const std::string& colour_space,
                      const std::string& layer, const std::atomic<bool>* cancel) {
  return read_source_alpha(path.string(), colour_space, layer, cancel);
}

void write_frame(const Image& image, const std::filesystem::path& path,
                 const FrameWriteSettings& settings) {
  write_frame(path.string(), image, settings);
}

}  // namespace morphox

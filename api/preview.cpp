#include "morphox/preview.h"

#include <stdexcept>

#include "api/shot_impl.h"
#include "renderer/preview/preview.h"

namespace morphox {

PreviewReport write_preview(const Shot& shot, const std::vector<int>& frames,
                            const std::string& path, const PreviewSettings& settings) {
  if (shot.impl().layered) {
    throw std::invalid_argument("write_preview: a shot of layers has no preview yet");
  }
  return shot.impl().run(
      [&] { return write_preview(shot.impl().prepared, frames, path, settings); });
}

}  // namespace morphox

#include "morphox/preview.h"

#include "api/shot_impl.h"
#include "renderer/preview/preview.h"

namespace morphox {

PreviewReport write_preview(const Shot& shot, const std::vector<int>& frames,
                            const std::string& path, const PreviewSettings& settings) {
  return shot.impl().run(
      [&] { return write_preview(shot.impl().prepared, frames, path, settings); });
}

}  // namespace morphox

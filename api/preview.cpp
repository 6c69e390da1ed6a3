#include "morphox/preview.h"

#include "api/shot_impl.h"
#include "renderer/preview/preview.h"

namespace morphox {

PreviewReport write_preview(const Shot& shot, const std::vector<int>& frames,
                            const std::string& path, const PreviewSettings& settings) {
  const Shot::Impl& impl = shot.impl();
  const PreviewSubject subject =
      impl.layered ? preview_subject(*impl.layered) : preview_subject(impl.prepared);
  return impl.run([&] { return write_preview(subject, frames, path, settings); });
}

}  // namespace morphox

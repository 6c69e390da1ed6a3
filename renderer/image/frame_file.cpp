#include "renderer/image/frame_file.h"

#include "core/atomic_file.h"
#include "renderer/image/image_io.h"

namespace morphox {

bool finish_frame_file(const std::string& temp, const std::string& path,
                       const std::atomic<bool>* cancel) {
  if (cancel && cancel->load()) {
    remove_quietly(temp);
    return false;
  }
  if (const std::string problem = rename_into_place(temp, path); !problem.empty()) {
    throw ImageIoError("cannot rename '" + temp + "' to '" + path + "': " + problem);
  }
  return true;
}

}  // namespace morphox

#include "renderer/image/frame_file.h"

#include "renderer/image/image_io.h"

namespace morphox {

void check_frame_output(const StagedOutput& output) {
  if (!output.problem().empty()) throw ImageIoError(output.problem());
}

bool finish_frame_file(StagedOutput& output, const std::atomic<bool>* cancel) {
  if (cancel && cancel->load()) {
    output.abandon();
    return false;
  }
  const std::string temp = output.write_path();
  if (const std::string problem = output.commit(); !problem.empty()) {
    const std::string& path = output.target().final_path;
    throw ImageIoError(output.target().kind == OutputKind::file
                           ? "cannot rename '" + temp + "' to '" + path + "': " + problem
                           : "cannot write '" + path + "': " + problem);
  }
  return true;
}

}  // namespace morphox

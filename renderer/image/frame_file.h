#pragma once
/// The last step of every frame write (direct_io.cpp and the OIIO module alike): the complete
/// temp file is renamed into place, or removed if the render was cancelled meanwhile.

#include <atomic>
#include <string>

namespace morphox {

/// Renames `temp` to `path` and returns true; if `cancel` is set, removes `temp` and returns
/// false. Throws ImageIoError if the rename fails (`temp` is removed then).
bool finish_frame_file(const std::string& temp, const std::string& path,
                       const std::atomic<bool>* cancel);

}  // namespace morphox

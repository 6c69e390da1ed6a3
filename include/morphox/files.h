#pragma once
/// Writing a file whole, as frames are written: readers see the old file or the new one, never
/// a part.

#include <filesystem>
#include <string_view>

#include "morphox/export.h"

namespace morphox {

/// Writes `bytes` to `path` under a temp name in the same folder (one no other thread, process
/// or machine uses at once), then renames it into place, replacing any file there. A symbolic
/// link is followed and the file it names replaced so (the link stays); a character device
/// (/dev/null) or a FIFO is written in place, never renamed over. Throws std::runtime_error
/// "cannot write 'PATH': REASON" (the folder missing or not writable, the disk full; a
/// directory, a block device or a socket at `path`), the temp file removed.
MORPHOX_API void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace morphox

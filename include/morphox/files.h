#pragma once
/// Writing a file whole, as frames are written: readers see the old file or the new one, never
/// a part.

#include <cstddef>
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

/// For a program about to end with _exit (a watchdog that gives up waiting for a cancelled
/// render, tools/morphox/signals.cpp): kills the child processes the library started to write
/// files (ffmpeg), removes every temp file the library is writing at this moment (frames,
/// previews, cache entries, text files), and keeps any new one from being made — a thread
/// that would start one (or rename one into place) blocks until the process ends. Returns how
/// many files it removed. Nothing under a final name is touched: a file that was renamed into
/// place was complete.
MORPHOX_API std::size_t abandon_temp_files();

}  // namespace morphox

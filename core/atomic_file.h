#pragma once
/// Files that appear complete or not at all: written under a temp name beside their final path,
/// then renamed into place (a rename within one folder is atomic on POSIX file systems). Used
/// for frames and for coordinate-cache entries, which many processes on many machines may write
/// into one folder at the same time.

#include <string>

namespace morphox {

/// A name in path's folder that no other thread, process or machine uses at the same time:
/// `<stem>.tmp-<pid>-<64 random bits in hex><extension>`, the real extension last so that
/// writers choosing a format by extension still recognise it.
std::string temp_path_beside(const std::string& path);

/// Renames `temp` to `path`, replacing it. Returns "" on success; otherwise removes `temp` and
/// returns the system's reason.
std::string rename_into_place(const std::string& temp, const std::string& path);

/// Removes `path` if it exists, ignoring errors (clean-up after a failed or cancelled write).
void remove_quietly(const std::string& path);

}  // namespace morphox

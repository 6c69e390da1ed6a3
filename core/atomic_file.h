#pragma once
/// Files that appear complete or not at all: written under a temp name beside their final path,
/// then renamed into place (a rename within one folder is atomic on POSIX file systems). Used
/// for frames and for coordinate-cache entries, which many processes on many machines may write
/// into one folder at the same time.

#include <string>
#include <vector>

namespace morphox {

/// A name in path's folder that no other thread, process or machine uses at the same time:
/// `<stem>.tmp-<host>~<pid namespace>-<pid>-<64 random bits in hex><extension>`, the real
/// extension last so that writers choosing a format by extension still recognise it. Host,
/// namespace and pid say who wrote it, so that orphaned_temp_files can tell a dead writer's
/// file from a live one's. The name is registered (core/temp_registry.h) until
/// rename_into_place or remove_quietly is called with it, so every temp file must end in one
/// of them.
std::string temp_path_beside(const std::string& path);

/// The temp files (temp_path_beside names) of the files in `paths` that a process on this
/// machine left when it died (SIGKILL, out-of-memory killer) and that will never be renamed:
/// their writer's pid no longer exists. Sorted. Never a live process's temp file, nor one
/// written on another machine or in another pid namespace (its pid cannot be checked from
/// here), nor one for a file not in `paths`.
std::vector<std::string> orphaned_temp_files(const std::vector<std::string>& paths);

/// Renames `temp` to `path`, replacing it. Returns "" on success; otherwise removes `temp` and
/// returns the system's reason.
std::string rename_into_place(const std::string& temp, const std::string& path);

/// Removes `path` if it exists, ignoring errors (clean-up after a failed or cancelled write),
/// and unregisters it as a temp file.
void remove_quietly(const std::string& path);

}  // namespace morphox

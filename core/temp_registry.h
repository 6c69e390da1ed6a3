#pragma once
/// The temp files this process is writing at this moment, and the child processes writing
/// them (ffmpeg), so that a watchdog about to end the process with _exit — a signal that an
/// uninterruptible call (a CGAL triangulation, an Eigen factorization) kept from being handled
/// in time (tools/morphox/signals.cpp) — can remove them first (abandon_temp_files, declared
/// in morphox/files.h). temp_path_beside registers every name it hands out; rename_into_place
/// and remove_quietly unregister it (atomic_file.h), so every writer is covered from before
/// its file exists until it is renamed or removed.

#include <sys/types.h>

#include <string>

namespace morphox {

void register_temp_file(const std::string& path);
void unregister_temp_file(const std::string& path);

/// A child process that writes a registered temp file: killed (SIGKILL) by abandon_temp_files
/// before the file is removed, so that it cannot write it again.
void register_temp_writer(pid_t child);
void unregister_temp_writer(pid_t child);

/// How many temp files are registered now (tests).
std::size_t registered_temp_files();

/// The four functions above, as a table: the image module (renderer/image/image_module.h),
/// which links its own copy of core, is handed the program's when it is loaded, so that the
/// temp files it writes (GIFs, TIFF and JPEG frames) are registered where the watchdog looks.
struct TempRegistryHooks {
  void (*register_file)(const std::string&) = nullptr;
  void (*unregister_file)(const std::string&) = nullptr;
  void (*register_writer)(pid_t) = nullptr;
  void (*unregister_writer)(pid_t) = nullptr;
};

/// This copy's registry.
TempRegistryHooks temp_registry_hooks();

/// From now on, this copy's register and unregister functions call `hooks` instead of its own
/// registry (the image module, with the program's).
void forward_temp_registry(const TempRegistryHooks& hooks);

}  // namespace morphox

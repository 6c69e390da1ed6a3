#pragma once
/// The seam between image_io.h and OpenImageIO. OIIO and the ~260 shared libraries it needs
/// live in a module, libmorphox_image_oiio.so (image_io.cpp), loaded with dlopen on the first
/// call that reads or writes pixels, so that commands touching no image start in milliseconds.
/// The module exports one C function returning a table of the image_io.h functions.
///
/// Where the module is looked for, in order:
/// - $MORPHOX_IMAGE_MODULE, if set (and nowhere else then; for tests and unusual layouts);
/// - beside the executable (the build tree: build/tools/libmorphox_image_oiio.so);
/// - <executable>/../lib/morphox/ (the installed layout: bin/morphox, lib/morphox/).

#include <atomic>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/temp_registry.h"
#include "renderer/image/image_io.h"

namespace morphox::image_module {

/// Bumped whenever Table changes, so a stale module is refused rather than called wrongly.
// 2: FrameWriteSettings gained compression and encoder_threads; 3: write_animated_gif;
// 4: read_source_subimage; 5: use_temp_registry.
inline constexpr int kAbiVersion = 5;

/// The module's file name and the C symbol it exports.
inline constexpr const char* kFileName = "libmorphox_image_oiio.so";
inline constexpr const char* kTableSymbol = "morphox_image_module_table";

struct Table {
  int abi_version = 0;
  void (*configure_image_library)() = nullptr;
  Image (*read_source_image)(const std::string& path, const std::string& colour_space) = nullptr;
  /// read_source_image of subimage `subimage` (a PSD's layer: layered_image.h).
  Image (*read_source_subimage)(const std::string& path, const std::string& colour_space,
                                int subimage) = nullptr;
  std::string (*colour_space_error)(const std::string& name) = nullptr;
  ImageSize (*read_image_size)(const std::string& path) = nullptr;
  bool (*write_frame)(const std::string& path, const Image& image,
                      const FrameWriteSettings& settings, const std::atomic<bool>* cancel,
                      std::span<const DataLayer> layers) = nullptr;
  void (*write_animated_gif)(const std::string& path, int width, int height, int count,
                             Rational fps, const std::function<Image(int)>& frame_at) = nullptr;
  /// Called once, right after loading: the module's temp files go to the program's registry
  /// (core/temp_registry.h), where a signal's watchdog finds them.
  void (*use_temp_registry)(const TempRegistryHooks& hooks) = nullptr;
};

/// The paths tried, in the order above, for the running executable and environment.
std::vector<std::string> search_paths();

/// The module's table, loading it (and configuring OIIO) on the first call; thread-safe, the
/// load happens once per process. Throws ImageModuleError, saying `doing` (e.g. "read image
/// 'a.png'") and naming every path searched with the reason it failed.
const Table& table(const std::string& doing);

/// Whether the module has been loaded in this process (for tests of the lazy load).
bool loaded();

}  // namespace morphox::image_module

/// Defined by the module (image_io.cpp), the one symbol it exports.
extern "C" __attribute__((visibility("default"))) const morphox::image_module::Table*
morphox_image_module_table();

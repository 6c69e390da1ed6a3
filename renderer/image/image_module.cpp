// image_io.h for the executable: PNG and EXR through the direct path (direct_io.h), the rest
// forwarded to the OIIO module (image_io.cpp), loaded on first use.

#include "renderer/image/image_module.h"

#include <dlfcn.h>

#include <algorithm>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/output_format.h"
#include "renderer/image/direct_io.h"
#include "renderer/image/image_header.h"
#include "renderer/image/image_limits.h"
#include "renderer/image/layered_image.h"

namespace morphox {
namespace image_module {
namespace {

std::atomic<bool> loaded_flag{false};

struct LoadResult {
  const Table* table = nullptr;
  std::string failure;  // why not, naming every path tried
};

std::string executable_dir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string() : exe.parent_path().string();
}

// The folder of the file this code was linked into: libmorphox.so for programs built on the
// library (and Python), else the executable itself.
std::string library_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&library_dir), &info) == 0 || !info.dli_fname) {
    return "";
  }
  std::error_code error;
  const std::filesystem::path file = std::filesystem::canonical(info.dli_fname, error);
  return error ? std::string() : file.parent_path().string();
}

// dlopen one candidate: the table, or the reason it is not usable.
const Table* open_module(const std::string& path, std::string& reason) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    reason = error ? error : "cannot be loaded";
    if (!std::filesystem::exists(path)) reason = "no such file";
    return nullptr;
  }
  using TableFunction = const Table* (*)();
  auto get = reinterpret_cast<TableFunction>(dlsym(handle, kTableSymbol));
  if (!get) {
    reason = std::string("no symbol ") + kTableSymbol;
    return nullptr;
  }
  const Table* t = get();
  if (!t || t->abi_version != kAbiVersion) {
    reason = "built for another morphox (interface version " +
             std::to_string(t ? t->abi_version : 0) + ", expected " + std::to_string(kAbiVersion) +
             ")";
    return nullptr;
  }
  return t;
}

LoadResult load() {
  LoadResult result;
  std::string tried;
  for (const std::string& path : search_paths()) {
    std::string reason;
    if (const Table* t = open_module(path, reason)) {
      t->use_temp_registry(temp_registry_hooks());
      t->configure_image_library();
      result.table = t;
      loaded_flag.store(true);
      return result;
    }
    tried += "\n  " + path + ": " + reason;
  }
  result.failure = std::string("the image module ") + kFileName +
                   " (OpenImageIO) is not installed or cannot be loaded; tried:" + tried +
                   "\n  (reinstall morphox, or set MORPHOX_IMAGE_MODULE to the module's path)";
  return result;
}

const LoadResult& load_once() {
  static const LoadResult result = load();  // thread-safe, once (a magic static)
  return result;
}

}  // namespace

std::vector<std::string> search_paths() {
  if (const char* path = std::getenv("MORPHOX_IMAGE_MODULE"); path && *path) return {path};
  // Beside the library (the build tree), in its morphox/ folder (an installed lib/), and the
  // install layout relative to the program (bin/../lib/morphox).
  std::vector<std::string> paths;
  for (const std::string& dir : {library_dir(), executable_dir()}) {
    if (dir.empty()) continue;
    for (const std::string& candidate :
         {dir + "/" + kFileName, dir + "/morphox/" + kFileName,
          dir + "/../" MORPHOX_IMAGE_MODULE_INSTALL_DIR "/" + kFileName}) {
      if (std::find(paths.begin(), paths.end(), candidate) == paths.end()) {
        paths.push_back(candidate);
      }
    }
  }
  return paths;
}

const Table& table(const std::string& doing) {
  const LoadResult& result = load_once();
  if (!result.table) throw ImageModuleError("cannot " + doing + ": " + result.failure);
  return *result.table;
}

bool loaded() {
  return loaded_flag.load();
}

}  // namespace image_module

void configure_image_library() {
  image_module::table("set up OpenImageIO");
}

Image read_source_image(const std::string& path, const std::string& colour_space,
                        const std::string& layer, const std::atomic<bool>* cancel) {
  if (!layer.empty()) {
    Image image = read_layer_image(path, colour_space, layer);
    throw_if_cancelled(cancel);  // read in one call
    return image;
  }
  if (std::optional<Image> image = direct_io::read_source_image(path, colour_space, cancel)) {
    return std::move(*image);
  }
  // Any other format: its header's size checked first (OIIO would allocate what it claims).
  read_image_size(path);
  Image image =
      image_module::table("read image '" + path + "'").read_source_image(path, colour_space);
  throw_if_cancelled(cancel);  // OIIO reads it in one call
  return image;
}

AlphaPlane read_source_alpha(const std::string& path, const std::string& colour_space,
                             const std::string& layer, const std::atomic<bool>* cancel) {
  if (std::optional<AlphaPlane> alpha =
          layer.empty() ? direct_io::read_source_alpha(path, colour_space, cancel)
                        : read_layer_alpha(path, colour_space, layer)) {
    throw_if_cancelled(cancel);
    return std::move(*alpha);
  }
  const Image image = read_source_image(path, colour_space, layer, cancel);
  AlphaPlane plane{image.width(), image.height(), {}};
  plane.alpha.resize(std::size_t(image.width()) * std::size_t(image.height()));
  for (std::size_t i = 0; i < plane.alpha.size(); ++i) plane.alpha[i] = image.pixels()[4 * i + 3];
  return plane;
}

std::string colour_space_error(const std::string& name) {
  if (direct_io::knows_colour_space(name)) return "";
  return image_module::table("check colour space '" + name + "'").colour_space_error(name);
}

ImageSize read_image_size(const std::string& path, const std::string& layer) {
  ImageSize size;
  if (!layer.empty()) {
    size = read_layer_size(path, layer);
  } else if (const std::optional<ImageSize> header = read_header_size(path)) {
    size = *header;
  } else {
    refuse_unpicked_layers(path);
    size = image_module::table("read the size of image '" + path + "'").read_image_size(path);
  }
  // Refused here too, so that `check` reports what the render would.
  if (const std::string problem = source_size_error(size.width, size.height); !problem.empty()) {
    throw ImageIoError(path + ": " + problem);
  }
  return size;
}

bool write_frame(const std::string& path, const Image& image, const FrameWriteSettings& settings,
                 const std::atomic<bool>* cancel, std::span<const DataLayer> layers,
                 std::span<const HeaderAttribute> attributes) {
  if (direct_io::writes(path)) {
    return direct_io::write_frame(path, image, settings, cancel, layers, attributes);
  }
  // Every .exr is written directly: the module's formats carry no header attributes.
  if (!attributes.empty()) {
    throw ImageIoError(path + ": header attributes need an .exr output");
  }
  return image_module::table("write '" + path + "'")
      .write_frame(path, image, settings, cancel, layers);
}

void write_animated_gif(const std::string& path, int width, int height, int count, Rational fps,
                        const std::function<Image(int)>& frame_at) {
  image_module::table("write '" + path + "'")
      .write_animated_gif(path, width, height, count, fps, frame_at);
}

bool is_writable_image_path(const std::string& path) {
  return default_depth(output_extension(path)).has_value();
}

}  // namespace morphox

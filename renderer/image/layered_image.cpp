#include "renderer/image/layered_image.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "renderer/image/direct_io.h"
#include "renderer/image/image_limits.h"
#include "renderer/image/image_module.h"
#include "renderer/image/ora_file.h"
#include "renderer/image/psd_file.h"

namespace morphox {
namespace {

// The most bytes a layer's PNG entry may hold: a 16-bit RGBA image of the largest source
// size stored uncompressed, and its chunks.
constexpr std::uint64_t kMaxPngBytes =
    std::uint64_t(kMaxSourcePixels) * 8 + (std::uint64_t(1) << 24);

// The names listed in a message before the rest are only counted.
constexpr std::size_t kNamesListed = 20;

// A layered file's structure, with where each layer's pixels are.
struct Structure {
  LayeredFormat format = LayeredFormat::none;
  LayeredImageInfo info;
  std::vector<int> subimages;        // PSD: OpenImageIO's subimage of each layer
  std::vector<std::string> entries;  // OpenRaster: each layer's PNG entry
  int depth = 8;                     // PSD: bits per channel
};

std::optional<Structure> read_structure(const std::string& path) {
  Structure s;
  s.format = layered_format(path);
  switch (s.format) {
    case LayeredFormat::none:
      return std::nullopt;
    case LayeredFormat::psd: {
      PsdStructure psd = read_psd_structure(path);
      s.info.format = "PSD";
      s.info.width = psd.width;
      s.info.height = psd.height;
      s.depth = psd.depth;
      for (PsdLayer& layer : psd.layers) {
        s.info.layers.push_back(std::move(layer.info));
        s.subimages.push_back(layer.subimage);
      }
      break;
    }
    case LayeredFormat::ora: {
      OraStructure ora = read_ora_structure(path);
      s.info.format = "OpenRaster";
      s.info.width = ora.width;
      s.info.height = ora.height;
      for (OraLayer& layer : ora.layers) {
        s.info.layers.push_back(std::move(layer.info));
        s.entries.push_back(std::move(layer.entry));
      }
      break;
    }
  }
  return s;
}

std::string names_list(const LayeredImageInfo& info) {
  std::string out;
  for (std::size_t i = 0; i < info.layers.size() && i < kNamesListed; ++i) {
    out += (i ? ", '" : "'") + info.layers[i].name + "'";
  }
  if (info.layers.size() > kNamesListed) {
    out += ", … (" + std::to_string(info.layers.size()) + " in all)";
  }
  return out;
}

std::string not_layered(const std::string& path) {
  return "'" + path +
         "' is not a layered image (`layer:` picks a layer of a Photoshop .psd or an "
         "OpenRaster .ora file)";
}

// The index of layer `name` in `s`, or why there is none.
std::optional<std::size_t> find_layer(const Structure& s, const std::string& path,
                                      const std::string& name, std::string& why) {
  const auto& layers = s.info.layers;
  if (layers.empty()) {
    why = "'" + path + "' has no layers";
    if (s.format == LayeredFormat::psd && s.depth != 8) {
      why += " that OpenImageIO 2.4 reads (a " + std::to_string(s.depth) +
             "-bit document keeps its layers apart from the layer records of 8-bit ones)";
    }
    return std::nullopt;
  }
  const auto count = std::count_if(layers.begin(), layers.end(),
                                   [&](const ImageLayerInfo& l) { return l.name == name; });
  if (count == 0) {
    why = "'" + path + "' has no layer named '" + name +
          "' (its layers, back to front: " + names_list(s.info) + ")";
    return std::nullopt;
  }
  if (count > 1) {
    why = "'" + path + "' has " + std::to_string(count) + " layers named '" + name +
          "' (`layer:` picks one by its name: rename the others in the file)";
    return std::nullopt;
  }
  return std::size_t(std::find_if(layers.begin(), layers.end(),
                                  [&](const ImageLayerInfo& l) { return l.name == name; }) -
                     layers.begin());
}

// The structure and index of layer `name`, which has pixels of a size morphox reads; throws
// ImageIoError otherwise.
std::pair<Structure, std::size_t> pick(const std::string& path, const std::string& name) {
  std::optional<Structure> s = read_structure(path);
  if (!s) throw ImageIoError(not_layered(path));
  std::string why;
  const std::optional<std::size_t> index = find_layer(*s, path, name, why);
  if (!index) throw ImageIoError(why);
  const ImageLayerInfo& layer = s->info.layers[*index];
  if (layer.width <= 0 || layer.height <= 0) {
    throw ImageIoError("layer '" + name + "' of '" + path + "' has no pixels");
  }
  if (const std::string problem = source_size_error(layer.width, layer.height); !problem.empty()) {
    throw ImageIoError(path + ": layer '" + name + "': " + problem);
  }
  return {std::move(*s), *index};
}

// OIIO reads a file, not bytes: an OpenRaster layer whose colour conversion needs it (an
// OpenColorIO space) is written to a temp file for it, removed after.
Image read_png_bytes_with_module(const std::string& bytes, const std::string& name,
                                 const std::string& colour_space) {
  std::string temp = (std::filesystem::temp_directory_path() / "morphox-layer-XXXXXX.png").string();
  const int fd = mkstemps(temp.data(), 4);
  if (fd < 0) throw ImageIoError(name + ": cannot create a temp file to read it");
  close(fd);
  struct Remove {
    const std::string& path;
    ~Remove() { std::remove(path.c_str()); }
  } remove{temp};
  {
    std::ofstream out(temp, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out.flush()) throw ImageIoError(name + ": cannot write a temp file to read it");
  }
  try {
    return image_module::table("read '" + name + "'").read_source_image(temp, colour_space);
  } catch (const ImageIoError& e) {
    std::string why = e.what();
    for (std::size_t at = why.find(temp); at != std::string::npos; at = why.find(temp)) {
      why.replace(at, temp.size(), name);
    }
    throw ImageIoError(why);
  }
}

}  // namespace

LayeredFormat layered_format(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  if (!in || !in.read(reinterpret_cast<char*>(magic), 4)) return LayeredFormat::none;
  if (is_psd_magic(magic, 4)) return LayeredFormat::psd;
  if (is_zip_magic(magic, 4) && is_openraster(path)) return LayeredFormat::ora;
  return LayeredFormat::none;
}

std::optional<LayeredImageInfo> read_image_layers(const std::filesystem::path& path) {
  std::optional<Structure> s = read_structure(path.string());
  if (!s) return std::nullopt;
  return std::move(s->info);
}

std::optional<LayerPickProblem> layer_pick_problem(const std::string& path,
                                                   const std::string& layer) {
  if (!std::ifstream(path, std::ios::binary)) return std::nullopt;
  try {
    if (layer.empty()) {
      refuse_unpicked_layers(path);
      return std::nullopt;
    }
    const std::optional<Structure> s = read_structure(path);
    if (!s) return LayerPickProblem{true, not_layered(path)};
    std::string why;
    if (!find_layer(*s, path, layer, why)) return LayerPickProblem{true, why};
  } catch (const ImageIoError& e) {
    return LayerPickProblem{false, e.what()};
  }
  return std::nullopt;
}

void refuse_unpicked_layers(const std::string& path) {
  if (layered_format(path) != LayeredFormat::ora) return;
  const std::optional<Structure> s = read_structure(path);
  throw ImageIoError("'" + path +
                     "' is an OpenRaster file of layers, with no single image to read: pick one "
                     "with `layer:` beside `image:` in a layer of the scene's `layers:` (its "
                     "layers, back to front: " +
                     (s ? names_list(s->info) : "") + ")");
}

Image read_layer_image(const std::string& path, const std::string& colour_space,
                       const std::string& layer) {
  const auto [s, index] = pick(path, layer);
  const ImageLayerInfo& info = s.info.layers[index];
  if (s.format == LayeredFormat::ora) {
    const std::string name = path + ":" + s.entries[index];
    const std::string bytes = read_zip_entry(path, s.entries[index], kMaxPngBytes);
    if (std::optional<Image> image = direct_io::read_png_bytes_source(bytes, name, colour_space)) {
      return std::move(*image);
    }
    return read_png_bytes_with_module(bytes, name, colour_space);
  }
  Image image = image_module::table("read layer '" + layer + "' of '" + path + "'")
                    .read_source_subimage(path, colour_space, s.subimages[index]);
  // The record and OIIO's subimage must be the same layer.
  if (image.width() != info.width || image.height() != info.height) {
    throw ImageIoError(path + ": OpenImageIO reads layer '" + layer + "' as " +
                       std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                       ", its layer record says " + std::to_string(info.width) + "x" +
                       std::to_string(info.height));
  }
  return image;
}

std::optional<AlphaPlane> read_layer_alpha(const std::string& path, const std::string& colour_space,
                                           const std::string& layer) {
  const auto [s, index] = pick(path, layer);
  if (s.format != LayeredFormat::ora) return std::nullopt;
  const std::string name = path + ":" + s.entries[index];
  return direct_io::read_png_bytes_alpha(read_zip_entry(path, s.entries[index], kMaxPngBytes), name,
                                         colour_space);
}

ImageSize read_layer_size(const std::string& path, const std::string& layer) {
  const auto [s, index] = pick(path, layer);
  return {s.info.layers[index].width, s.info.layers[index].height};
}

}  // namespace morphox

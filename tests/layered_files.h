#pragma once
// Layered image files for tests, written byte by byte: no Debian library writes PSD, and an
// OpenRaster file is a zip of a stack.xml and PNGs that the test supplies.
//
// psd_file() writes the smallest Photoshop document that has what the readers read (Adobe's
// Photoshop File Formats Specification): the header (8-bit RGB), empty colour mode data and
// image resources, the layer and mask information section — layer records (rectangle, four
// channels −1 A, 0 R, 1 G, 2 B, blend key, opacity, flags, a Pascal name and the `luni` and
// `lsct` tagged blocks) followed by their uncompressed channel image data — and the merged
// image data (uncompressed RGB planes). Layers are given bottom first, as the file stores them.

#include <zip.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace morphox::testing {

/// One layer record of psd_file().
struct PsdTestLayer {
  std::string name;                ///< the Pascal name (at most 255 bytes)
  std::u16string unicode;          ///< written as a `luni` block when not empty
  int x = 0, y = 0;                ///< left, top on the canvas
  int width = 0, height = 0;       ///< 0 × 0: a record without pixels (a group's boundary)
  std::vector<std::uint8_t> rgba;  ///< straight 8-bit RGBA, width × height × 4
  std::uint8_t opacity = 255;
  bool hidden = false;         ///< flags bit 1
  bool clipped = false;        ///< the clipping byte
  std::string blend = "norm";  ///< the four-character blend key
  /// `lsct` section type: 0 none (a layer), 1 a group's closing record (holding its name,
  /// opacity, visibility and, as `section_blend`, its blend mode), 3 a group's opening divider.
  int section = 0;
  std::string section_blend = "pass";
};

namespace psd_detail {

inline void put_u8(std::string& out, unsigned v) {
  out += char(v & 0xff);
}
inline void put_u16(std::string& out, unsigned v) {
  put_u8(out, v >> 8);
  put_u8(out, v);
}
inline void put_u32(std::string& out, std::uint32_t v) {
  put_u16(out, v >> 16);
  put_u16(out, v & 0xffff);
}
inline void pad_to(std::string& out, std::size_t start, std::size_t multiple) {
  while ((out.size() - start) % multiple != 0) out += '\0';
}

// A tagged block "8BIM" key length data, the data padded to 4 bytes (the length says so).
inline void put_block(std::string& out, const std::string& key, std::string data) {
  while (data.size() % 4 != 0) data += '\0';
  out += "8BIM" + key;
  put_u32(out, std::uint32_t(data.size()));
  out += data;
}

// The channel's plane: `channel` 0..3 of RGBA (A is channel id −1).
inline std::string plane(const PsdTestLayer& layer, int channel) {
  std::string out;
  for (std::size_t i = 0; i + 3 < layer.rgba.size(); i += 4) out += char(layer.rgba[i + channel]);
  return out;
}

}  // namespace psd_detail

/// A Photoshop document of `width` × `height` with `layers` (bottom first) and the merged
/// image `composite` (straight RGB, width × height × 3; zeros when empty).
inline std::string psd_file(int width, int height, const std::vector<PsdTestLayer>& layers,
                            std::vector<std::uint8_t> composite = {}) {
  using namespace psd_detail;
  std::string out = "8BPS";
  put_u16(out, 1);
  out += std::string(6, '\0');
  put_u16(out, 3);  // channels of the composite: RGB
  put_u32(out, std::uint32_t(height));
  put_u32(out, std::uint32_t(width));
  put_u16(out, 8);
  put_u16(out, 3);  // RGB
  put_u32(out, 0);  // colour mode data
  put_u32(out, 0);  // image resources

  std::string info;
  put_u16(info, std::uint16_t(layers.size()));
  const int channel_ids[4] = {-1, 0, 1, 2};  // A, R, G, B
  const int rgba_index[4] = {3, 0, 1, 2};
  for (const PsdTestLayer& layer : layers) {
    if (layer.rgba.size() != std::size_t(layer.width) * std::size_t(layer.height) * 4) {
      throw std::invalid_argument("psd_file: layer '" + layer.name + "' pixels do not match");
    }
    put_u32(info, std::uint32_t(layer.y));
    put_u32(info, std::uint32_t(layer.x));
    put_u32(info, std::uint32_t(layer.y + layer.height));
    put_u32(info, std::uint32_t(layer.x + layer.width));
    put_u16(info, 4);
    for (const int id : channel_ids) {
      put_u16(info, std::uint16_t(id));
      put_u32(info, std::uint32_t(2 + std::size_t(layer.width) * std::size_t(layer.height)));
    }
    info += "8BIM" + layer.blend;
    put_u8(info, layer.opacity);
    put_u8(info, layer.clipped ? 1 : 0);
    put_u8(info, layer.hidden ? 0x02 : 0);
    put_u8(info, 0);
    std::string extra;
    put_u32(extra, 0);  // layer mask data
    put_u32(extra, 0);  // blending ranges
    const std::size_t name_start = extra.size();
    put_u8(extra, std::uint8_t(layer.name.size()));
    extra += layer.name;
    pad_to(extra, name_start, 4);
    if (!layer.unicode.empty()) {
      std::string data;
      put_u32(data, std::uint32_t(layer.unicode.size()));
      for (const char16_t c : layer.unicode) put_u16(data, c);
      put_block(extra, "luni", data);
    }
    if (layer.section != 0) {
      std::string data;
      put_u32(data, std::uint32_t(layer.section));
      data += "8BIM" + layer.section_blend;
      put_block(extra, "lsct", data);
    }
    put_u32(info, std::uint32_t(extra.size()));
    info += extra;
  }
  for (const PsdTestLayer& layer : layers) {
    for (const int c : rgba_index) {
      put_u16(info, 0);  // raw
      info += plane(layer, c);
    }
  }
  pad_to(info, 0, 2);

  std::string section;
  put_u32(section, std::uint32_t(info.size()));
  section += info;
  put_u32(section, 0);  // global layer mask info
  put_u32(out, std::uint32_t(section.size()));
  out += section;

  composite.resize(std::size_t(width) * std::size_t(height) * 3, 0);
  put_u16(out, 0);  // raw
  for (int c = 0; c < 3; ++c) {
    for (std::size_t i = 0; i < std::size_t(width) * std::size_t(height); ++i) {
      out += char(composite[i * 3 + std::size_t(c)]);
    }
  }
  return out;
}

/// A layer of `width` × `height` filled with one straight RGBA colour, `alpha` 0 outside the
/// rectangle [x0, x1) × [y0, y1) of it.
inline std::vector<std::uint8_t> filled_rgba(int width, int height, std::uint8_t r, std::uint8_t g,
                                             std::uint8_t b, std::uint8_t alpha, int x0, int y0,
                                             int x1, int y1) {
  std::vector<std::uint8_t> out(std::size_t(width) * std::size_t(height) * 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = out.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
      const bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = inside ? alpha : 0;
    }
  }
  return out;
}

/// A layer named `name` of `width` × `height` at (x, y) on the canvas: the straight colour
/// `colour` (RGBA) inside the rectangle `inside` ({x0, y0, x1, y1}) of it, transparent outside.
inline PsdTestLayer psd_layer(std::string name, int x, int y, int width, int height,
                              std::array<std::uint8_t, 4> colour, std::array<int, 4> inside) {
  PsdTestLayer layer;
  layer.name = std::move(name);
  layer.x = x;
  layer.y = y;
  layer.width = width;
  layer.height = height;
  layer.rgba = filled_rgba(width, height, colour[0], colour[1], colour[2], colour[3], inside[0],
                           inside[1], inside[2], inside[3]);
  return layer;
}

/// Writes an OpenRaster file: `mimetype` first and stored, as the specification asks, then
/// stack.xml and each (entry name, bytes) of `entries` (the layers' PNGs), deflated.
inline void write_ora(const std::string& path, const std::string& stack_xml,
                      const std::vector<std::pair<std::string, std::string>>& entries,
                      const std::string& mimetype = "image/openraster") {
  int error = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (!zip) throw std::runtime_error("write_ora: cannot create " + path);
  auto add = [&](const std::string& name, const std::string& bytes, bool store) {
    zip_source_t* source = zip_source_buffer(zip, bytes.data(), bytes.size(), 0);
    const zip_int64_t index = source ? zip_file_add(zip, name.c_str(), source, 0) : -1;
    if (index < 0) throw std::runtime_error("write_ora: cannot add " + name);
    if (store) zip_set_file_compression(zip, zip_uint64_t(index), ZIP_CM_STORE, 0);
  };
  add("mimetype", mimetype, true);
  add("stack.xml", stack_xml, false);
  for (const auto& [name, bytes] : entries) add(name, bytes, false);
  // The buffers are read here, so they must live until now.
  if (zip_close(zip) != 0) throw std::runtime_error("write_ora: cannot write " + path);
}

}  // namespace morphox::testing

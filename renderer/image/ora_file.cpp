#include "renderer/image/ora_file.h"

#include <zip.h>

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>

#include "renderer/image/image_header.h"
#include "renderer/image/image_io.h"

namespace morphox {
namespace {

// stack.xml is a few kB; anything near this is not one.
constexpr std::uint64_t kMaxStackBytes = std::uint64_t(16) << 20;

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }  // read-only: nothing to write back
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};
using Zip = std::unique_ptr<zip_t, ZipCloser>;
using ZipFile = std::unique_ptr<zip_file_t, ZipFileCloser>;

[[noreturn]] void damaged(const std::string& path, const std::string& what) {
  throw ImageIoError(path + ": not a readable OpenRaster file (" + what + ")");
}

Zip open_zip(const std::string& path) {
  int code = 0;
  Zip zip(zip_open(path.c_str(), ZIP_RDONLY, &code));
  if (!zip) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    if (code == ZIP_ER_OPEN || code == ZIP_ER_NOENT) {
      throw ImageIoError("cannot open '" + path + "': " + why);
    }
    damaged(path, why);
  }
  return zip;
}

// Up to `max_bytes` of `entry` (all of it when `whole`, which then must not be longer).
std::string read_entry(zip_t* zip, const std::string& path, const std::string& entry,
                       std::uint64_t max_bytes, bool whole) {
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat(zip, entry.c_str(), 0, &stat) != 0 || !(stat.valid & ZIP_STAT_SIZE)) {
    damaged(path, "no entry '" + entry + "'");
  }
  if (whole && stat.size > max_bytes) {
    damaged(path, "entry '" + entry + "' is " + std::to_string(stat.size) + " bytes");
  }
  ZipFile file(zip_fopen(zip, entry.c_str(), 0));
  if (!file) damaged(path, "entry '" + entry + "': " + zip_strerror(zip));
  std::string bytes(std::size_t(std::min<std::uint64_t>(stat.size, max_bytes)), '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const zip_int64_t n = zip_fread(file.get(), bytes.data() + got, bytes.size() - got);
    if (n < 0) damaged(path, "entry '" + entry + "': " + zip_file_strerror(file.get()));
    if (n == 0) break;
    got += std::size_t(n);
  }
  if (whole && got != bytes.size()) damaged(path, "entry '" + entry + "' is truncated");
  bytes.resize(got);
  return bytes;
}

// A whole number attribute (x, y, w, h); `fallback` when absent.
int int_attribute(const pugi::xml_node& node, const char* name, int fallback,
                  const std::string& path) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  const double v = a.as_double(std::nan(""));
  if (!std::isfinite(v) || std::abs(v) > 1e9) {
    damaged(path, std::string("stack.xml: ") + node.name() + " " + name + "=\"" + a.value() + "\"");
  }
  return int(std::lround(v));
}

double opacity_of(const pugi::xml_node& node) {
  return std::clamp(node.attribute("opacity").as_double(1.0), 0.0, 1.0);
}

bool visible_of(const pugi::xml_node& node) {
  return std::string(node.attribute("visibility").as_string("visible")) != "hidden";
}

// svg:src-over → "normal", svg:multiply → "multiply", other spellings as written.
std::string blend_of(const pugi::xml_node& node) {
  std::string op = node.attribute("composite-op").as_string("svg:src-over");
  if (op == "svg:src-over") return "normal";
  if (op.starts_with("svg:")) op.erase(0, 4);
  std::replace(op.begin(), op.end(), '-', ' ');
  return op;
}

struct Group {
  int x = 0, y = 0;
  double opacity = 1.0;
  bool visible = true;
  std::vector<std::string> notes;
};

// The layers of `stack`, top first, inside the groups `outer`.
void collect(zip_t* zip, const std::string& path, const pugi::xml_node& stack, const Group& outer,
             int depth, std::vector<OraLayer>& top_first) {
  if (depth > 64) damaged(path, "stack.xml: stacks nested more than 64 deep");
  for (const pugi::xml_node& child : stack.children()) {
    const std::string kind = child.name();
    if (kind == "stack") {
      Group inner = outer;
      inner.x += int_attribute(child, "x", 0, path);
      inner.y += int_attribute(child, "y", 0, path);
      inner.opacity *= opacity_of(child);
      inner.visible = inner.visible && visible_of(child);
      if (const std::string blend = blend_of(child); blend != "normal") {
        inner.notes.push_back("group '" + std::string(child.attribute("name").as_string()) +
                              "' blends with '" + blend + "'");
      }
      collect(zip, path, child, inner, depth + 1, top_first);
      continue;
    }
    if (kind != "layer") continue;  // text, filters: not layers of pixels
    OraLayer layer;
    layer.entry = child.attribute("src").as_string();
    if (layer.entry.empty()) damaged(path, "stack.xml: a layer without src");
    ImageLayerInfo& info = layer.info;
    info.name = child.attribute("name").as_string();
    info.x = outer.x + int_attribute(child, "x", 0, path);
    info.y = outer.y + int_attribute(child, "y", 0, path);
    info.opacity = outer.opacity * opacity_of(child);
    info.visible = outer.visible && visible_of(child);
    info.blend = blend_of(child);
    info.notes = outer.notes;
    // The size from the PNG's header (its first bytes, inflated from the entry's start).
    std::istringstream header(read_entry(zip, path, layer.entry, 64, false));
    const std::optional<ImageSize> size = read_header_size(header, path + ": " + layer.entry);
    if (!size) damaged(path, "layer '" + info.name + "': '" + layer.entry + "' is not a PNG");
    info.width = size->width;
    info.height = size->height;
    top_first.push_back(std::move(layer));
  }
}

}  // namespace

bool is_zip_magic(const unsigned char* magic, std::size_t size) {
  return size >= 4 && std::memcmp(magic, "PK\x03\x04", 4) == 0;
}

bool is_openraster(const std::string& path) {
  int code = 0;
  Zip zip(zip_open(path.c_str(), ZIP_RDONLY, &code));
  if (!zip) return false;
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat(zip.get(), "mimetype", 0, &stat) != 0) return false;
  try {
    std::string type = read_entry(zip.get(), path, "mimetype", 64, false);
    while (!type.empty() && std::isspace(static_cast<unsigned char>(type.back()))) type.pop_back();
    return type == "image/openraster";
  } catch (const ImageIoError&) {
    return false;
  }
}

OraStructure read_ora_structure(const std::string& path) {
  const Zip zip = open_zip(path);
  const std::string xml = read_entry(zip.get(), path, "stack.xml", kMaxStackBytes, true);
  pugi::xml_document doc;
  if (const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size()); !parsed) {
    damaged(path, std::string("stack.xml: ") + parsed.description() + " at byte " +
                      std::to_string(parsed.offset));
  }
  const pugi::xml_node image = doc.child("image");
  if (!image) damaged(path, "stack.xml has no <image>");
  OraStructure out;
  out.width = int_attribute(image, "w", 0, path);
  out.height = int_attribute(image, "h", 0, path);
  if (out.width <= 0 || out.height <= 0) damaged(path, "stack.xml: the image has no size");
  const pugi::xml_node stack = image.child("stack");
  if (!stack) damaged(path, "stack.xml has no <stack>");
  std::vector<OraLayer> top_first;
  collect(zip.get(), path, stack, {}, 0, top_first);
  out.layers.assign(std::make_move_iterator(top_first.rbegin()),
                    std::make_move_iterator(top_first.rend()));
  return out;
}

std::string read_zip_entry(const std::string& path, const std::string& entry,
                           std::uint64_t max_bytes) {
  const Zip zip = open_zip(path);
  return read_entry(zip.get(), path, entry, max_bytes, true);
}

}  // namespace morphox

#include "renderer/image/psd_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>

#include "renderer/image/image_io.h"

// The sections read (all integers big-endian; PSB, version 2, widens some lengths to 64 bits):
//   header: "8BPS", version, 6 reserved, channels, height, width, depth, colour mode;
//   colour mode data, image resources: a 32-bit length and data (skipped);
//   layer and mask information: a length, then the layer info: a length, a 16-bit layer count
//   (negative: the composite has transparency) and the layer records, bottom layer first,
//   each: top, left, bottom, right; channel count and (id, data length) per channel; "8BIM", a
//   blend key, opacity, clipping, flags (bit 1: hidden), filler; an extra-data length, the
//   mask data and blending ranges (each a length and data), a Pascal name padded to 4 bytes,
//   and tagged blocks ("8BIM"/"8B64", a key, a length, data) up to the extra data's end:
//   `luni` (the Unicode name) and `lsct`/`lsdk` (a group's boundary: type 1 or 2 closes a
//   group, the record carrying its name, opacity and visibility; type 3 opens one).
// The channel image data after the records, and everything after that, is not read.

namespace morphox {
namespace {

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) {
      throw ImageIoError("cannot open '" + path + "': " + std::strerror(errno ? errno : ENOENT));
    }
  }

  [[noreturn]] void damaged(const std::string& what) const {
    throw ImageIoError(path_ + ": not a readable Photoshop file (" + what + ")");
  }

  std::string bytes(std::size_t n, const char* what) {
    std::string out(n, '\0');
    if (n && !in_.read(out.data(), std::streamsize(n))) damaged(std::string("truncated ") + what);
    return out;
  }
  std::uint64_t unsigned_be(int size, const char* what) {
    const std::string b = bytes(std::size_t(size), what);
    std::uint64_t v = 0;
    for (const char c : b) v = v << 8 | std::uint64_t(static_cast<unsigned char>(c));
    return v;
  }
  std::uint8_t u8(const char* what) { return std::uint8_t(unsigned_be(1, what)); }
  std::uint16_t u16(const char* what) { return std::uint16_t(unsigned_be(2, what)); }
  std::uint32_t u32(const char* what) { return std::uint32_t(unsigned_be(4, what)); }
  std::int32_t i32(const char* what) { return std::int32_t(u32(what)); }

  std::uint64_t position() { return std::uint64_t(in_.tellg()); }
  void seek(std::uint64_t to, const char* what) {
    in_.seekg(std::streamoff(to));
    if (!in_) damaged(std::string("truncated ") + what);
  }
  void skip(std::uint64_t n, const char* what) { seek(position() + n, what); }

 private:
  std::string path_;
  std::ifstream in_;
};

// UTF-16BE code units → UTF-8 (unpaired surrogates become U+FFFD).
std::string utf8_from_utf16(const std::vector<std::uint16_t>& units) {
  std::string out;
  auto put = [&](std::uint32_t c) {
    if (c < 0x80) {
      out += char(c);
    } else if (c < 0x800) {
      out += char(0xc0 | c >> 6);
      out += char(0x80 | (c & 0x3f));
    } else if (c < 0x10000) {
      out += char(0xe0 | c >> 12);
      out += char(0x80 | (c >> 6 & 0x3f));
      out += char(0x80 | (c & 0x3f));
    } else {
      out += char(0xf0 | c >> 18);
      out += char(0x80 | (c >> 12 & 0x3f));
      out += char(0x80 | (c >> 6 & 0x3f));
      out += char(0x80 | (c & 0x3f));
    }
  };
  for (std::size_t i = 0; i < units.size(); ++i) {
    const std::uint32_t u = units[i];
    if (u >= 0xd800 && u < 0xdc00 && i + 1 < units.size() && units[i + 1] >= 0xdc00 &&
        units[i + 1] < 0xe000) {
      put(0x10000 + ((u - 0xd800) << 10) + (units[i + 1] - 0xdc00));
      ++i;
    } else if (u >= 0xd800 && u < 0xe000) {
      put(0xfffd);
    } else if (u != 0) {  // Photoshop may end the name with a NUL
      put(u);
    }
  }
  return out;
}

bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80         ? 0
                      : (c >> 5) == 6  ? 1
                      : (c >> 4) == 14 ? 2
                      : (c >> 3) == 30 ? 3
                                       : -1;
    if (extra < 0 || i + std::size_t(extra) >= s.size()) return false;
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(s[i + std::size_t(k)]) >> 6) != 2) return false;
    }
    i += std::size_t(extra) + 1;
  }
  return true;
}

// A Pascal name in the system's legacy encoding, as UTF-8: kept when it already is UTF-8,
// else read as Latin-1.
std::string legacy_name(const std::string& s) {
  if (valid_utf8(s)) return s;
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else {
      out += char(0xc0 | c >> 6);
      out += char(0x80 | (c & 0x3f));
    }
  }
  return out;
}

// Tagged blocks whose length is 64 bits in a PSB.
bool long_in_psb(const std::string& key) {
  static const char* const keys[] = {"LMsk", "Lr16", "Lr32", "Layr", "Mt16", "Mt32", "Mtrn",
                                     "Alph", "FMsk", "lnk2", "FEid", "FXid", "PxSD"};
  return std::any_of(std::begin(keys), std::end(keys), [&](const char* k) { return key == k; });
}

// One layer record, as read.
struct Record {
  ImageLayerInfo info;
  std::string blend_key;
  int section = 0;  // lsct type: 0 a layer, 1/2 a group's end (its record), 3 a group's start
  std::string section_blend;  // a group's blend key (`pass`: pass through)
};

Record read_record(Reader& r, bool psb) {
  Record rec;
  const std::int32_t top = r.i32("layer record"), left = r.i32("layer record");
  const std::int32_t bottom = r.i32("layer record"), right = r.i32("layer record");
  if (bottom < top || right < left) r.damaged("a layer's rectangle is inverted");
  rec.info.x = left;
  rec.info.y = top;
  rec.info.width = int(std::int64_t(right) - left);
  rec.info.height = int(std::int64_t(bottom) - top);
  const std::uint16_t channels = r.u16("layer record");
  if (channels > 56) r.damaged("a layer has more than 56 channels");
  bool mask = false;
  for (std::uint16_t c = 0; c < channels; ++c) {
    const auto id = std::int16_t(r.u16("channel information"));
    r.skip(psb ? 8 : 4, "channel information");
    if (id == -2 || id == -3) mask = true;
  }
  if (r.bytes(4, "layer record") != "8BIM") r.damaged("a layer record's blend signature");
  rec.blend_key = r.bytes(4, "layer record");
  rec.info.opacity = r.u8("layer record") / 255.0;
  const std::uint8_t clipping = r.u8("layer record");
  const std::uint8_t flags = r.u8("layer record");
  r.skip(1, "layer record");
  // Bit 1 of the flags is set for a hidden layer (the specification's "visible" bit is the
  // other way round in every file Photoshop writes).
  rec.info.visible = (flags & 0x02) == 0;
  const std::uint64_t extra = r.u32("layer record");
  const std::uint64_t extra_end = r.position() + extra;
  r.skip(r.u32("layer mask data"), "layer mask data");
  r.skip(r.u32("layer blending ranges"), "layer blending ranges");
  const std::uint8_t name_length = r.u8("layer name");
  rec.info.name = legacy_name(r.bytes(name_length, "layer name"));
  r.skip((4 - (1 + name_length) % 4) % 4, "layer name");
  while (r.position() + 12 <= extra_end) {
    const std::string signature = r.bytes(4, "additional layer information");
    if (signature != "8BIM" && signature != "8B64") break;  // padding, or a writer's own data
    const std::string key = r.bytes(4, "additional layer information");
    const std::uint64_t length = psb && long_in_psb(key)
                                     ? r.unsigned_be(8, "additional layer information")
                                     : r.u32("additional layer information");
    const std::uint64_t start = r.position();
    if (start + length > extra_end) r.damaged("additional layer information overruns its layer");
    if (key == "luni" && length >= 4) {
      const std::uint32_t count = r.u32("Unicode layer name");
      if (4 + std::uint64_t(count) * 2 > length) r.damaged("the Unicode layer name overruns");
      std::vector<std::uint16_t> units(count);
      for (auto& u : units) u = r.u16("Unicode layer name");
      rec.info.name = utf8_from_utf16(units);
    } else if ((key == "lsct" || key == "lsdk") && length >= 4) {
      rec.section = int(r.u32("section divider"));
      if (length >= 12 && r.bytes(4, "section divider") == "8BIM") {
        rec.section_blend = r.bytes(4, "section divider");
      }
    }
    r.seek(start + length, "additional layer information");
  }
  r.seek(extra_end, "layer record");
  if (mask) rec.info.notes.push_back("a layer mask");
  if (clipping != 0) rec.info.notes.push_back("a clipping mask (clipped to the layer below)");
  return rec;
}

}  // namespace

bool is_psd_magic(const unsigned char* magic, std::size_t size) {
  return size >= 4 && std::memcmp(magic, "8BPS", 4) == 0;
}

std::string psd_blend_name(const std::string& key) {
  static const std::map<std::string, std::string> names = {
      {"pass", "pass through"},  {"norm", "normal"},       {"diss", "dissolve"},
      {"dark", "darken"},        {"mul ", "multiply"},     {"idiv", "color burn"},
      {"lbrn", "linear burn"},   {"dkCl", "darker color"}, {"lite", "lighten"},
      {"scrn", "screen"},        {"div ", "color dodge"},  {"lddg", "linear dodge"},
      {"lgCl", "lighter color"}, {"over", "overlay"},      {"sLit", "soft light"},
      {"hLit", "hard light"},    {"vLit", "vivid light"},  {"lLit", "linear light"},
      {"pLit", "pin light"},     {"hMix", "hard mix"},     {"diff", "difference"},
      {"smud", "exclusion"},     {"fsub", "subtract"},     {"fdiv", "divide"},
      {"hue ", "hue"},           {"sat ", "saturation"},   {"colr", "color"},
      {"lum ", "luminosity"}};
  const auto it = names.find(key);
  return it == names.end() ? key : it->second;
}

PsdStructure read_psd_structure(const std::string& path) {
  Reader r(path);
  if (r.bytes(4, "header") != "8BPS") r.damaged("no 8BPS signature");
  const std::uint16_t version = r.u16("header");
  if (version != 1 && version != 2) r.damaged("version " + std::to_string(version));
  const bool psb = version == 2;
  r.skip(6, "header");
  r.u16("header");  // channels of the composite
  PsdStructure out;
  const std::uint32_t height = r.u32("header"), width = r.u32("header");
  if (width == 0 || height == 0 || width > 300000 || height > 300000) r.damaged("its size");
  out.width = int(width);
  out.height = int(height);
  out.depth = r.u16("header");
  out.colour_mode = r.u16("header");
  r.skip(r.u32("colour mode data"), "colour mode data");
  r.skip(r.u32("image resources"), "image resources");
  const std::uint64_t section =
      psb ? r.unsigned_be(8, "layer and mask information") : r.u32("layer and mask information");
  if (section == 0) return out;
  const std::uint64_t info = psb ? r.unsigned_be(8, "layer info") : r.u32("layer info");
  if (info < 2) return out;
  const auto count = std::int16_t(r.u16("layer count"));
  const int records = count < 0 ? -int(count) : int(count);
  // Records bottom to top. A group is a start record (type 3), its layers, and an end record
  // (type 1 or 2) that holds its name, opacity, visibility and blend mode; `open` holds, per
  // group not yet closed, the layers inside it.
  std::vector<std::vector<std::size_t>> open;
  for (int i = 0; i < records; ++i) {
    Record rec = read_record(r, psb);
    if (rec.section == 3) {
      open.emplace_back();
      continue;
    }
    if ((rec.section == 1 || rec.section == 2) && !open.empty()) {
      const std::vector<std::size_t> members = std::move(open.back());
      open.pop_back();
      const std::string blend = rec.section_blend.empty() ? rec.blend_key : rec.section_blend;
      for (const std::size_t m : members) {
        ImageLayerInfo& layer = out.layers[m].info;
        layer.opacity *= rec.info.opacity;
        layer.visible = layer.visible && rec.info.visible;
        if (blend != "pass" && blend != "norm") {
          layer.notes.push_back("group '" + rec.info.name + "' blends with '" +
                                psd_blend_name(blend) + "'");
        }
      }
      if (!open.empty()) open.back().insert(open.back().end(), members.begin(), members.end());
      continue;
    }
    rec.info.blend = psd_blend_name(rec.blend_key);
    if (!open.empty()) open.back().push_back(out.layers.size());
    out.layers.push_back({std::move(rec.info), i + 1});
  }
  return out;
}

}  // namespace morphox

// The output section: frame path, depth, compression, passes and motion blur.

#include "scene/read_sections.h"

#include <algorithm>
#include <cctype>

#include "scene/scene_defaults.h"

namespace morphox::yaml_io {
namespace {

// output.motion_blur: {shutter: fraction of the frame interval in [0, 1], samples: 1 to 256}.
void read_motion_blur(Reader& r, const Entry& e, MotionBlurSettings& blur) {
  const std::string path = "output.motion_blur";
  auto f = r.map(e, path, {"shutter", "samples"});
  if (!f) return;
  if (const Entry* shutter = f->find("shutter")) {
    const std::string p = join_path(path, "shutter");
    double value = 0.0;
    if (r.number(*shutter, p, value)) {
      if (value < 0.0 || value > 1.0) {
        r.error(shutter->where(),
                p + ": must lie in [0, 1] (a fraction of the frame interval), got " +
                    shutter->value.Scalar());
        r.fail(p);
      } else {
        blur.shutter = value;
      }
    }
  }
  if (const Entry* samples = f->find("samples")) {
    const std::string p = join_path(path, "samples");
    int value = 1;
    if (r.integer(*samples, p, value)) {
      if (value < 1 || value > 256) {
        r.error(samples->where(), p + ": must be from 1 to 256, got " + samples->value.Scalar());
        r.fail(p);
      } else {
        blur.samples = value;
      }
    }
  }
}

// "none, rle, …, dwaa[:level] or dwab[:level]", for a message.
std::string exr_compression_list() {
  return or_list(std::size(exr_compression_names), [](std::size_t i) {
    const EnumName<ExrCompression>& n = exr_compression_names[i];
    return std::string(n.name) + (exr_compression_has_level(n.value) ? "[:level]" : "");
  });
}

std::string png_compression_expected() {
  return "a zlib level 0 to 9, or level:filter with a row filter " + enum_name_list<PngFilter>();
}

// The text after `head:`, if any.
struct Spelling {
  std::string head;
  std::optional<std::string> tail;
};
Spelling split_colon(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) return {text, std::nullopt};
  return {text.substr(0, colon), text.substr(colon + 1)};
}

// A PNG compression: `level` or `level:filter`; the filter defaults to that of `fallback`.
std::optional<Compression> png_compression(Reader& r, const Entry& e, const std::string& ext,
                                           const Compression& fallback) {
  const std::string path = "output.compression";
  const std::string text = e.value.Scalar();
  const Spelling s = split_colon(text);
  Compression c = fallback;
  if (!parse_int(s.head, c.level)) {
    r.error(e.where(), path + ": " + text + " is not valid for " + ext + " (expected " +
                           png_compression_expected() + ")");
    return std::nullopt;
  }
  if (c.level < 0 || c.level > 9) {
    r.error(e.where(), path + ": the zlib level must be from 0 to 9, got " + s.head);
    return std::nullopt;
  }
  if (s.tail) {
    const std::optional<PngFilter> filter = enum_from_name<PngFilter>(*s.tail);
    if (!filter) {
      r.error(e.where(), path + ": the row filter after the level must be " +
                             enum_name_list<PngFilter>() + ", got '" + *s.tail + "'");
      return std::nullopt;
    }
    c.filter = *filter;
  }
  return c;
}

// An EXR compression: a method, dwaa and dwab optionally with `:level`.
std::optional<Compression> exr_compression(Reader& r, const Entry& e, const std::string& ext) {
  const std::string path = "output.compression";
  const std::string text = e.value.Scalar();
  const Spelling s = split_colon(text);
  const std::optional<ExrCompression> method = enum_from_name<ExrCompression>(s.head);
  if (!method) {
    r.error(e.where(), path + ": " + text + " is not valid for " + ext + " (expected " +
                           exr_compression_list() + ")");
    return std::nullopt;
  }
  Compression c{Compression::Format::exr, *method, 0, PngFilter::none};
  if (!exr_compression_has_level(*method)) {
    if (s.tail) {
      r.error(e.where(),
              path + ": " + s.head + " takes no level (only dwaa and dwab do), got " + text);
      return std::nullopt;
    }
    return c;
  }
  c.level = default_dwa_level;
  if (s.tail && (!parse_int(*s.tail, c.level) || c.level < 1 || c.level > max_dwa_level)) {
    r.error(e.where(), path + ": the " + s.head + " level must be a whole number from 1 to " +
                           std::to_string(max_dwa_level) + ", got " + text);
    return std::nullopt;
  }
  return c;
}

// output.compression for frames of `extension` (.exr or .png). Without a known output.path
// the spelling says which format it is for: a level is PNG's, a method name EXR's.
void read_compression(Reader& r, const Entry& e, const std::string& extension,
                      OutputSettings& out) {
  const std::string path = "output.compression";
  r.record(path, e.where());
  const std::optional<Compression> fallback = default_compression(extension);
  if (!extension.empty() && !fallback) {
    r.error(e.where(), path + ": " + extension +
                           " frames take no compression setting (only .exr and .png do)");
    r.fail(path);
    return;
  }
  if (!e.value.IsScalar() || e.value.Scalar().empty()) {
    r.error(e.where(), path + ": expected " + png_compression_expected() + " for .png, or " +
                           exr_compression_list() + " for .exr, got " + quoted_scalar(e.value));
    r.fail(path);
    return;
  }
  const std::string text = e.value.Scalar();
  const bool png = fallback ? fallback->format == Compression::Format::png
                            : (std::isdigit(static_cast<unsigned char>(text[0])) ||
                               text[0] == '+' || text[0] == '-');
  const std::optional<Compression> c =
      png ? png_compression(r, e, extension.empty() ? ".png" : extension,
                            fallback ? *fallback : *default_compression(".png"))
          : exr_compression(r, e, extension.empty() ? ".exr" : extension);
  if (c) {
    out.compression = c;
  } else {
    r.fail(path);
  }
}

}  // namespace

void read_output(Reader& r, const Entry& e) {
  auto f = r.map(e, "output", {"path", "depth", "compression", "passes", "motion_blur"});
  if (!f) return;
  Scene& scene = r.scene();
  OutputSettings& out = scene.output;
  scene.output_location = f->location;
  std::string extension;
  if (const Entry* path = f->find("path")) {
    std::string value;
    if (r.text(*path, "output.path", value)) {
      extension = output_extension(value);
      if (value.empty()) {
        r.error(path->where(), "output.path: must not be empty");
        r.fail("output.path");
      } else if (!default_depth(extension)) {
        r.error(path->where(), "output.path: unsupported image format '" + extension +
                                   "' (expected " + output_extension_list() + ")");
        r.fail("output.path");
        extension.clear();
      } else {
        out.path = resolve_path(scene.base_dir, value);
        out.depth = *default_depth(extension);
        out.compression = default_compression(extension);
      }
    }
  }
  if (const Entry* depth = f->find("depth")) {
    OutputDepth value = OutputDepth::uint8;
    if (r.choice(*depth, "output.depth", value)) {
      if (!extension.empty() && !depth_allowed(extension, value)) {
        r.error(depth->where(), "output.depth: " + depth->value.Scalar() + " is not valid for " +
                                    extension + " (expected " + allowed_depths(extension) + ")");
        r.fail("output.depth");
      } else {
        out.depth = value;
      }
    }
  }
  if (const Entry* compression = f->find("compression")) {
    read_compression(r, *compression, extension, out);
  }
  if (const Entry* passes = f->find("passes")) {
    const std::string path = "output.passes";
    if (r.sequence(*passes, path)) {
      out.passes.clear();
      for (std::size_t i = 0; i < passes->value.size(); ++i) {
        const std::string item_path = index_path(path, i);
        Entry item{item_path, passes->value[i], passes->value[i]};
        Pass pass = Pass::rgba;
        if (!r.choice(item, item_path, pass)) continue;
        if (std::find(out.passes.begin(), out.passes.end(), pass) != out.passes.end()) {
          r.error(item.where(), path + ": pass '" + item.value.Scalar() + "' is listed twice");
          continue;
        }
        if (pass != Pass::rgba && !extension.empty() && extension != ".exr") {
          r.error(item.where(), path + ": pass '" + item.value.Scalar() +
                                    "' needs an .exr output (output.path is " + extension + ")");
          continue;
        }
        out.passes.push_back(pass);
      }
    }
  }
  if (const Entry* blur = f->find("motion_blur")) read_motion_blur(r, *blur, out.motion_blur);
}

}  // namespace morphox::yaml_io

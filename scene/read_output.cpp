// The output section: frame path, depth, compression, passes and motion blur.

#include "core/output_format.h"
#include "scene/read_sections.h"

#include <algorithm>
#include <cctype>
#include <vector>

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
  return "a zlib level 0 to 9, optionally followed by :filter (" + enum_name_list<PngFilter>() +
         ") and :strategy (" + enum_name_list<ZlibStrategy>() + ")";
}

// `text` split at its colons: "1:paeth:rle" → {"1", "paeth", "rle"}.
std::vector<std::string> split_colons(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t colon; (colon = text.find(':', start)) != std::string::npos; start = colon + 1) {
    parts.push_back(text.substr(start, colon - start));
  }
  parts.push_back(text.substr(start));
  return parts;
}

// One word of a compression spelling, from the table of `E`; reports `what` otherwise.
template <typename E>
bool compression_word(Reader& r, const Entry& e, const std::string& word, const char* what,
                      E& out) {
  if (std::optional<E> value = enum_from_name<E>(word)) {
    out = *value;
    return true;
  }
  r.error(e.where(), "output.compression: the " + std::string(what) + " must be " +
                         enum_name_list<E>() + ", got '" + word + "'");
  return false;
}

// A PNG compression: `level[:filter[:strategy]]`. An omitted filter is adaptive and an omitted
// strategy zlib's default, so a bare level writes what OIIO writes at that level.
std::optional<Compression> png_compression(Reader& r, const Entry& e, const std::string& ext) {
  const std::string path = "output.compression";
  const std::string text = e.value.Scalar();
  const std::vector<std::string> parts = split_colons(text);
  Compression c{Compression::Format::png};
  if (parts.size() > 3 || !parse_int(parts[0], c.level)) {
    r.error(e.where(), path + ": " + text + " is not valid for " + ext + " (expected " +
                           png_compression_expected() + ")");
    return std::nullopt;
  }
  if (c.level < 0 || c.level > 9) {
    r.error(e.where(), path + ": the zlib level must be from 0 to 9, got " + parts[0]);
    return std::nullopt;
  }
  if (parts.size() > 1 && !compression_word(r, e, parts[1], "row filter", c.filter)) {
    return std::nullopt;
  }
  if (parts.size() > 2 && !compression_word(r, e, parts[2], "zlib strategy", c.strategy)) {
    return std::nullopt;
  }
  return c;
}

// An EXR compression: a method, dwaa and dwab optionally with `:level`.
std::optional<Compression> exr_compression(Reader& r, const Entry& e, const std::string& ext) {
  const std::string path = "output.compression";
  const std::string text = e.value.Scalar();
  const std::vector<std::string> parts = split_colons(text);
  const std::optional<ExrCompression> method = enum_from_name<ExrCompression>(parts[0]);
  if (!method || parts.size() > 2) {
    r.error(e.where(), path + ": " + text + " is not valid for " + ext + " (expected " +
                           exr_compression_list() + ")");
    return std::nullopt;
  }
  Compression c{Compression::Format::exr, *method};
  if (!exr_compression_has_level(*method)) {
    if (parts.size() > 1) {
      r.error(e.where(),
              path + ": " + parts[0] + " takes no level (only dwaa and dwab do), got " + text);
      return std::nullopt;
    }
    return c;
  }
  c.level = default_dwa_level;
  if (parts.size() > 1 &&
      (!parse_int(parts[1], c.level) || c.level < 1 || c.level > max_dwa_level)) {
    r.error(e.where(), path + ": the " + parts[0] + " level must be a whole number from 1 to " +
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
  const std::optional<Compression> format_default = default_compression(extension);
  if (!extension.empty() && !format_default) {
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
  const bool png = format_default ? format_default->format == Compression::Format::png
                                  : (std::isdigit(static_cast<unsigned char>(text[0])) ||
                                     text[0] == '+' || text[0] == '-');
  const std::optional<Compression> c =
      png ? png_compression(r, e, extension.empty() ? ".png" : extension)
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
  // An output.path given by an override (`render -o`, LoadOptions::output_pattern) may pick
  // another format than the file's: the file's own depth and compression for its format then
  // give way to the new format's defaults, while overridden ones must fit it.
  bool path_overridden = false;
  if (const Entry* path = f->find("path")) {
    path_overridden = !r.from_file(*path);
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
      if (!extension.empty() && !depth_allowed(extension, value) && path_overridden &&
          r.from_file(*depth)) {
        // keeps the new format's default depth
      } else if (!extension.empty() && !depth_allowed(extension, value)) {
        r.error(depth->where(), "output.depth: " + depth->value.Scalar() + " is not valid for " +
                                    extension + " (expected " + allowed_depths(extension) + ")");
        r.fail("output.depth");
      } else {
        out.depth = value;
      }
    }
  }
  if (const Entry* compression = f->find("compression")) {
    if (path_overridden && r.from_file(*compression) && !extension.empty()) {
      // Read for the file's own format, kept only if it is also the new one's.
      OutputSettings own;
      std::vector<Diagnostic> ignored;
      UnparsedPaths unparsed;
      Reader quiet(r.scene(), ignored, unparsed);
      read_compression(quiet, *compression, "", own);
      const std::optional<Compression> fallback = default_compression(extension);
      if (own.compression && fallback && own.compression->format == fallback->format) {
        read_compression(r, *compression, extension, out);
      }
    } else {
      read_compression(r, *compression, extension, out);
    }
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

#include "core/output_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace morphox {
namespace {

constexpr OutputDepth integer_depths[] = {OutputDepth::uint8, OutputDepth::uint16};
constexpr OutputDepth eight_bit[] = {OutputDepth::uint8};
constexpr OutputDepth float_depths[] = {OutputDepth::half, OutputDepth::float32};
constexpr OutputDepth tiff_depths[] = {OutputDepth::uint8, OutputDepth::uint16,
                                       OutputDepth::float32};

// Why these two: docs/scene-format.md, `output.compression` (PNG: 0.16–0.47× the time of zlib
// level 6 at 0.92–1.07× its size; EXR: OIIO's default).
constexpr Compression png_default{Compression::Format::png, ExrCompression::zips, 1,
                                  PngFilter::paeth, ZlibStrategy::rle};
constexpr Compression exr_default{Compression::Format::exr, ExrCompression::zip};

// 8-bit for the integer formats, half for EXR.
constexpr OutputFormat formats[] = {{".png", OutputDepth::uint8, integer_depths, png_default},
                                    {".exr", OutputDepth::half, float_depths, exr_default},
                                    {".tif", OutputDepth::uint8, tiff_depths, std::nullopt},
                                    {".tiff", OutputDepth::uint8, tiff_depths, std::nullopt},
                                    {".jpg", OutputDepth::uint8, eight_bit, std::nullopt},
                                    {".jpeg", OutputDepth::uint8, eight_bit, std::nullopt}};

}  // namespace

std::span<const OutputFormat> output_formats() {
  return formats;
}

const OutputFormat* output_format(std::string_view extension) {
  for (const OutputFormat& f : formats) {
    if (f.extension == extension) return &f;
  }
  return nullptr;
}

std::string output_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::string output_extension_list() {
  return or_list(std::size(formats), [](std::size_t i) { return formats[i].extension; });
}

std::optional<OutputDepth> default_depth(std::string_view extension) {
  const OutputFormat* f = output_format(extension);
  if (!f) return std::nullopt;
  return f->default_depth;
}

bool depth_allowed(std::string_view extension, OutputDepth depth) {
  const OutputFormat* f = output_format(extension);
  return f && std::find(f->depths.begin(), f->depths.end(), depth) != f->depths.end();
}

std::string allowed_depths(std::string_view extension) {
  const OutputFormat* f = output_format(extension);
  if (!f) return "";
  return or_list(f->depths.size(), [&](std::size_t i) { return enum_name(f->depths[i]); });
}

OutputDepth depth_for_output(const std::string& path, OutputDepth depth) {
  const std::string extension = output_extension(path);
  const OutputFormat* f = output_format(extension);
  if (!f || depth_allowed(extension, depth)) return depth;
  return f->default_depth;
}

std::optional<Compression> default_compression(std::string_view extension) {
  const OutputFormat* f = output_format(extension);
  if (!f) return std::nullopt;
  return f->default_compression;
}

std::optional<Compression> compression_for_output(const std::string& path,
                                                  const std::optional<Compression>& compression) {
  const std::optional<Compression> fallback = default_compression(output_extension(path));
  if (compression && fallback && compression->format == fallback->format) return compression;
  return fallback;
}

}  // namespace morphox

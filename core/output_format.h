#pragma once
/// The image formats frames can be written in: their extensions, depths and default
/// compression, and how the compression settings are spelled (`output.compression`,
/// docs/scene-format.md). Shared by the scene's validation and the image writers.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/enum_name.h"
#include "morphox/settings.h"

namespace morphox {

inline constexpr EnumName<OutputDepth> depth_names[] = {{"8", OutputDepth::uint8},
                                                        {"16", OutputDepth::uint16},
                                                        {"half", OutputDepth::half},
                                                        {"float", OutputDepth::float32}};
/// `output.compression` for .exr; dwaa and dwab may add a level (`dwaa:45`).
inline constexpr EnumName<ExrCompression> exr_compression_names[] = {
    {"none", ExrCompression::none}, {"rle", ExrCompression::rle},
    {"zips", ExrCompression::zips}, {"zip", ExrCompression::zip},
    {"piz", ExrCompression::piz},   {"pxr24", ExrCompression::pxr24},
    {"b44", ExrCompression::b44},   {"b44a", ExrCompression::b44a},
    {"dwaa", ExrCompression::dwaa}, {"dwab", ExrCompression::dwab}};
/// The row filter of a PNG `output.compression` (`1:up`).
inline constexpr EnumName<PngFilter> png_filter_names[] = {
    {"none", PngFilter::none},   {"sub", PngFilter::sub},
    {"up", PngFilter::up},       {"average", PngFilter::average},
    {"paeth", PngFilter::paeth}, {"adaptive", PngFilter::adaptive}};
/// The zlib strategy of a PNG `output.compression` (`1:paeth:rle`).
inline constexpr EnumName<ZlibStrategy> zlib_strategy_names[] = {
    {"default", ZlibStrategy::standard},
    {"filtered", ZlibStrategy::filtered},
    {"huffman", ZlibStrategy::huffman},
    {"rle", ZlibStrategy::rle},
    {"fixed", ZlibStrategy::fixed}};
template <>
constexpr std::span<const EnumName<OutputDepth>> enum_names() {
  return depth_names;
}
template <>
constexpr std::span<const EnumName<ExrCompression>> enum_names() {
  return exr_compression_names;
}
template <>
constexpr std::span<const EnumName<PngFilter>> enum_names() {
  return png_filter_names;
}
template <>
constexpr std::span<const EnumName<ZlibStrategy>> enum_names() {
  return zlib_strategy_names;
}

/// Whether an EXR method takes a level after a colon (`dwaa:45`).
constexpr bool exr_compression_has_level(ExrCompression c) {
  return c == ExrCompression::dwaa || c == ExrCompression::dwab;
}

/// `c` as a scene file spells it: "zips", "dwaa:45" (.exr); "1:paeth:rle" (.png: level, row
/// filter, zlib strategy).
inline std::string compression_name(const Compression& c) {
  std::string name;
  if (c.format == Compression::Format::png) {
    name = std::to_string(c.level);
    name.append(1, ':').append(enum_name(c.filter));
    name.append(1, ':').append(enum_name(c.strategy));
    return name;
  }
  name = enum_name(c.exr);
  if (exr_compression_has_level(c.exr)) name.append(1, ':').append(std::to_string(c.level));
  return name;
}

/// An image format frames can be written in, by file extension.
struct OutputFormat {
  std::string_view extension;           ///< lower case, with the dot: ".png"
  OutputDepth default_depth;            ///< the depth without `output.depth`
  std::span<const OutputDepth> depths;  ///< the depths `output.depth` may name, in enum order
  /// Without `output.compression` (the choice: docs/scene-format.md, `output.compression`);
  /// nothing for formats without the setting (OIIO's own choice is used).
  std::optional<Compression> default_compression;
};

/// Every output format, in the order messages list them (.png, .exr, .tif, .tiff, .jpg, .jpeg).
std::span<const OutputFormat> output_formats();

/// The format for `extension` (".png"; compared as given, so lower-case it first); nothing
/// for an unsupported one.
const OutputFormat* output_format(std::string_view extension);

/// The extension of `path`, lower-cased: "out/a.####.EXR" → ".exr"; "" without one.
std::string output_extension(const std::string& path);

/// ".png, .exr, .tif, .tiff, .jpg or .jpeg": the supported extensions, for a message.
std::string output_extension_list();

/// The default depth for `extension`; nothing for an unsupported format.
std::optional<OutputDepth> default_depth(std::string_view extension);

/// Whether `output.depth` may be `depth` for `extension`.
bool depth_allowed(std::string_view extension, OutputDepth depth);

/// The depths `extension` allows, for a message: "8 or 16", "half or float".
std::string allowed_depths(std::string_view extension);

/// The depth to write `path` in when a scene asked for `depth` (possibly for another format,
/// as when `render --output` changes it): `depth` if the format allows it, else the format's
/// default. An unsupported format keeps `depth`.
OutputDepth depth_for_output(const std::string& path, OutputDepth depth);

/// The DWA level of `dwaa` / `dwab` written without one (OpenEXR's and Nuke's default).
inline constexpr int default_dwa_level = 45;
/// The largest DWA level `output.compression` accepts (OpenEXR takes any; this is far past
/// visibly lossless).
inline constexpr int max_dwa_level = 1000;

/// The compression frames of `extension` get without `output.compression`; nothing for a format
/// without the setting (.tif, .jpg) or an unsupported one.
std::optional<Compression> default_compression(std::string_view extension);

/// The compression to write `path` with when a scene asked for `compression` (possibly for
/// another format, as when `render --output` changes it): `compression` if it is for the
/// format of `path`, else that format's default.
std::optional<Compression> compression_for_output(const std::string& path,
                                                  const std::optional<Compression>& compression);

}  // namespace morphox

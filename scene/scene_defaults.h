#pragma once
/// Defaults that depend on other fields, in one place: the loader fills scenes from files with
/// them, and scenes built in code (tests, benchmarks) call the same functions.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace morphox {

/// The exterior a method gets unless the scene names one: mean value coordinates are defined
/// everywhere (deform), harmonic and green ones only inside the cage (clear).
Exterior default_exterior(CoordinateMethod method);

/// The frames rendered without `timeline.frames`: every frame from the first key to the last
/// (at most 1,000,000 of them), frame 1 when there are no keys.
std::vector<int> default_frames(const std::vector<Key>& keys);

/// An image format frames can be written in, by file extension.
struct OutputFormat {
  std::string_view extension;           ///< lower case, with the dot: ".png"
  OutputDepth default_depth;            ///< the depth without `output.depth`
  std::span<const OutputDepth> depths;  ///< the depths `output.depth` may name, in enum order
  /// Without `output.compression` (chosen by the encoding table of docs/performance.md);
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

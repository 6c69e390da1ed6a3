#pragma once
/// PNG and OpenEXR without OpenImageIO: libpng (png_file.h) and OpenEXR (exr_file.h) called
/// directly, producing the bytes and pixel values the OIIO module produces, so that a render
/// of PNG or EXR frames from a PNG or EXR source never loads the module and its ~260 shared
/// libraries (0.2–0.3 s of dynamic linking). image_module.cpp calls these first and the
/// module for everything they leave (other formats, OpenColorIO names, unusual EXR layouts).

#include <atomic>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "renderer/image/image_io.h"

namespace morphox::direct_io {

/// read_source_image for a PNG or EXR file (recognised by its first bytes, whatever its
/// extension); nothing if the file or the colour space is one this path leaves to OIIO.
/// `cancel` (core/cancel.h): Cancelled is thrown within a few dozen rows of it being set.
std::optional<Image> read_source_image(const std::string& path, const std::string& colour_space,
                                       const std::atomic<bool>* cancel = nullptr);

/// read_source_alpha for the files read_source_image above reads (and only those): the alpha
/// values it would give, without the colour channels (PNG a row at a time).
std::optional<AlphaPlane> read_source_alpha(const std::string& path,
                                            const std::string& colour_space,
                                            const std::atomic<bool>* cancel = nullptr);

/// The same two of a file in a seekable stream, from its current position (what the path
/// forms read; the fuzz targets tools/fuzz/fuzz_png.cpp and fuzz_exr.cpp give them bytes).
/// `name` is the file's name in messages.
std::optional<Image> read_source_image(std::istream& in, const std::string& name,
                                       const std::string& colour_space,
                                       const std::atomic<bool>* cancel = nullptr);
std::optional<AlphaPlane> read_source_alpha(std::istream& in, const std::string& name,
                                            const std::string& colour_space,
                                            const std::atomic<bool>* cancel = nullptr);

/// The same two for a PNG file's bytes in memory (an OpenRaster layer), named `name` in
/// messages: nothing if the colour space (or the file's own tag) is one left to OIIO.
std::optional<Image> read_png_bytes_source(std::string_view bytes, const std::string& name,
                                           const std::string& colour_space,
                                           const std::atomic<bool>* cancel = nullptr);
std::optional<AlphaPlane> read_png_bytes_alpha(std::string_view bytes, const std::string& name,
                                               const std::string& colour_space,
                                               const std::atomic<bool>* cancel = nullptr);

/// Whether colour_space_error accepts `name` without OIIO: a built-in name
/// (transfer_function.h) while $OCIO is unset.
bool knows_colour_space(const std::string& name);

/// Whether write_frame below writes `path` (.png and .exr).
bool writes(const std::string& path);

/// write_frame of image_io.h for .png and .exr.
bool write_frame(const std::string& path, const Image& image, const FrameWriteSettings& settings,
                 const std::atomic<bool>* cancel, std::span<const DataLayer> layers,
                 std::span<const HeaderAttribute> attributes = {});

}  // namespace morphox::direct_io

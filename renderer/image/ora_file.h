#pragma once
/// OpenRaster files (.ora; the OpenRaster specification, as GIMP, Krita and MyPaint write
/// them): a zip whose first entry `mimetype` reads `image/openraster`, with `stack.xml`
/// describing the canvas and the layers, each a PNG entry of the zip. Read with libzip and
/// pugixml; a layer's PNG is decoded by the direct path (direct_io.h).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "morphox/image_file.h"

namespace morphox {

/// One layer of an OpenRaster file: what read_image_layers reports, and its PNG entry.
struct OraLayer {
  ImageLayerInfo info;
  std::string entry;  ///< the `src` path of its PNG inside the zip
};

struct OraStructure {
  int width = 0;  ///< the canvas (`<image w h>`)
  int height = 0;
  std::vector<OraLayer> layers;  ///< back to front (stack.xml lists them top first)
};

/// Whether `magic` (a file's first bytes) starts a zip file: "PK\3\4".
bool is_zip_magic(const unsigned char* magic, std::size_t size);

/// Whether `path` (a zip) is an OpenRaster file: its `mimetype` entry reads image/openraster.
/// False for any zip that is not (or cannot be read).
bool is_openraster(const std::string& path);

/// The canvas and layers of the OpenRaster file `path`, with each layer's size read from its
/// PNG's header. Throws ImageIoError naming the file when the zip, stack.xml or a layer's
/// entry is missing or damaged.
OraStructure read_ora_structure(const std::string& path);

/// The bytes of `entry` in the zip `path`; ImageIoError if it is missing, damaged or larger
/// than `max_bytes`.
std::string read_zip_entry(const std::string& path, const std::string& entry,
                           std::uint64_t max_bytes);

}  // namespace morphox

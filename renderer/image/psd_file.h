#pragma once
/// The layer structure of a Photoshop document (.psd, and .psb, its large format), read from
/// its header and layer records as Adobe's Photoshop File Formats Specification lays them out,
/// without any pixels: what OpenImageIO's reader (which gives the pixels: image_io.cpp) leaves
/// out — opacity, visibility, blend modes, groups, Unicode names.

#include <string>
#include <vector>

#include "morphox/image_file.h"

namespace morphox {

/// One layer of a PSD: what read_image_layers reports, and where OpenImageIO finds its pixels.
struct PsdLayer {
  ImageLayerInfo info;
  /// OpenImageIO 2.4's subimage of the layer's record: 1 + its index among the file's layer
  /// records (subimage 0 is the composite; group records are subimages too).
  int subimage = 0;
};

/// A PSD's canvas and layers.
struct PsdStructure {
  int width = 0;
  int height = 0;
  int depth = 8;                 ///< bits per channel: 1, 8, 16 or 32
  int colour_mode = 3;           ///< 3 RGB, 1 greyscale, … (the header's mode)
  std::vector<PsdLayer> layers;  ///< back to front (the records' order); groups folded in
};

/// Whether `magic` (a file's first bytes) starts a Photoshop document: "8BPS".
bool is_psd_magic(const unsigned char* magic, std::size_t size);

/// Reads `path`'s structure. Throws ImageIoError naming the file for a file that cannot be
/// opened or whose header or layer records are damaged.
PsdStructure read_psd_structure(const std::string& path);

/// The blend mode of a PSD key as ImageLayerInfo::blend names it: `norm` → "normal",
/// `mul ` → "multiply", …; an unknown key as itself.
std::string psd_blend_name(const std::string& key);

}  // namespace morphox

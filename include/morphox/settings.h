#pragma once
/// The settings' vocabulary shared by the scene description (scene.h) and the renderer's
/// layers: the enumerations a scene chooses from, frame rates, the mesh's accuracy settings,
/// motion blur and frame compression. Plain data; the spellings scene files use are in
/// docs/scene-format.md.

namespace morphox {

enum class CoordinateMethod { mean_value, harmonic, green };
enum class Mapping { forward, inverse };
enum class Exterior { deform, clear };
enum class Filter { nearest, bilinear, bicubic, ewa, adaptive };
enum class Interpolation { step, linear, catmull_rom, tcb, arap };
/// What an EXR frame carries besides its RGBA (docs/passes.md): data passes (st, coverage,
/// motion) and, for a scene with layers, each layer alone (`layers`) and an ID matte
/// (`cryptomatte`).
enum class Pass { rgba, st, coverage, motion, layers, cryptomatte };
enum class OutputDepth { uint8, uint16, half, float32 };
/// OpenEXR's compression methods (`output.compression` of an .exr output).
enum class ExrCompression { none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab };
/// PNG row filters (libpng's; `adaptive` picks one of the other four per row).
enum class PngFilter { none, sub, up, average, paeth, adaptive };
/// zlib's strategies for a PNG (`standard` is zlib's Z_DEFAULT_STRATEGY, spelled `default`).
enum class ZlibStrategy { standard, filtered, huffman, rle, fixed };

/// A frame rate such as 24 or 24000/1001.
struct Rational {
  int numerator = 24;
  int denominator = 1;
};

struct MeshSettings {
  /// Longest edge of the rest-domain mesh, in pixels.
  double spacing = 16.0;
  /// Bound on the summed coordinate interpolation error Σ_i |c_i − I_h c_i| inside a triangle
  /// (docs/math.md §4.2): the pose-independent criterion. Forward renders use it for the
  /// harmonic singular-vertex grading only; meshes of one pose (harmonic `mapping: inverse`)
  /// and the harmonic reference of `verify` are refined to it.
  double tolerance = 1.2e-3;
  /// Bound on the error of the rendered piecewise-linear map, in output pixels, at the checked
  /// points of every triangle for the scene's own poses (docs/math.md §4.2): what forward
  /// renders refine to.
  double map_tolerance = 0.07;
};

/// Motion blur: every frame averages `samples` renders (in linear light) of the poses at
/// sub-frame times spread evenly over `shutter` frames centred on the frame.
struct MotionBlurSettings {
  double shutter = 0.5;  ///< open time as a fraction of the frame interval, in [0, 1]
  int samples = 1;       ///< renders averaged per frame; 1 = no motion blur
  bool enabled() const { return samples > 1 && shutter > 0.0; }
};

/// How frames are packed (`output.compression`, docs/scene-format.md): an OpenEXR method for
/// .exr (dwaa/dwab with a level), a zlib level, row filter and zlib strategy for .png. The members
/// of the other format are unused; defaults come from default_compression (core/output_format.h).
struct Compression {
  enum class Format { exr, png };
  Format format = Format::png;
  ExrCompression exr = ExrCompression::zips;
  /// exr dwaa/dwab: OpenEXR's dwaCompressionLevel (1 to 1000); png: the zlib level (0 to 9).
  int level = 0;
  PngFilter filter = PngFilter::adaptive;          ///< png only
  ZlibStrategy strategy = ZlibStrategy::standard;  ///< png only
  bool operator==(const Compression&) const = default;
};

}  // namespace morphox

#pragma once
/// Cryptomatte ID mattes (Psyop's specification, v1.2): the ids, manifest and header metadata of
/// named layers, and each pixel's ranks of (id, coverage), written as Nuke's, Fusion's and
/// Blender's Cryptomatte nodes read them: channels `<layer>00.R/G/B/A`, `<layer>01…`, each RGBA
/// holding (id, coverage, id, coverage) of two ranks, largest coverage first.

#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace morphox {

/// MurmurHash3_x86_32 (Austin Appleby's public-domain hash) of `bytes`.
std::uint32_t murmur_hash3_32(std::string_view bytes, std::uint32_t seed = 0);

/// The id of a name in a Cryptomatte: MurmurHash3_32 (seed 0) of its UTF-8 bytes, with bit 23
/// flipped when the exponent bits are all 0 or all 1, so that as a float32 it is a normal
/// finite number (no denormal, infinity or NaN a compositor could flush or mangle).
struct CryptomatteId {
  std::uint32_t bits = 0;

  /// The id as the float32 a channel carries (the bits reinterpreted: `uint32_to_float32`).
  float value() const { return std::bit_cast<float>(bits); }
  /// The 8 lowercase hex digits of the bits, as in the manifest.
  std::string hex() const;
};

/// The id of `name`.
CryptomatteId cryptomatte_id(std::string_view name);

/// The metadata key of the Cryptomatte layer `layer` (e.g. "CryptoObject"): the first 7 hex
/// digits of its id, as in `cryptomatte/<key>/name`.
std::string cryptomatte_key(std::string_view layer);

/// The manifest: the JSON object {"<name>": "<hex of its id>", …} with the names in the order
/// given, escaped as JSON strings (UTF-8 passed through).
std::string cryptomatte_manifest(std::span<const std::string> names);

/// The header attributes of the Cryptomatte layer `layer` whose ids are those of `names`:
/// (`cryptomatte/<key>/name`, layer), (…/hash, "MurmurHash3_32"),
/// (…/conversion, "uint32_to_float32"), (…/manifest, cryptomatte_manifest(names)).
std::vector<std::pair<std::string, std::string>> cryptomatte_metadata(
    std::string_view layer, std::span<const std::string> names);

/// The per-pixel ranks of a Cryptomatte layer on a width × height image: the `ranks` largest
/// coverages of the ids added at each pixel with their ids, largest first; (0, 0) after the last.
/// Not thread-safe; the result does not depend on the order of pixels, only of the adds.
class CryptomatteRanks {
 public:
  /// `ranks`: how many (id, coverage) pairs a pixel keeps, even and ≥ 2 (6 is the usual
  /// three RGBA groups); throws std::invalid_argument otherwise or for a negative size.
  CryptomatteRanks(int width, int height, int ranks = 6);

  /// Adds the coverage of `id` at every pixel: `coverage` holds width × height values
  /// (row-major), each in [0, 1] up to rounding; zero (or negative) coverage is not recorded.
  /// Where coverages tie, the id added first keeps the higher rank; where more ids cover a
  /// pixel than it has ranks, the smallest coverages are dropped. Throws
  /// std::invalid_argument for a coverage of the wrong size.
  void add(CryptomatteId id, std::span<const float> coverage);

  /// The number of RGBA groups (ranks / 2).
  int groups() const { return ranks_ / 2; }

  /// Group `group` (0 … groups() − 1) as width × height × 4 floats, pixel-interleaved:
  /// (id, coverage) of rank 2·group, then of rank 2·group + 1 — the channels
  /// `<layer>0<group>.R, .G, .B, .A`.
  std::vector<float> group(int group) const;

 private:
  int width_;
  int height_;
  int ranks_;
  int used_ = 0;  // ranks any pixel may hold so far: min(adds, ranks)
  // Per rank, per pixel: the id's float and its coverage (allocated as ranks come into use).
  std::vector<std::vector<float>> ids_;
  std::vector<std::vector<float>> coverages_;
};

}  // namespace morphox

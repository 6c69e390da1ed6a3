#include "renderer/composite/cryptomatte.h"

#include <cstdio>
#include <stdexcept>

namespace morphox {
namespace {

std::uint32_t rotate_left(std::uint32_t x, int r) {
  return (x << r) | (x >> (32 - r));
}

// One 4-byte block's contribution to the hash (the body and the tail share it).
std::uint32_t scramble(std::uint32_t k) {
  k *= 0xcc9e2d51u;
  k = rotate_left(k, 15);
  return k * 0x1b873593u;
}

void append_json_string(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", unsigned(static_cast<unsigned char>(c)));
      out += escaped;
    } else {
      out += c;  // UTF-8 bytes pass through
    }
  }
  out += '"';
}

}  // namespace

std::uint32_t murmur_hash3_32(std::string_view bytes, std::uint32_t seed) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t length = bytes.size();
  std::uint32_t h = seed;
  const std::size_t blocks = length / 4;
  for (std::size_t i = 0; i < blocks; ++i) {
    const unsigned char* b = data + 4 * i;  // little-endian, whatever the machine's order
    const std::uint32_t k = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 |
                            std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
    h ^= scramble(k);
    h = rotate_left(h, 13) * 5 + 0xe6546b64u;
  }
  const unsigned char* tail = data + 4 * blocks;
  std::uint32_t k = 0;
  switch (length & 3) {
    case 3:
      k ^= std::uint32_t(tail[2]) << 16;
      [[fallthrough]];
    case 2:
      k ^= std::uint32_t(tail[1]) << 8;
      [[fallthrough]];
    case 1:
      k ^= tail[0];
      h ^= scramble(k);
  }
  h ^= std::uint32_t(length);
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  return h ^ (h >> 16);
}

std::string CryptomatteId::hex() const {
  char digits[9];
  std::snprintf(digits, sizeof digits, "%08x", unsigned(bits));
  return digits;
}

CryptomatteId cryptomatte_id(std::string_view name) {
  std::uint32_t bits = murmur_hash3_32(name);
  const std::uint32_t exponent = (bits >> 23) & 0xffu;
  if (exponent == 0 || exponent == 0xffu) bits ^= 1u << 23;
  return {bits};
}

std::string cryptomatte_key(std::string_view layer) {
  return cryptomatte_id(layer).hex().substr(0, 7);
}

std::string cryptomatte_manifest(std::span<const std::string> names) {
  std::string json = "{";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) json += ',';
    append_json_string(json, names[i]);
    json += ':';
    append_json_string(json, cryptomatte_id(names[i]).hex());
  }
  return json + "}";
}

std::vector<std::pair<std::string, std::string>> cryptomatte_metadata(
    std::string_view layer, std::span<const std::string> names) {
  const std::string prefix = "cryptomatte/" + cryptomatte_key(layer) + "/";
  return {{prefix + "name", std::string(layer)},
          {prefix + "hash", "MurmurHash3_32"},
          {prefix + "conversion", "uint32_to_float32"},
          {prefix + "manifest", cryptomatte_manifest(names)}};
}

CryptomatteRanks::CryptomatteRanks(int width, int height, int ranks)
    : width_(width), height_(height), ranks_(ranks) {
  if (width < 0 || height < 0) throw std::invalid_argument("Cryptomatte: negative image size");
  if (ranks < 2 || ranks % 2 != 0) {
    throw std::invalid_argument("Cryptomatte: the number of ranks must be even and at least 2");
  }
}

void CryptomatteRanks::add(CryptomatteId id, std::span<const float> coverage) {
  const std::size_t pixels = std::size_t(width_) * std::size_t(height_);
  if (coverage.size() != pixels) {
    throw std::invalid_argument("Cryptomatte: a coverage plane must have width x height values");
  }
  if (used_ < ranks_) {
    ++used_;
    ids_.emplace_back(pixels, 0.0f);
    coverages_.emplace_back(pixels, 0.0f);
  }
  const float value = id.value();
  for (std::size_t p = 0; p < pixels; ++p) {
    const float c = coverage[p];
    if (!(c > 0.0f)) continue;
    // The first rank with a smaller coverage (an empty rank has 0): ties stay in front.
    int rank = 0;
    while (rank < used_ && !(coverages_[rank][p] < c)) ++rank;
    if (rank == used_) continue;  // every rank holds a larger or equal coverage
    for (int r = used_ - 1; r > rank; --r) {
      ids_[r][p] = ids_[r - 1][p];
      coverages_[r][p] = coverages_[r - 1][p];
    }
    ids_[rank][p] = value;
    coverages_[rank][p] = c;
  }
}

std::vector<float> CryptomatteRanks::group(int group) const {
  if (group < 0 || group >= groups()) {
    throw std::invalid_argument("Cryptomatte: no such rank group");
  }
  const std::size_t pixels = std::size_t(width_) * std::size_t(height_);
  std::vector<float> rgba(4 * pixels, 0.0f);
  for (int half = 0; half < 2; ++half) {
    const int rank = 2 * group + half;
    if (rank >= used_) break;
    for (std::size_t p = 0; p < pixels; ++p) {
      rgba[4 * p + 2 * half] = ids_[rank][p];
      rgba[4 * p + 2 * half + 1] = coverages_[rank][p];
    }
  }
  return rgba;
}

}  // namespace morphox

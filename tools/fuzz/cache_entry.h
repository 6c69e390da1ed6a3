#pragma once
// For the cache fuzz targets: an entry's payload is trusted only under its checksum (FNV-1a,
// core/cache_file.h), which almost every mutation breaks. fix_checksum recomputes it, so that
// each input is decoded as it is and, when its checksum was wrong, again with the right one.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/cache_file.h"

namespace morphox::fuzz {

/// Writes the checksum of `entry`'s payload in its place when the entry's lengths are whole
/// (the layout of core/cache_file.h); true if that changed it.
inline bool fix_checksum(std::string& entry) {
  ByteReader r(entry);
  char magic[8];
  std::uint32_t version = 0, byte_order = 0;
  std::string_view key, payload;
  std::uint64_t checksum = 0;
  for (char& c : magic) {
    if (!r.get(c)) return false;
  }
  if (!r.get(version) || !r.get(byte_order) || !r.get_bytes(key)) return false;
  const std::size_t checksum_at = std::size_t(key.data() - entry.data()) + key.size();
  if (!r.get(checksum) || !r.get_bytes(payload) || !r.at_end()) return false;
  const std::uint64_t right = fnv1a(payload);
  if (right == checksum) return false;
  std::memcpy(entry.data() + checksum_at, &right, sizeof right);
  return true;
}

/// A cache target's input: `decode(entry)` as it is, then again with its checksum made right
/// when that changes it.
template <typename Decode>
void decode_as_is_and_fixed(const std::uint8_t* data, std::size_t size, Decode&& decode) {
  std::string entry(reinterpret_cast<const char*>(data), size);
  decode(entry);
  if (fix_checksum(entry)) decode(entry);
}

}  // namespace morphox::fuzz

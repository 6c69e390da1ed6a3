#pragma once
/// The form every on-disk cache entry shares (the coordinate cache, renderer/cache/, and the
/// traced-cage cache, renderer/trace/): one file per key, named by a hash of the key's inputs,
/// holding
///
///     magic (8 bytes) · format version (u32) · byte-order mark (u32) ·
///     key inputs (u64 length + bytes) · payload checksum (u64, FNV-1a) · payload (u64 length +
///     bytes)
///
/// in native layout. An entry is trusted only if magic, version, byte order, the key inputs
/// (compared in full, not just their hash) and the checksum all match; its reader then checks
/// the payload's own shape. Entries are written to a temp name beside their final one and
/// renamed into place (atomic_file.h), so concurrent writers never expose a partial file.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "morphox/report.h"

namespace morphox {

/// The offset basis of the caches' FNV-1a. Not FNV's published 14695981039346656037 (a digit
/// short, since the coordinate cache's first version): kept, as it names and checks every
/// coordinate cache entry written so far; the hash is as good with it.
inline constexpr std::uint64_t kFnv1aBasis = 1469598103934665603ull;

/// FNV-1a, 64 bits (prime 2^40 + 2^8 + 0xb3), over `bytes`, continuing from `hash` (the basis
/// for a fresh hash).
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = kFnv1aBasis);

/// `value` as 16 lower-case hex digits.
std::string hex16(std::uint64_t value);

/// Appends plain values to a byte string, native layout.
class ByteWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  template <typename T>
  void put_vector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(std::uint64_t(values.size()));
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  /// A u64 length, then the bytes.
  void put_string(std::string_view s) {
    put(std::uint64_t(s.size()));
    bytes_ += s;
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads what ByteWriter wrote; every read is bounds-checked, so a truncated entry fails
/// cleanly (false) instead of reading past its end.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : data_(bytes.data()), size_(bytes.size()) {}
  template <typename T>
  bool get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (size_ - offset_ < sizeof value) return false;
    std::memcpy(&value, data_ + offset_, sizeof value);
    offset_ += sizeof value;
    return true;
  }
  template <typename T>
  bool get_vector(std::vector<T>& values) {
    std::uint64_t count = 0;
    if (!get(count) || count > (size_ - offset_) / sizeof(T)) return false;
    values.resize(count);
    // An empty vector's data() may be null, which memcpy must not get even for 0 bytes
    // (UndefinedBehaviorSanitizer: the empty ψ of a mean value table).
    if (count > 0) std::memcpy(values.data(), data_ + offset_, count * sizeof(T));
    offset_ += count * sizeof(T);
    return true;
  }
  /// What put_string wrote, as a view into the buffer (no copy: payloads can be megabytes).
  bool get_bytes(std::string_view& out) {
    std::uint64_t count = 0;
    if (!get(count) || count > size_ - offset_) return false;
    out = std::string_view(data_ + offset_, count);
    offset_ += count;
    return true;
  }
  bool at_end() const { return offset_ == size_; }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

/// What tells one cache's entries from another's and from older layouts.
struct CacheEntryFormat {
  std::array<char, 8> magic{};
  std::uint32_t version = 0;  ///< bump when the layout or anything the key misses changes
};

/// The bytes of an entry (the layout above).
std::string cache_entry_bytes(const CacheEntryFormat& format, std::string_view key_inputs,
                              std::string_view payload);

/// Reads the entry at `file` into `file_bytes` and points `payload` into it. Returns hit when
/// magic, version, byte order, key inputs and checksum match; missing when there is no file;
/// mismatch for another version, byte order or key (a hash collision, a copied file); corrupt
/// for anything else (truncated, extended, not a regular file, unreadable, a bad checksum).
/// Never throws for a bad entry; the caller checks the payload's shape and rebuilds on any
/// outcome but hit.
CacheLookup read_cache_entry(const std::filesystem::path& file, const CacheEntryFormat& format,
                             std::string_view key_inputs, std::string& file_bytes,
                             std::string_view& payload);

/// read_cache_entry's two steps. read_cache_file reads the whole regular file at `file` into
/// `file_bytes`: missing when there is no file, corrupt when it cannot be read whole (not a
/// regular file, unreadable, changing size), else hit (the bytes are to be parsed).
CacheLookup read_cache_file(const std::filesystem::path& file, std::string& file_bytes);
/// parse_cache_entry checks an entry's bytes as read_cache_entry describes and points
/// `payload` into them (the caches' readers call it; the fuzz targets give it bytes).
CacheLookup parse_cache_entry(std::string_view file_bytes, const CacheEntryFormat& format,
                              std::string_view key_inputs, std::string_view& payload);

/// Writes `bytes` to `file` atomically, creating its folder: a temp name in the folder, then a
/// rename. Returns "" on success, else why not (nothing is left behind). May throw
/// std::bad_alloc; callers treat a cache as best effort.
std::string write_cache_entry(const std::filesystem::path& file, std::string_view bytes);

}  // namespace morphox

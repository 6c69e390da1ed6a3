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

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/cancel.h"
#include "morphox/report.h"

namespace morphox {

/// The offset basis of the caches' FNV-1a. Not FNV's published 14695981039346656037 (a digit
/// short, since the coordinate cache's first version): kept, as it names and checks every
/// coordinate cache entry written so far; the hash is as good with it.
inline constexpr std::uint64_t kFnv1aBasis = 1469598103934665603ull;

/// FNV-1a, 64 bits (prime 2^40 + 2^8 + 0xb3), over `bytes`, continuing from `hash` (the basis
/// for a fresh hash). `cancel` (core/cancel.h) is polled every few megabytes: set, it throws
/// Cancelled (an entry's payload can be gigabytes, a second or more of hashing).
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = kFnv1aBasis,
                    const std::atomic<bool>* cancel = nullptr);

/// `value` as 16 lower-case hex digits.
std::string hex16(std::uint64_t value);

/// Bytes copied, read, written or hashed between two polls of a cancellation flag
/// (core/cancel.h): tens of milliseconds at the slowest (hashing, about 1 GB/s).
inline constexpr std::size_t kCachePollBytes = std::size_t(16) << 20;

/// Appends plain values to a byte string, native layout. With `cancel`, vectors and strings are
/// appended kCachePollBytes at a time, polling it (a table can be gigabytes).
class ByteWriter {
 public:
  explicit ByteWriter(const std::atomic<bool>* cancel = nullptr) : cancel_(cancel) {}
  /// Room for `count` bytes in all, so that large entries are not copied as they grow.
  void reserve(std::size_t count) { bytes_.reserve(count); }
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  template <typename T>
  void put_vector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(std::uint64_t(values.size()));
    append({reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)});
  }
  /// A u64 length, then the bytes.
  void put_string(std::string_view s) {
    put(std::uint64_t(s.size()));
    append(s);
  }
  std::string& bytes() { return bytes_; }

 private:
  void append(std::string_view s) {
    for (std::size_t done = 0; done < s.size(); done += kCachePollBytes) {
      throw_if_cancelled(cancel_);
      bytes_.append(s.substr(done, kCachePollBytes));
    }
  }
  std::string bytes_;
  const std::atomic<bool>* cancel_ = nullptr;
};

/// Reads what ByteWriter wrote; every read is bounds-checked, so a truncated entry fails
/// cleanly (false) instead of reading past its end. With `cancel`, vectors are copied out
/// kCachePollBytes at a time, polling it.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes, const std::atomic<bool>* cancel = nullptr)
      : data_(bytes.data()), size_(bytes.size()), cancel_(cancel) {}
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
    values.clear();
    values.reserve(count);
    // Grown a piece at a time (an empty vector's data() may be null, which memcpy must not
    // get even for 0 bytes: UndefinedBehaviorSanitizer, the empty ψ of a mean value table).
    const std::size_t piece = std::max<std::size_t>(1, kCachePollBytes / sizeof(T));
    for (std::size_t done = 0; done < count; done += piece) {
      throw_if_cancelled(cancel_);
      const std::size_t n = std::min<std::size_t>(piece, count - done);
      values.resize(done + n);
      std::memcpy(values.data() + done, data_ + offset_ + done * sizeof(T), n * sizeof(T));
    }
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
  const std::atomic<bool>* cancel_ = nullptr;
};

/// What tells one cache's entries from another's and from older layouts.
struct CacheEntryFormat {
  std::array<char, 8> magic{};
  std::uint32_t version = 0;  ///< bump when the layout or anything the key misses changes
};

/// The bytes of an entry (the layout above). Throws Cancelled once `cancel` is set.
std::string cache_entry_bytes(const CacheEntryFormat& format, std::string_view key_inputs,
                              std::string_view payload, const std::atomic<bool>* cancel = nullptr);

/// Reads the entry at `file` into `file_bytes` and points `payload` into it. Returns hit when
/// magic, version, byte order, key inputs and checksum match; missing when there is no file;
/// mismatch for another version, byte order or key (a hash collision, a copied file); corrupt
/// for anything else (truncated, extended, not a regular file, unreadable, a bad checksum).
/// Never throws for a bad entry; the caller checks the payload's shape and rebuilds on any
/// outcome but hit. Throws Cancelled once `cancel` is set (read and checked a few megabytes
/// at a time).
CacheLookup read_cache_entry(const std::filesystem::path& file, const CacheEntryFormat& format,
                             std::string_view key_inputs, std::string& file_bytes,
                             std::string_view& payload, const std::atomic<bool>* cancel = nullptr);

/// read_cache_entry's two steps. read_cache_file reads the whole regular file at `file` into
/// `file_bytes`: missing when there is no file, corrupt when it cannot be read whole (not a
/// regular file, unreadable, changing size), else hit (the bytes are to be parsed).
CacheLookup read_cache_file(const std::filesystem::path& file, std::string& file_bytes,
                            const std::atomic<bool>* cancel = nullptr);
/// parse_cache_entry checks an entry's bytes as read_cache_entry describes and points
/// `payload` into them (the caches' readers call it; the fuzz targets give it bytes).
CacheLookup parse_cache_entry(std::string_view file_bytes, const CacheEntryFormat& format,
                              std::string_view key_inputs, std::string_view& payload,
                              const std::atomic<bool>* cancel = nullptr);

/// Writes `bytes` to `file` atomically, creating its folder: a temp name in the folder, then a
/// rename. Returns "" on success, else why not (nothing is left behind). May throw
/// std::bad_alloc; callers treat a cache as best effort. Written a few megabytes at a time;
/// once `cancel` is set the temp file is removed and Cancelled thrown, so an entry never
/// appears half-written under its name.
std::string write_cache_entry(const std::filesystem::path& file, std::string_view bytes,
                              const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox

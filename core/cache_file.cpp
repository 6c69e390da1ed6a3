#include "core/cache_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <system_error>

#include "core/atomic_file.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;

// Written natively; an entry from a machine with the other byte order fails this check.
constexpr std::uint32_t kByteOrderMark = 0x01020304;

constexpr std::size_t kPollBytes = kCachePollBytes;

// The whole regular file at `file`, or false (not there, not a regular file, unreadable, too
// large for memory, or changing size while read).
bool read_whole_file(const fs::path& file, const fs::file_status& status, std::string& bytes,
                     const std::atomic<bool>* cancel) {
  // A folder or device under the entry's name is no entry (a stream would open a folder and
  // report its size as 2^63 bytes).
  std::error_code ec;
  const std::uintmax_t size = fs::is_regular_file(status) ? fs::file_size(file, ec) : 0;
  std::ifstream in(file, std::ios::binary);
  if (ec || size == 0 || !in) return false;
  // Read into one buffer: entries can be gigabytes, and a stream copy would double the cost.
  // An entry too large for memory is as unusable as a corrupt one.
  try {
    bytes.clear();
    bytes.reserve(size);
  } catch (const std::exception&) {
    return false;
  }
  // Shorter or longer than when it was measured: another writer's rename is no concern (it
  // replaces the name, not this open file), a truncation or an append is. A piece at a time,
  // each grown (its pages touched) just before it is read, polling `cancel`.
  for (std::size_t done = 0; done < size; done += kPollBytes) {
    throw_if_cancelled(cancel);
    const std::size_t piece = std::min(kPollBytes, size - done);
    bytes.resize(done + piece);
    if (!in.read(bytes.data() + done, std::streamsize(piece))) return false;
  }
  return in.peek() == std::char_traits<char>::eof();
}

}  // namespace

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash, const std::atomic<bool>* cancel) {
  for (std::size_t start = 0; start < bytes.size(); start += kPollBytes) {
    throw_if_cancelled(cancel);
    for (unsigned char c : bytes.substr(start, kPollBytes)) {
      hash ^= c;
      hash *= 1099511628211ull;
    }
  }
  return hash;
}

std::string hex16(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

std::string cache_entry_bytes(const CacheEntryFormat& format, std::string_view key_inputs,
                              std::string_view payload, const std::atomic<bool>* cancel) {
  ByteWriter w(cancel);
  w.reserve(64 + key_inputs.size() + payload.size());
  for (char c : format.magic) w.put(c);
  w.put(format.version);
  w.put(kByteOrderMark);
  w.put_string(key_inputs);
  w.put(fnv1a(payload, kFnv1aBasis, cancel));
  w.put_string(payload);
  return std::move(w.bytes());
}

CacheLookup read_cache_entry(const fs::path& file, const CacheEntryFormat& format,
                             std::string_view key_inputs, std::string& file_bytes,
                             std::string_view& payload, const std::atomic<bool>* cancel) {
  const CacheLookup read = read_cache_file(file, file_bytes, cancel);
  if (read != CacheLookup::hit) return read;
  return parse_cache_entry(file_bytes, format, key_inputs, payload, cancel);
}

CacheLookup read_cache_file(const fs::path& file, std::string& file_bytes,
                            const std::atomic<bool>* cancel) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) return CacheLookup::missing;
  return read_whole_file(file, status, file_bytes, cancel) ? CacheLookup::hit
                                                           : CacheLookup::corrupt;
}

CacheLookup parse_cache_entry(std::string_view file_bytes, const CacheEntryFormat& format,
                              std::string_view key_inputs, std::string_view& payload,
                              const std::atomic<bool>* cancel) {
  ByteReader r(file_bytes);
  std::array<char, 8> magic{};
  std::uint32_t version = 0, byte_order = 0;
  for (char& c : magic) {
    if (!r.get(c)) return CacheLookup::corrupt;
  }
  if (magic != format.magic || !r.get(version) || !r.get(byte_order)) {
    return CacheLookup::corrupt;
  }
  if (version != format.version || byte_order != kByteOrderMark) return CacheLookup::mismatch;
  std::string_view key;
  if (!r.get_bytes(key)) return CacheLookup::corrupt;
  if (key != key_inputs) return CacheLookup::mismatch;
  std::uint64_t checksum = 0;
  std::string_view body;
  if (!r.get(checksum) || !r.get_bytes(body) || !r.at_end() ||
      fnv1a(body, kFnv1aBasis, cancel) != checksum) {
    return CacheLookup::corrupt;
  }
  payload = body;
  return CacheLookup::hit;
}

std::string write_cache_entry(const fs::path& file, std::string_view bytes,
                              const std::atomic<bool>* cancel) {
  std::error_code ec;
  const fs::path dir = file.parent_path();
  if (!dir.empty()) fs::create_directories(dir, ec);
  if (ec) return "cannot create '" + dir.string() + "': " + ec.message();
  const std::string temp = temp_path_beside(file.string());
  {
    errno = 0;
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    for (std::size_t done = 0; out && done < bytes.size(); done += kPollBytes) {
      if (is_cancelled(cancel)) {
        out.close();
        remove_quietly(temp);
        throw Cancelled();
      }
      out.write(bytes.data() + done,
                std::streamsize(std::min<std::size_t>(kPollBytes, bytes.size() - done)));
    }
    out.close();
    if (!out) {
      // errno from the failing open, write or close (ENOSPC, EFBIG, EACCES, EROFS, …).
      const std::string reason = errno ? std::strerror(errno) : "write failed";
      remove_quietly(temp);
      return "cannot write '" + temp + "': " + reason;
    }
  }
  if (const std::string problem = rename_into_place(temp, file.string()); !problem.empty()) {
    return "cannot rename into '" + file.string() + "': " + problem;
  }
  return "";
}

}  // namespace morphox

#pragma once
/// The traced-cage cache (docs/tracing.md, "The traced-cage cache"): trace_cage's result stored
/// on disk, so that every command loading a `cage: {trace: …}` scene does not trace it again.
///
/// The key is everything the trace reads: the decoded image's alpha plane (its size and a
/// 128-bit hash of its values) and every TraceOptions field, plus the trace algorithm's version
/// (kTraceAlgorithmVersion), CGAL's and the program's. One file per key, `trace-<16 hex>.mxt`,
/// in the coordinate cache's entry form (core/cache_file.h): written atomically, trusted only
/// if header, version, full key inputs and checksum match and the cage is a simple polygon
/// with the vertex count asked for; anything else is traced again and replaced. A cache
/// folder that cannot be written only costs the trace. After each store the folder's trace
/// entries are kept within max_entries and max_bytes, the least recently used (by mtime, which
/// a hit refreshes) removed first; other files in the folder are never touched.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "morphox/image.h"
#include "morphox/report.h"
#include "morphox/trace.h"

namespace morphox {

/// The bound on a cache folder's trace entries, whichever binds first.
inline constexpr std::size_t kTraceCacheMaxEntries = 1000;
inline constexpr std::uintmax_t kTraceCacheMaxBytes = std::uintmax_t(64) << 20;  // 64 MiB

/// Where traced cages are cached, and how many may stay.
struct TraceCache {
  std::filesystem::path dir;  ///< empty = no cache; created on the first store
  std::size_t max_entries = kTraceCacheMaxEntries;
  std::uintmax_t max_bytes = kTraceCacheMaxBytes;
};

/// What one cached trace did.
struct TraceCacheOutcome {
  CacheLookup lookup = CacheLookup::missing;
  bool stored = false;      ///< a new entry was written
  std::string store_error;  ///< why not, when a store failed (a cache is best effort)
};

/// `$XDG_CACHE_HOME/morphox` when XDG_CACHE_HOME is set and absolute, else
/// `$HOME/.cache/morphox` when HOME is set, else empty (no cache).
std::filesystem::path default_trace_cache_dir();

/// `requested` when given (an empty path: no cache), else default_trace_cache_dir().
std::filesystem::path trace_cache_dir(const std::optional<std::filesystem::path>& requested);

/// The entry's file name for this image and these options: `trace-<16 hex digits>.mxt`.
std::string trace_cache_file_name(const Image& image, const TraceOptions& options);
/// The same for the image's alpha plane (the same name: the key is the alpha).
std::string trace_cache_file_name(const AlphaPlane& alpha, const TraceOptions& options);

/// What trace_cage_cached makes of an entry file's bytes for this alpha plane and these
/// options: hit (the cage in `out`), mismatch or corrupt (`out` left alone). It reads the file
/// and does the same; the fuzz target tools/fuzz/fuzz_trace_cache.cpp gives it bytes.
CacheLookup read_trace_cache_entry(std::string_view file_bytes, const AlphaPlane& alpha,
                                   const TraceOptions& options, TracedCage& out);

/// trace_cage(image, options), from `cache` when it holds a valid entry, else traced and
/// stored there. Bit for bit the same result either way. Throws what trace_cage throws (a
/// failed trace is not cached); never for the cache itself. `outcome`, when given, says what
/// happened (untouched when cache.dir is empty).
TracedCage trace_cage_cached(const Image& image, const TraceOptions& options,
                             const TraceCache& cache, TraceCacheOutcome* outcome = nullptr);
/// The same from the image's alpha plane (read_source_alpha), the same entry.
TracedCage trace_cage_cached(const AlphaPlane& alpha, const TraceOptions& options,
                             const TraceCache& cache, TraceCacheOutcome* outcome = nullptr);

}  // namespace morphox

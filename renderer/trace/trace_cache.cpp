#include "renderer/trace/trace_cache.h"

#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "core/cache_file.h"
#include "core/cancel.h"
#include "core/polygon.h"
#include "renderer/trace/trace_cage.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;

// Bump when the entry's layout changes (what the trace computes is kTraceAlgorithmVersion's).
constexpr std::uint32_t kFormatVersion = 1;
constexpr CacheEntryFormat kFormat{{'M', 'O', 'R', 'P', 'H', 'O', 'X', 'T'}, kFormatVersion};
constexpr std::string_view kPrefix = "trace-", kExtension = ".mxt";

// FNV-1a with 128 bits over the alpha plane's values: entries cannot hold the plane itself
// (a megabyte per 512² image), so this stands for it in the key, and 128 bits make two
// planes sharing a hash no practical concern. Multiplying by the prime 2^88 + 0x13b is a
// shift and a small product.
__extension__ using Hash128 = unsigned __int128;

// The alpha plane the key is made of, whichever form it came in: an Image's fourth floats or
// an AlphaPlane's.
struct AlphaView {
  const float* values = nullptr;
  std::size_t stride = 1;
  int width = 0;
  int height = 0;

  explicit AlphaView(const Image& image)
      : values(image.pixels().empty() ? nullptr : image.pixels().data() + 3),
        stride(4),
        width(image.width()),
        height(image.height()) {}
  explicit AlphaView(const AlphaPlane& plane)
      : values(plane.alpha.data()), width(plane.width), height(plane.height) {}
  std::size_t size() const { return values ? std::size_t(width) * std::size_t(height) : 0; }
};

// Polls `cancel` every million values (an 8192² plane takes a good part of a second).
Hash128 alpha_hash(const AlphaView& alpha, const std::atomic<bool>* cancel) {
  Hash128 hash = (Hash128(0x6c62272e07bb0142ull) << 64) | 0x62b821756295c58dull;
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    if (i % (std::size_t(1) << 20) == 0) throw_if_cancelled(cancel);
    unsigned char bytes[sizeof(float)];
    std::memcpy(bytes, alpha.values + i * alpha.stride, sizeof bytes);
    for (unsigned char c : bytes) {
      hash ^= c;
      hash = (hash << 88) + hash * 0x13b;
    }
  }
  return hash;
}

// Everything trace_cage's result depends on, in a canonical byte form.
std::string key_inputs(const AlphaView& image, const TraceOptions& options) {
  ByteWriter w;
  w.put_string("morphox " MORPHOX_VERSION);
  w.put(kFormatVersion);
  w.put(kTraceAlgorithmVersion);
  // The simplification is CGAL's.
  w.put(std::uint64_t(CGAL_VERSION_NR));
  w.put(std::int32_t(image.width));
  w.put(std::int32_t(image.height));
  const Hash128 hash = alpha_hash(image, options.cancel);
  w.put(std::uint64_t(hash >> 64));
  w.put(std::uint64_t(hash));
  w.put(options.alpha);
  w.put(options.margin);
  w.put(options.tolerance);
  w.put(std::uint8_t(options.vertices.has_value()));
  w.put(std::int32_t(options.vertices.value_or(0)));
  w.put(std::uint8_t(options.largest));
  return std::move(w.bytes());
}

std::string name_for(std::string_view key) {
  return std::string(kPrefix) + hex16(fnv1a(key)) + std::string(kExtension);
}

std::string payload(const TracedCage& cage) {
  ByteWriter w;
  w.put_vector(cage.vertices);  // raw doubles: a hit is bit for bit the trace
  w.put(cage.tolerance);
  w.put(cage.shortest_edge);
  w.put(cage.min_edge);
  w.put(cage.lattice);
  w.put(std::int32_t(cage.shapes));
  w.put(std::int32_t(cage.bridges));
  w.put(std::int32_t(cage.visible_pixels));
  return std::move(w.bytes());
}

// The entry's cage, if it is one the trace could have given for this key: never trusted on its
// checksum alone (a faulty writer, or an entry altered with its checksum recomputed).
bool read_payload(std::string_view bytes, const AlphaView& image, const TraceOptions& options,
                  TracedCage& out) {
  ByteReader r(bytes);
  TracedCage cage;
  std::int32_t shapes = 0, bridges = 0, visible = 0;
  if (!r.get_vector(cage.vertices) || !r.get(cage.tolerance) || !r.get(cage.shortest_edge) ||
      !r.get(cage.min_edge) || !r.get(cage.lattice) || !r.get(shapes) || !r.get(bridges) ||
      !r.get(visible) || !r.at_end()) {
    return false;
  }
  cage.shapes = shapes;
  cage.bridges = bridges;
  cage.visible_pixels = visible;
  for (const Vec2& v : cage.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) return false;
  }
  for (double v : {cage.tolerance, cage.shortest_edge, cage.min_edge, cage.lattice}) {
    if (!std::isfinite(v) || v < 0) return false;
  }
  const long long pixels = (long long)image.width * image.height;
  if (shapes < 1 || bridges < 0 || visible < 1 || visible > pixels) return false;
  if (options.vertices && cage.vertices.size() != std::size_t(*options.vertices)) return false;
  if (!is_simple_polygon(cage.vertices)) return false;
  out = std::move(cage);
  return true;
}

// parse_cache_entry, then read_payload: what an entry's bytes give for this key.
CacheLookup decode_entry(std::string_view file_bytes, std::string_view key, const AlphaView& image,
                         const TraceOptions& options, TracedCage& out) {
  std::string_view body;
  const CacheLookup lookup = parse_cache_entry(file_bytes, kFormat, key, body);
  if (lookup != CacheLookup::hit) return lookup;
  return read_payload(body, image, options, out) ? CacheLookup::hit : CacheLookup::corrupt;
}

// `trace-<16 hex>.mxt` exactly: not a temp file (`trace-….tmp-HOST-PID-….mxt`), nor anything
// else someone keeps in the folder.
bool is_entry_name(const std::string& name) {
  if (name.size() != kPrefix.size() + 16 + kExtension.size() || !name.starts_with(kPrefix) ||
      !name.ends_with(kExtension)) {
    return false;
  }
  return name.substr(kPrefix.size(), 16).find_first_not_of("0123456789abcdef") == std::string::npos;
}

// Keeps `cache.dir`'s trace entries within its bounds, least recently used removed first.
// Temp files (other names) and other caches' entries are not counted or touched; a file that
// cannot be listed or removed is skipped.
void bound_entries(const TraceCache& cache) {
  struct Entry {
    fs::file_time_type used;
    std::string name;
    std::uintmax_t bytes;
  };
  std::vector<Entry> entries;
  std::error_code ec;
  for (fs::directory_iterator it(cache.dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code entry_ec;
    if (!is_entry_name(name) || !it->is_regular_file(entry_ec)) continue;
    const std::uintmax_t bytes = it->file_size(entry_ec);
    const fs::file_time_type used = it->last_write_time(entry_ec);
    if (!entry_ec) entries.push_back({used, name, bytes});
  }
  std::uintmax_t total = 0;
  for (const Entry& e : entries) total += e.bytes;
  if (entries.size() <= cache.max_entries && total <= cache.max_bytes) return;
  // Oldest first; the name breaks ties, so that equal times evict in a fixed order.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.used, a.name) < std::tie(b.used, b.name);
  });
  std::size_t count = entries.size();
  for (const Entry& e : entries) {
    if (count <= cache.max_entries && total <= cache.max_bytes) break;
    std::error_code remove_ec;
    fs::remove(cache.dir / e.name, remove_ec);
    --count;
    total -= e.bytes;
  }
}

}  // namespace

fs::path default_trace_cache_dir() {
  // The XDG base directory specification: a relative XDG_CACHE_HOME is invalid and ignored.
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && fs::path(xdg).is_absolute()) {
    return fs::path(xdg) / "morphox";
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return fs::path(home) / ".cache" / "morphox";
  }
  return {};
}

fs::path trace_cache_dir(const std::optional<fs::path>& requested) {
  return requested ? *requested : default_trace_cache_dir();
}

namespace {

template <typename Alpha>
TracedCage cached_trace(const Alpha& image, const TraceOptions& options, const TraceCache& cache,
                        TraceCacheOutcome* outcome) {
  if (cache.dir.empty()) return trace_cage(image, options);
  TraceCacheOutcome ignored;
  TraceCacheOutcome& result = outcome ? *outcome : ignored;
  result = {};
  std::string key;
  fs::path file;
  try {
    key = key_inputs(AlphaView(image), options);
    file = cache.dir / name_for(key);
    std::string bytes;
    result.lookup = read_cache_file(file, bytes);
    TracedCage cached;
    if (result.lookup == CacheLookup::hit) {
      result.lookup = decode_entry(bytes, key, AlphaView(image), options, cached);
      if (result.lookup == CacheLookup::hit) {
        // A hit is a use: the entry moves to the back of the eviction order. A folder this
        // process may read but not write keeps its order.
        std::error_code ec;
        fs::last_write_time(file, fs::file_time_type::clock::now(), ec);
        return cached;
      }
    }
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {  // no memory for the key or the entry: just trace
    result.store_error = std::string("cannot use the cache: ") + e.what();
    return trace_cage(image, options);
  }
  TracedCage traced = trace_cage(image, options);
  try {
    result.store_error =
        write_cache_entry(file, cache_entry_bytes(kFormat, key, payload(traced)), options.cancel);
    result.stored = result.store_error.empty();
    if (result.stored) bound_entries(cache);
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    result.store_error = "cannot store an entry in '" + cache.dir.string() + "': " + e.what();
  }
  return traced;
}

}  // namespace

std::string trace_cache_file_name(const Image& image, const TraceOptions& options) {
  return name_for(key_inputs(AlphaView(image), options));
}

std::string trace_cache_file_name(const AlphaPlane& alpha, const TraceOptions& options) {
  return name_for(key_inputs(AlphaView(alpha), options));
}

CacheLookup read_trace_cache_entry(std::string_view file_bytes, const AlphaPlane& alpha,
                                   const TraceOptions& options, TracedCage& out) {
  const AlphaView image(alpha);
  return decode_entry(file_bytes, key_inputs(image, options), image, options, out);
}

TracedCage trace_cage_cached(const Image& image, const TraceOptions& options,
                             const TraceCache& cache, TraceCacheOutcome* outcome) {
  return cached_trace(image, options, cache, outcome);
}

TracedCage trace_cage_cached(const AlphaPlane& alpha, const TraceOptions& options,
                             const TraceCache& cache, TraceCacheOutcome* outcome) {
  return cached_trace(alpha, options, cache, outcome);
}

}  // namespace morphox

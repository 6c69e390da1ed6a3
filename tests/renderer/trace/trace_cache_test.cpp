#include "renderer/trace/trace_cache.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/cache_file.h"
#include "renderer/trace/trace_cage.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

Image blob_image() {
  return testing::alpha_image(72, 64, testing::blob(36, 32, 18));
}

TraceOptions sixteen() {
  TraceOptions options;
  options.vertices = 16;
  return options;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// The names in `dir`, sorted.
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// Bit for bit: equal doubles may still differ in their bits (−0 and +0).
void expect_identical(const TracedCage& a, const TracedCage& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vec2)), 0);
  for (auto [x, y] : {std::pair{a.tolerance, b.tolerance},
                      {a.shortest_edge, b.shortest_edge},
                      {a.min_edge, b.min_edge},
                      {a.lattice, b.lattice}}) {
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0);
  }
  EXPECT_EQ(a.shapes, b.shapes);
  EXPECT_EQ(a.bridges, b.bridges);
  EXPECT_EQ(a.visible_pixels, b.visible_pixels);
}

// An entry's parts (core/cache_file.h), to alter its payload and reseal it.
struct EntryParts {
  std::string head;  // magic, version, byte order
  std::string key;
  std::string payload;
};

EntryParts split_entry(const std::string& bytes) {
  ByteReader r(bytes);
  EntryParts parts;
  parts.head = bytes.substr(0, 16);
  std::array<char, 16> head;
  for (char& c : head) EXPECT_TRUE(r.get(c));
  std::string_view key, payload;
  std::uint64_t checksum = 0;
  EXPECT_TRUE(r.get_bytes(key) && r.get(checksum) && r.get_bytes(payload) && r.at_end());
  parts.key = key;
  parts.payload = payload;
  return parts;
}

std::string join_entry(const EntryParts& parts) {
  ByteWriter w;
  w.bytes() = parts.head;
  w.put_string(parts.key);
  w.put(fnv1a(parts.payload));
  w.put_string(parts.payload);
  return std::move(w.bytes());
}

TEST(TraceCache, AMissTracesAndStoresAndAHitIsTheSameCage) {
  TempDir dir;
  const TraceCache cache{dir.path() / "cache"};
  const Image image = blob_image();
  const TracedCage direct = trace_cage(image, sixteen());

  TraceCacheOutcome first;
  const TracedCage traced = trace_cage_cached(image, sixteen(), cache, &first);
  EXPECT_EQ(first.lookup, CacheLookup::missing);
  EXPECT_TRUE(first.stored) << first.store_error;
  expect_identical(traced, direct);
  const std::string name = trace_cache_file_name(image, sixteen());
  EXPECT_EQ(names_in(cache.dir), std::vector<std::string>{name});  // no temp file left
  EXPECT_EQ(name.substr(0, 6), "trace-");

  TraceCacheOutcome second;
  const TracedCage cached = trace_cage_cached(image, sixteen(), cache, &second);
  EXPECT_EQ(second.lookup, CacheLookup::hit);
  EXPECT_FALSE(second.stored);
  expect_identical(cached, direct);

  // Figures no float holds (a tolerance of 2.2 px, a minimum edge of 1.1 px) come back exactly.
  TraceOptions loose;
  loose.tolerance = 2.2;
  const TracedCage loose_direct = trace_cage(image, loose);
  ASSERT_NE(double(float(loose_direct.min_edge)), loose_direct.min_edge);
  trace_cage_cached(image, loose, cache);
  const TracedCage loose_cached = trace_cage_cached(image, loose, cache, &second);
  EXPECT_EQ(second.lookup, CacheLookup::hit);
  expect_identical(loose_cached, loose_direct);
}

// An image and its alpha plane (what load_scene reads) share one entry.
TEST(TraceCache, AnAlphaPlaneSharesItsImagesEntry) {
  TempDir dir;
  const TraceCache cache{dir.path() / "cache"};
  const Image image = blob_image();
  AlphaPlane alpha{image.width(), image.height(), {}};
  for (std::size_t i = 3; i < image.pixels().size(); i += 4)
    alpha.alpha.push_back(image.pixels()[i]);
  EXPECT_EQ(trace_cache_file_name(alpha, sixteen()), trace_cache_file_name(image, sixteen()));
  trace_cage_cached(image, sixteen(), cache);
  TraceCacheOutcome outcome;
  const TracedCage cached = trace_cage_cached(alpha, sixteen(), cache, &outcome);
  EXPECT_EQ(outcome.lookup, CacheLookup::hit);
  expect_identical(cached, trace_cage(image, sixteen()));
  alpha.alpha[100] = 0.5f;
  EXPECT_NE(trace_cache_file_name(alpha, sixteen()), trace_cache_file_name(image, sixteen()));
}

TEST(TraceCache, AHitReturnsTheEntrysCage) {
  // An entry resealed with other (still valid) figures is what a hit gives: the cage comes from
  // the file, not from tracing again.
  TempDir dir;
  const TraceCache cache{dir.path() / "cache"};
  const Image image = blob_image();
  trace_cage_cached(image, sixteen(), cache);
  const fs::path file = cache.dir / trace_cache_file_name(image, sixteen());
  EntryParts parts = split_entry(read_bytes(file));
  const double tolerance = 123.25;
  const std::size_t at = parts.payload.size() - 3 * sizeof(std::int32_t) - 4 * sizeof(double);
  std::memcpy(parts.payload.data() + at, &tolerance, sizeof tolerance);
  // Vertex 0 moved by one unit in the last place: doubles come back exactly, not rounded.
  Vec2 first;
  std::memcpy(&first, parts.payload.data() + 8, sizeof first);
  first.x = std::nextafter(first.x, 1e9);
  std::memcpy(parts.payload.data() + 8, &first, sizeof first);
  write_bytes(file, join_entry(parts));
  TraceCacheOutcome outcome;
  const TracedCage cached = trace_cage_cached(image, sixteen(), cache, &outcome);
  EXPECT_EQ(outcome.lookup, CacheLookup::hit);
  EXPECT_EQ(cached.tolerance, 123.25);
  EXPECT_EQ(std::memcmp(&cached.vertices[0], &first, sizeof first), 0);
}

TEST(TraceCache, AChangedImageMisses) {
  TempDir dir;
  const TraceCache cache{dir.path() / "cache"};
  const Image image = blob_image();
  trace_cage_cached(image, sixteen(), cache);

  // One pixel's alpha, far from the shape: the same cage would do, but the key is the alpha.
  Image speck = image;
  speck.at(70, 2)[3] = 0.001f;
  EXPECT_NE(trace_cache_file_name(speck, sixteen()), trace_cache_file_name(image, sixteen()));
  TraceCacheOutcome outcome;
  trace_cage_cached(speck, sixteen(), cache, &outcome);
  EXPECT_EQ(outcome.lookup, CacheLookup::missing);

  // A moved shape traces to another cage, which is what a miss gives.
  const Image moved = testing::alpha_image(72, 64, testing::blob(30, 30, 18));
  const TracedCage traced = trace_cage_cached(moved, sixteen(), cache, &outcome);
  EXPECT_EQ(outcome.lookup, CacheLookup::missing);
  expect_identical(traced, trace_cage(moved, sixteen()));

  // The same alpha values in another shape are another image: 18 × 8 and 8 × 18 opaque pixels.
  const auto opaque = [](double, double) { return 1.0; };
  const Image wide = testing::alpha_image(18, 8, opaque),
              tall = testing::alpha_image(8, 18, opaque);
  trace_cage_cached(wide, {}, cache);
  trace_cage_cached(tall, {}, cache, &outcome);
  EXPECT_EQ(outcome.lookup, CacheLookup::missing);

  // Colour alone is not read by the trace: the same alpha is the same entry.
  Image recoloured = image;
  recoloured.at(36, 32)[0] = 0.0f;
  trace_cage_cached(recoloured, sixteen(), cache, &outcome);
  EXPECT_EQ(outcome.lookup, CacheLookup::hit);
}

TEST(TraceCache, EveryChangedOptionMisses) {
  TempDir dir;
  const TraceCache cache{dir.path() / "cache"};
  const Image image = blob_image();
  TraceOptions base;
  base.tolerance = 1.5;
  trace_cage_cached(image, base, cache);
  std::vector<TraceOptions> changed(7, base);
  changed[0].alpha = 0.25;
  changed[1].margin = 3.0;
  changed[2].tolerance = 1.25;
  changed[3].vertices = 12;
  changed[4].largest = true;
  changed[5].alpha = std::nextafter(base.alpha, 1.0);  // compared exactly, not rounded
  changed[6].vertices = 14;                            // another count than changed[3]
  std::set<std::string> names{trace_cache_file_name(image, base)};
  for (std::size_t i = 0; i < changed.size(); ++i) {
    SCOPED_TRACE(i);
    TraceCacheOutcome outcome;
    const TracedCage traced = trace_cage_cached(image, changed[i], cache, &outcome);
    EXPECT_EQ(outcome.lookup, CacheLookup::missing);
    expect_identical(traced, trace_cage(image, changed[i]));
    EXPECT_TRUE(names.insert(trace_cache_file_name(image, changed[i])).second);
  }
}

TEST(TraceCache, ABadEntryIsIgnoredAndReplaced) {
  TempDir dir;
  const TraceCache cache{dir.path() / "cache"};
  const Image image = blob_image();
  const TracedCage direct = trace_cage(image, sixteen());
  trace_cage_cached(image, sixteen(), cache);
  const fs::path file = cache.dir / trace_cache_file_name(image, sixteen());
  const std::string good = read_bytes(file);

  EntryParts parts = split_entry(good);
  // Vertices 1 and 2 on top of vertex 0, resealed: the checksum holds, the cage is no polygon.
  EntryParts degenerate = parts;
  std::memcpy(degenerate.payload.data() + 8 + sizeof(Vec2), degenerate.payload.data() + 8,
              sizeof(Vec2));
  std::memcpy(degenerate.payload.data() + 8 + 2 * sizeof(Vec2), degenerate.payload.data() + 8,
              sizeof(Vec2));
  // A cage with another vertex count than asked for (the last vertex dropped), resealed.
  EntryParts fewer = parts;
  std::uint64_t count = 15;
  fewer.payload.erase(8 + 15 * sizeof(Vec2), sizeof(Vec2));
  std::memcpy(fewer.payload.data(), &count, sizeof count);
  EntryParts other_version = parts;
  other_version.head[8] ^= 0x40;

  std::string flipped = good;
  flipped[flipped.size() - 20] ^= 0x01;  // in the payload, checksum not updated
  struct Case {
    const char* what;
    std::string bytes;
    CacheLookup lookup;
  };
  const std::vector<Case> cases = {
      {"truncated", good.substr(0, good.size() - 5), CacheLookup::corrupt},
      {"extended", good + "x", CacheLookup::corrupt},
      {"empty", "", CacheLookup::corrupt},
      {"a flipped payload bit", flipped, CacheLookup::corrupt},
      {"foreign bytes", std::string(200, 'z'), CacheLookup::corrupt},
      {"a coordinate cache entry's magic", "MORPHOXC" + good.substr(8), CacheLookup::corrupt},
      {"another format version", join_entry(other_version), CacheLookup::mismatch},
      {"a degenerate cage", join_entry(degenerate), CacheLookup::corrupt},
      {"too few vertices", join_entry(fewer), CacheLookup::corrupt},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    write_bytes(file, c.bytes);
    TraceCacheOutcome outcome;
    expect_identical(trace_cage_cached(image, sixteen(), cache, &outcome), direct);
    EXPECT_EQ(outcome.lookup, c.lookup);
    EXPECT_TRUE(outcome.stored) << outcome.store_error;
    EXPECT_EQ(read_bytes(file), good);  // replaced by the traced entry
  }
  // A folder under the entry's name is no entry either (and cannot be replaced).
  fs::remove(file);
  fs::create_directories(file);
  TraceCacheOutcome outcome;
  expect_identical(trace_cage_cached(image, sixteen(), cache, &outcome), direct);
  EXPECT_EQ(outcome.lookup, CacheLookup::corrupt);
  EXPECT_FALSE(outcome.stored);
}

TEST(TraceCache, AFolderThatCannotBeWrittenOnlyCostsTheTrace) {
  TempDir dir;
  const Image image = blob_image();
  const TracedCage direct = trace_cage(image, sixteen());
  write_bytes(dir.path() / "file", "not a folder\n");
  for (const fs::path& folder : {dir.path() / "file" / "cache", dir.path() / "file"}) {
    SCOPED_TRACE(folder);
    TraceCacheOutcome outcome;
    expect_identical(trace_cage_cached(image, sixteen(), TraceCache{folder}, &outcome), direct);
    EXPECT_EQ(outcome.lookup, CacheLookup::missing);
    EXPECT_FALSE(outcome.stored);
    EXPECT_FALSE(outcome.store_error.empty());
  }
  EXPECT_EQ(read_bytes(dir.path() / "file"), "not a folder\n");
  // A folder this user may only read (root may write anywhere, so not for root).
  if (::geteuid() != 0) {
    const fs::path readonly = dir.path() / "readonly";
    fs::create_directories(readonly);
    fs::permissions(readonly, fs::perms::owner_read | fs::perms::owner_exec);
    TraceCacheOutcome outcome;
    expect_identical(trace_cage_cached(image, sixteen(), TraceCache{readonly}, &outcome), direct);
    EXPECT_FALSE(outcome.stored);
    EXPECT_FALSE(outcome.store_error.empty());
    fs::permissions(readonly, fs::perms::owner_all);
    EXPECT_TRUE(names_in(readonly).empty());
  }
}

TEST(TraceCache, AnEmptyFolderIsNoCache) {
  const Image image = blob_image();
  TraceCacheOutcome outcome;
  outcome.store_error = "untouched";
  expect_identical(trace_cage_cached(image, sixteen(), TraceCache{}, &outcome),
                   trace_cage(image, sixteen()));
  EXPECT_EQ(outcome.store_error, "untouched");
}

// Sets `file`'s modification time to `seconds` before now.
void age(const fs::path& file, int seconds) {
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::seconds(seconds));
}

TEST(TraceCache, EvictionKeepsTheBoundLeastRecentlyUsedFirst) {
  TempDir dir;
  TraceCache cache{dir.path() / "cache", 3};
  const Image image = blob_image();
  std::vector<TraceOptions> options(6);
  std::vector<fs::path> files;
  for (std::size_t i = 0; i < options.size(); ++i) {
    options[i].margin = 1.0 + double(i);
    files.push_back(cache.dir / trace_cache_file_name(image, options[i]));
  }
  // Files beside the entries that are none: never counted or removed.
  fs::create_directories(cache.dir);
  const std::vector<std::string> others = {
      "coords-0123456789abcdef.mxc", "trace-0123456789abcdef.tmp-host~1-2-0123456789abcdef.mxt",
      "trace-notes.mxt", "README"};
  for (const std::string& name : others) write_bytes(cache.dir / name, "other");

  for (int i = 0; i < 3; ++i) {
    trace_cage_cached(image, options[i], cache);
    age(files[i], 300 - 100 * i);  // 0 oldest
  }
  // A hit on entry 0 makes it the most recently used.
  TraceCacheOutcome outcome;
  trace_cage_cached(image, options[0], cache, &outcome);
  ASSERT_EQ(outcome.lookup, CacheLookup::hit);
  trace_cage_cached(image, options[3], cache);  // over the bound: entry 1 goes
  EXPECT_TRUE(fs::exists(files[0]));
  EXPECT_FALSE(fs::exists(files[1]));
  EXPECT_TRUE(fs::exists(files[2]));
  EXPECT_TRUE(fs::exists(files[3]));
  for (const std::string& name : others) EXPECT_TRUE(fs::exists(cache.dir / name)) << name;

  // A byte bound of the newest two entries' sizes keeps those two (entry 4's size from a
  // scratch folder: the same key gives the same bytes).
  age(files[0], 50);
  age(files[2], 100);
  age(files[3], 25);
  const TraceCache scratch{dir.path() / "scratch"};
  trace_cage_cached(image, options[4], scratch);
  cache.max_entries = 100;
  cache.max_bytes = fs::file_size(files[3]) +
                    fs::file_size(scratch.dir / trace_cache_file_name(image, options[4]));
  trace_cage_cached(image, options[4], cache);
  std::uintmax_t bytes = 0;
  std::size_t entries = 0;
  for (const fs::path& f : files) {
    if (fs::exists(f)) bytes += fs::file_size(f), ++entries;
  }
  EXPECT_LE(bytes, cache.max_bytes);
  EXPECT_EQ(entries, 2u);
  EXPECT_TRUE(fs::exists(files[4]));  // the new one
  EXPECT_TRUE(fs::exists(files[3]));  // the most recent before it
  for (const std::string& name : others) EXPECT_TRUE(fs::exists(cache.dir / name)) << name;
}

// Sets an environment variable for one scope; restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~ScopedEnv() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(TraceCache, TheDefaultFolderFollowsXdgThenHome) {
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/var/tmp/xdg");
    ScopedEnv home("HOME", "/home/someone");
    EXPECT_EQ(default_trace_cache_dir(), fs::path("/var/tmp/xdg/morphox"));
    EXPECT_EQ(trace_cache_dir(std::nullopt), fs::path("/var/tmp/xdg/morphox"));
    EXPECT_EQ(trace_cache_dir(fs::path("mine")), fs::path("mine"));
    EXPECT_EQ(trace_cache_dir(fs::path()), fs::path());
  }
  {
    // A relative XDG_CACHE_HOME is invalid (XDG base directory specification), as is an empty one.
    ScopedEnv home("HOME", "/home/someone");
    for (const char* value : {"relative/cache", "", static_cast<const char*>(nullptr)}) {
      ScopedEnv xdg("XDG_CACHE_HOME", value);
      EXPECT_EQ(default_trace_cache_dir(), fs::path("/home/someone/.cache/morphox"));
    }
  }
  ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
  ScopedEnv home("HOME", nullptr);
  EXPECT_EQ(default_trace_cache_dir(), fs::path());
}

}  // namespace
}  // namespace morphox

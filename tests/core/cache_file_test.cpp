#include "core/cache_file.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;

constexpr CacheEntryFormat kTest{{'T', 'E', 'S', 'T', 'E', 'N', 'T', 'R'}, 3};

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CacheFile, ValuesRoundTripAndReadsStopAtTheEnd) {
  ByteWriter w;
  w.put(std::int32_t(-7));
  w.put_vector(std::vector<double>{1.5, -0.0});
  w.put_string("key");
  ByteReader r(w.bytes());
  std::int32_t i = 0;
  std::vector<double> v;
  std::string_view s;
  ASSERT_TRUE(r.get(i) && r.get_vector(v) && r.get_bytes(s));
  EXPECT_EQ(i, -7);
  EXPECT_EQ(v, (std::vector<double>{1.5, -0.0}));
  EXPECT_TRUE(std::signbit(v[1]));
  EXPECT_EQ(s, "key");
  EXPECT_TRUE(r.at_end());
  EXPECT_FALSE(r.get(i));
  // A length beyond the bytes left is refused, not read.
  ByteWriter lying;
  lying.put(std::uint64_t(1000));
  ByteReader short_reader(lying.bytes());
  EXPECT_FALSE(short_reader.get_vector(v));
  ByteReader short_bytes(lying.bytes());
  EXPECT_FALSE(short_bytes.get_bytes(s));
}

TEST(CacheFile, FnvAndHexAreTheKnownValues) {
  EXPECT_EQ(fnv1a(""), kFnv1aBasis);
  // With FNV's published basis, the published test vector: the prime and the steps are FNV-1a's.
  EXPECT_EQ(fnv1a("a", 14695981039346656037ull), 0xaf63dc4c8601ec8cull);
  // The caches' own basis: entry names written so far stay valid (coordinate cache).
  EXPECT_EQ(fnv1a("a"), 0x44bd8ad473cd9906ull);
  EXPECT_EQ(fnv1a("b", fnv1a("a")), fnv1a("ab"));
  EXPECT_EQ(hex16(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
  EXPECT_EQ(hex16(1), "0000000000000001");
}

TEST(CacheFile, AnEntryIsTrustedOnlyWhenEveryPartMatches) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "sub" / "entry.bin";
  std::string bytes;
  std::string_view payload;
  EXPECT_EQ(read_cache_entry(file, kTest, "key", bytes, payload), CacheLookup::missing);
  ASSERT_EQ(write_cache_entry(file, cache_entry_bytes(kTest, "key", "payload")), "");
  EXPECT_EQ(fs::directory_iterator(file.parent_path())->path(), file);  // no temp file left
  ASSERT_EQ(read_cache_entry(file, kTest, "key", bytes, payload), CacheLookup::hit);
  EXPECT_EQ(payload, "payload");
  EXPECT_EQ(read_cache_entry(file, kTest, "other key", bytes, payload), CacheLookup::mismatch);
  CacheEntryFormat newer = kTest;
  ++newer.version;
  EXPECT_EQ(read_cache_entry(file, newer, "key", bytes, payload), CacheLookup::mismatch);
  CacheEntryFormat other = kTest;
  other.magic[7] = 'X';
  EXPECT_EQ(read_cache_entry(file, other, "key", bytes, payload), CacheLookup::corrupt);

  const std::string good = read_bytes(file);
  std::string flipped = good;
  flipped.back() ^= 1;
  for (const std::string& bad :
       {good.substr(0, good.size() - 1), good + "!", flipped, std::string()}) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bad;
    EXPECT_EQ(read_cache_entry(file, kTest, "key", bytes, payload), CacheLookup::corrupt);
  }
}

TEST(CacheFile, AWriteThatCannotHappenSaysWhyAndLeavesNothing) {
  testing::TempDir dir;
  std::ofstream(dir.file("file")) << "x";
  const std::string error =
      write_cache_entry(dir.path() / "file" / "entry.bin", cache_entry_bytes(kTest, "k", "p"));
  EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
  // A folder where the entry would go: the rename fails, the temp file is removed.
  fs::create_directories(dir.path() / "taken" / "entry.bin");
  const std::string rename_error =
      write_cache_entry(dir.path() / "taken" / "entry.bin", cache_entry_bytes(kTest, "k", "p"));
  EXPECT_NE(rename_error.find("cannot rename"), std::string::npos) << rename_error;
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path() / "taken")) ++files;
  EXPECT_EQ(files, 1u);
}

// An entry is megabytes to gigabytes: writing, reading and hashing it poll the cancellation
// flag. Set, each stops with Cancelled; a write leaves neither the entry nor its temp file,
// and the entry already there stays whole.
TEST(CacheFile, ACancelledWriteOrReadStopsAndLeavesTheFolderAsItWas) {
  testing::TempDir dir;
  const fs::path file = dir.path() / "entry.bin";
  const std::string payload(3 * kCachePollBytes, 'p');
  const std::string entry = cache_entry_bytes(kTest, "key", payload);
  ASSERT_EQ(write_cache_entry(file, entry), "");
  std::atomic<bool> cancel{true};
  EXPECT_THROW(cache_entry_bytes(kTest, "key", payload, &cancel), Cancelled);
  EXPECT_THROW(fnv1a(payload, kFnv1aBasis, &cancel), Cancelled);
  const std::string other = cache_entry_bytes(kTest, "key", std::string(payload.size(), 'q'));
  EXPECT_THROW(write_cache_entry(file, other, &cancel), Cancelled);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    names.push_back(e.path().filename().string());
  }
  EXPECT_EQ(names, std::vector<std::string>{"entry.bin"});
  EXPECT_EQ(read_bytes(file), entry);
  std::string bytes;
  std::string_view body;
  EXPECT_THROW(read_cache_entry(file, kTest, "key", bytes, body, &cancel), Cancelled);
  // Unset, the same calls do their work.
  cancel = false;
  EXPECT_EQ(read_cache_entry(file, kTest, "key", bytes, body, &cancel), CacheLookup::hit);
  EXPECT_EQ(body, payload);
  std::vector<float> values(kCachePollBytes, 1.5f);  // 4 pieces of kCachePollBytes
  ByteWriter w(&cancel);
  w.put_vector(values);
  std::vector<float> back;
  ByteReader r(w.bytes(), &cancel);
  ASSERT_TRUE(r.get_vector(back));
  EXPECT_EQ(back, values);
  cancel = true;
  ByteReader cancelled(w.bytes(), &cancel);
  EXPECT_THROW(cancelled.get_vector(back), Cancelled);
  ByteWriter stopped(&cancel);
  EXPECT_THROW(stopped.put_vector(values), Cancelled);
}

}  // namespace
}  // namespace morphox

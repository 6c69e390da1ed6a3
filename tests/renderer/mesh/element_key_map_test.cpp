#include "renderer/mesh/element_key_map.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <set>

namespace morphox::mesh_detail {
namespace {

TEST(ElementKeyMap, InsertsAndFinds) {
  ElementKeyMap<double> map;
  EXPECT_EQ(map.find(42), nullptr);
  EXPECT_EQ(map.size(), 0u);

  auto [value, inserted] = map.try_emplace(42);
  EXPECT_TRUE(inserted);
  EXPECT_EQ(*value, 0.0);  // value-initialised
  *value = 1.5;

  auto [again, inserted_again] = map.try_emplace(42);
  EXPECT_FALSE(inserted_again);
  EXPECT_EQ(*again, 1.5);
  ASSERT_NE(map.find(42), nullptr);
  EXPECT_EQ(*map.find(42), 1.5);
  EXPECT_EQ(map.find(43), nullptr);
  EXPECT_EQ(map.size(), 1u);
}

TEST(ElementKeyMap, GrowsAndKeepsEveryValue) {
  ElementKeyMap<std::uint64_t> map;
  std::map<std::uint64_t, std::uint64_t> reference;
  std::mt19937_64 random(7);
  for (int k = 0; k < 20000; ++k) {
    const std::uint64_t key = random() | 1;  // non-zero
    auto [value, inserted] = map.try_emplace(key);
    EXPECT_EQ(inserted, reference.count(key) == 0);
    *value = key ^ 0xABCDu;
    reference[key] = *value;
  }
  EXPECT_EQ(map.size(), reference.size());
  // At most half full, a power of two.
  EXPECT_GE(map.capacity(), 2 * map.size());
  EXPECT_EQ(map.capacity() & (map.capacity() - 1), 0u);
  for (const auto& [key, value] : reference) {
    ASSERT_NE(map.find(key), nullptr);
    EXPECT_EQ(*map.find(key), value);
  }
  EXPECT_EQ(map.find(2), nullptr);  // even keys were never inserted
}

TEST(ElementKeyMap, ReserveAvoidsGrowing) {
  ElementKeyMap<int> map;
  map.reserve(5000);
  const std::size_t capacity = map.capacity();
  EXPECT_GE(capacity, 2 * 5001u);
  for (int k = 1; k <= 5000; ++k) *map.try_emplace(std::uint64_t(k)).first = k;
  EXPECT_EQ(map.capacity(), capacity);
  for (int k = 1; k <= 5000; ++k) EXPECT_EQ(*map.find(std::uint64_t(k)), k);
}

TEST(ElementKeyMap, CollidingKeysProbeToDistinctSlots) {
  // Keys that differ only above the bits the slot index uses land in the same first slot.
  ElementKeyMap<int> map;
  map.reserve(100);
  const std::size_t slots = map.capacity();
  std::vector<std::uint64_t> keys;
  for (int k = 1; k <= 64; ++k) keys.push_back(std::uint64_t(k) * (std::uint64_t(1) << 50));
  for (std::size_t k = 0; k < keys.size(); ++k) *map.try_emplace(keys[k]).first = int(k);
  EXPECT_EQ(map.capacity(), slots);
  EXPECT_EQ(map.size(), keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    ASSERT_NE(map.find(keys[k]), nullptr);
    EXPECT_EQ(*map.find(keys[k]), int(k));
  }
}

TEST(ElementKeys, EdgeKeyIsUndirectedAndDistinct) {
  EXPECT_EQ(edge_key(3, 9), edge_key(9, 3));
  EXPECT_NE(edge_key(3, 9), edge_key(3, 10));
  EXPECT_NE(edge_key(0, 1), 0u);
  std::set<std::uint64_t> keys;
  for (int a = 0; a < 40; ++a) {
    for (int b = a + 1; b < 40; ++b) keys.insert(edge_key(a, b));
  }
  EXPECT_EQ(keys.size(), 40u * 39u / 2u);
  EXPECT_NE(edge_key(0x7FFFFFFF, 0x7FFFFFFE), edge_key(0x7FFFFFFE, 0x7FFFFFFD));
}

TEST(ElementKeys, FaceKeyIgnoresVertexOrderAndRejectsLargeIds) {
  const std::uint64_t key = face_key(5, 1, 9);
  EXPECT_NE(key, 0u);
  for (auto [a, b, c] : {std::array{1, 5, 9}, std::array{9, 5, 1}, std::array{5, 9, 1}}) {
    EXPECT_EQ(face_key(a, b, c), key);
  }
  EXPECT_NE(face_key(1, 5, 10), key);
  EXPECT_NE(face_key(0, 0, 0), 0u);
  const int largest = (1 << 21) - 1;
  EXPECT_NE(face_key(0, 1, largest), 0u);
  EXPECT_EQ(face_key(0, 1, largest + 1), 0u);
  EXPECT_EQ(face_key(largest + 1, 0, 1), 0u);
  // Face keys (bit 63 set) never equal edge keys of ids below 2³¹.
  EXPECT_NE(face_key(0, 1, 2) >> 63, edge_key(1, 2) >> 63);
}

}  // namespace
}  // namespace morphox::mesh_detail

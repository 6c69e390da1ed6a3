#pragma once
// Internal to renderer/mesh: a map from mesh elements — edges and triangles, named by their
// vertex ids through edge_key / face_key — to values. The refinement rounds look up every
// edge and triangle they check, so it is an open-addressing table over flat arrays (no
// per-entry allocation). It has no iteration: nothing may depend on its slot order.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/memory_policy.h"

namespace morphox::mesh_detail {

/// Key of the undirected edge between vertex ids a and b (≥ 0); never 0 unless a = b = 0.
inline std::uint64_t edge_key(int a, int b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
}

/// Key of a triangle by its vertex ids (≥ 0, any order); 0 — not a valid key, so the
/// triangle cannot be stored — when an id does not fit 21 bits.
inline std::uint64_t face_key(int a, int b, int c) {
  int v[3] = {a, b, c};
  std::sort(v, v + 3);
  if (v[2] >= (1 << 21)) return 0;
  return (std::uint64_t(v[0]) << 42) | (std::uint64_t(v[1]) << 21) | std::uint64_t(v[2]) |
         (std::uint64_t(1) << 63);
}

/// Open-addressing (linear probing) map from a non-zero 64-bit key to a Value; the table
/// stays at most half full and doubles when it would not.
template <typename Value>
class ElementKeyMap {
 public:
  /// Room for `count` keys without growing. The slots are advised huge pages: first-touch
  /// page faults are most of what filling a large fresh table costs.
  void reserve(std::size_t count) {
    std::size_t size = kMinSlots;
    while (size < 2 * (count + 1)) size *= 2;
    if (size > keys_.size()) rehash(size);
  }

  /// The value of `key` (≠ 0), value-initialised if it was missing, and whether it was
  /// inserted now. The pointer is valid until an insertion grows the table (none does within
  /// the room a reserve made).
  std::pair<Value*, bool> try_emplace(std::uint64_t key) {
    if (2 * (count_ + 1) > keys_.size()) rehash(std::max(kMinSlots, 2 * keys_.size()));
    std::size_t i = slot_of(key);
    while (keys_[i] != 0 && keys_[i] != key) i = next(i);
    if (keys_[i] != 0) return {&values_[i], false};
    keys_[i] = key;
    values_[i] = Value{};
    ++count_;
    return {&values_[i], true};
  }

  /// The value of `key`, or nullptr if it is missing.
  const Value* find(std::uint64_t key) const {
    if (keys_.empty()) return nullptr;
    std::size_t i = slot_of(key);
    while (keys_[i] != 0) {
      if (keys_[i] == key) return &values_[i];
      i = next(i);
    }
    return nullptr;
  }

  std::size_t size() const { return count_; }
  /// Slots in the table (a power of two, 0 before the first insertion or reserve).
  std::size_t capacity() const { return keys_.size(); }

 private:
  static constexpr std::size_t kMinSlots = 1024;

  std::size_t slot_of(std::uint64_t key) const {
    return std::size_t((key * 0x9E3779B97F4A7C15ull) >> 17) & (keys_.size() - 1);
  }
  std::size_t next(std::size_t i) const { return (i + 1) & (keys_.size() - 1); }

  void rehash(std::size_t size) {
    std::vector<std::uint64_t> keys = huge_page_vector<std::uint64_t>(size, 0);
    std::vector<Value> values = huge_page_vector<Value>(size);
    keys.swap(keys_);
    values.swap(values_);
    for (std::size_t j = 0; j < keys.size(); ++j) {
      if (keys[j] == 0) continue;
      std::size_t i = slot_of(keys[j]);
      while (keys_[i] != 0) i = next(i);
      keys_[i] = keys[j];
      values_[i] = std::move(values[j]);
    }
  }

  std::vector<std::uint64_t> keys_;  // 0 = empty slot
  std::vector<Value> values_;
  std::size_t count_ = 0;
};

}  // namespace morphox::mesh_detail

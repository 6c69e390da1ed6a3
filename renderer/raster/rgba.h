#pragma once
/// A premultiplied RGBA sample as one 4-float SIMD value (GCC/Clang vector extension), so
/// filters weigh all four channels in one instruction on any target.

#include <cstring>

namespace morphox {

using Rgba = float __attribute__((vector_size(16)));

inline Rgba load_rgba(const float* p) {
  Rgba v;
  std::memcpy(&v, p, sizeof v);  // unaligned load
  return v;
}

inline void store_rgba(Rgba v, float* p) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace morphox

#pragma once
/// Two doubles as one SIMD value (GCC/Clang vector extension), as Rgba is four floats: lane by
/// lane the same IEEE operations as on two scalars, in one instruction on any target.

namespace morphox {

using Double2 = double __attribute__((vector_size(16)));

}  // namespace morphox

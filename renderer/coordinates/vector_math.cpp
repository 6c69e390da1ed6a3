#include "renderer/coordinates/vector_math.h"

#include <sleef.h>

#if defined(__x86_64__)
#include <emmintrin.h>

#include "renderer/coordinates/vector_math_avx.h"
#define MORPHOX_X86_64 1
#else
#define MORPHOX_X86_64 0
#endif

namespace morphox::coordinates_detail {

VectorIsa fastest_vector_isa() {
#if MORPHOX_X86_64
  static const VectorIsa isa = __builtin_cpu_supports("avx") ? VectorIsa::avx : VectorIsa::sse2;
  return isa;
#else
  return VectorIsa::scalar;
#endif
}

double deterministic_log(double x) {
  return Sleef_cinz_logd1_u35purec(x);
}
double deterministic_atan2(double y, double x) {
  return Sleef_cinz_atan2d1_u35purec(y, x);
}

namespace {

// The widest ISA loop takes the multiple-of-width prefix, the scalar function the rest: every
// element gets the same bits either way.
// (Off x86-64 only the scalar ISA exists: fastest_vector_isa() never names another.)
std::size_t vector_prefix(std::size_t count, VectorIsa isa) {
  if (!MORPHOX_X86_64) return 0;
  switch (isa) {
    case VectorIsa::avx:
      return count & ~std::size_t{3};
    case VectorIsa::sse2:
      return count & ~std::size_t{1};
    case VectorIsa::scalar:
      break;
  }
  return 0;
}

}  // namespace

void log_array(const double* x, double* out, std::size_t count, VectorIsa isa) {
  const std::size_t prefix = vector_prefix(count, isa);
#if MORPHOX_X86_64
  if (isa == VectorIsa::avx) {
    log_array_avx(x, out, prefix);
  } else {
    for (std::size_t i = 0; i < prefix; i += 2) {
      _mm_storeu_pd(out + i, Sleef_cinz_logd2_u35sse2(_mm_loadu_pd(x + i)));
    }
  }
#endif
  for (std::size_t i = prefix; i < count; ++i) out[i] = deterministic_log(x[i]);
}

void atan2_array(const double* y, const double* x, double* out, std::size_t count, VectorIsa isa) {
  const std::size_t prefix = vector_prefix(count, isa);
#if MORPHOX_X86_64
  if (isa == VectorIsa::avx) {
    atan2_array_avx(y, x, out, prefix);
  } else {
    for (std::size_t i = 0; i < prefix; i += 2) {
      _mm_storeu_pd(out + i, Sleef_cinz_atan2d2_u35sse2(_mm_loadu_pd(y + i), _mm_loadu_pd(x + i)));
    }
  }
#endif
  for (std::size_t i = prefix; i < count; ++i) out[i] = deterministic_atan2(y[i], x[i]);
}

}  // namespace morphox::coordinates_detail

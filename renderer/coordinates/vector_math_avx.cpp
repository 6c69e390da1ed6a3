// Built with -mavx (renderer/coordinates/CMakeLists.txt): sleef.h declares its 4-wide functions
// only then. Nothing here runs unless fastest_vector_isa() found AVX.
#include "renderer/coordinates/vector_math_avx.h"

#include <immintrin.h>
#include <sleef.h>

namespace morphox::coordinates_detail {

void log_array_avx(const double* x, double* out, std::size_t count) {
  for (std::size_t i = 0; i < count; i += 4) {
    _mm256_storeu_pd(out + i, Sleef_cinz_logd4_u35avx(_mm256_loadu_pd(x + i)));
  }
}

void atan2_array_avx(const double* y, const double* x, double* out, std::size_t count) {
  for (std::size_t i = 0; i < count; i += 4) {
    _mm256_storeu_pd(out + i,
                     Sleef_cinz_atan2d4_u35avx(_mm256_loadu_pd(y + i), _mm256_loadu_pd(x + i)));
  }
}

}  // namespace morphox::coordinates_detail

#pragma once
/// Internal to vector_math.cpp: the AVX array loops, compiled in their own file with -mavx and
/// called only after the CPU was found to support AVX. count is a multiple of 4.

#include <cstddef>

namespace morphox::coordinates_detail {

void log_array_avx(const double* x, double* out, std::size_t count);
void atan2_array_avx(const double* y, const double* x, double* out, std::size_t count);

}  // namespace morphox::coordinates_detail

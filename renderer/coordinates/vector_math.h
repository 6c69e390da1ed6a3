#pragma once
/// Internal helper of the coordinate functions (not part of their public interface): ln and atan2
/// over arrays through SLEEF's deterministic ("cinz": no FMA) variants, which return the same bits
/// for the same argument whichever instruction set evaluates them. So the AVX path, the SSE2 path
/// and the scalar functions below agree bit for bit, and results do not depend on the machine.
/// Accuracy: 3.5 ulp (SLEEF's u35 functions).

#include <cstddef>

namespace morphox::coordinates_detail {

/// The instruction set an array function uses; `fastest_vector_isa()` is the one used in
/// production, the others exist so that tests can check that every path gives the same bits.
enum class VectorIsa { scalar, sse2, avx };

/// AVX when the CPU has it (checked once), else SSE2 (every x86-64), else scalar.
VectorIsa fastest_vector_isa();

/// The same function as the array forms, one value at a time (portable C).
double deterministic_log(double x);
double deterministic_atan2(double y, double x);

/// out[i] = ln x[i] (or atan2(y[i], x[i])) for i < count. `out` may alias an input.
void log_array(const double* x, double* out, std::size_t count, VectorIsa isa);
void atan2_array(const double* y, const double* x, double* out, std::size_t count, VectorIsa isa);

}  // namespace morphox::coordinates_detail

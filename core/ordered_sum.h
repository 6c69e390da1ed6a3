#pragma once
/// Sums and dot products in one fixed order — four interleaved partial sums, combined pairwise —
/// so that the compiler can vectorise them while every build and instruction set gets the same
/// bits (plain left-to-right sums cannot be vectorised without changing the result).

#include <cstddef>
#include <span>

namespace morphox {

/// Σ w_i in the fixed order.
double ordered_sum(std::span<const double> w);

/// Σ a_i·b_i in the fixed order (a.size() == b.size(), not checked: an inner loop).
double ordered_dot(std::span<const double> a, std::span<const double> b);

}  // namespace morphox

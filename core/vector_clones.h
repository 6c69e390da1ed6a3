#pragma once
/// MORPHOX_VECTOR_CLONES before a function: on x86-64 with GCC, an AVX2 copy beside the
/// baseline one, chosen at load time. Both copies do the same IEEE operations in the same order
/// as long as the file is built without FMA contraction (-ffp-contract=off), so their results
/// are identical.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MORPHOX_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MORPHOX_VECTOR_CLONES
#endif

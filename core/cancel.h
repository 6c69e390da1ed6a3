#pragma once
/// The library's one cancellation token: a `const std::atomic<bool>*` that a caller sets from
/// any thread (PrepareOptions::cancel, LoadOptions::cancel, TraceOptions::cancel; the CLI's
/// SIGINT/SIGTERM handler sets it), nullptr meaning "never". Long loops poll it every few
/// milliseconds of work — per row, block, round or file chunk, never per pixel — and throw
/// Cancelled (morphox/errors.h), so that a cancel takes effect well within a second and their
/// callers' clean-up (temp files, half-built caches) runs as the exception unwinds.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <vector>

#include "morphox/errors.h"

namespace morphox {

/// True once `cancel` (may be null) is set.
inline bool is_cancelled(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

/// Throws Cancelled once `cancel` (may be null) is set.
inline void throw_if_cancelled(const std::atomic<bool>* cancel) {
  if (is_cancelled(cancel)) throw Cancelled();
}

/// Grows `v` (reserved by the caller, or not) to `count` copies of `value` a few megabytes at a
/// time, polling `cancel` in between: filling a table of gigabytes, whose pages are touched for
/// the first time, takes seconds.
template <typename T>
void fill_polled(std::vector<T>& v, std::size_t count, const T& value,
                 const std::atomic<bool>* cancel) {
  const std::size_t piece = std::max<std::size_t>(1, (std::size_t(16) << 20) / sizeof(T));
  v.reserve(count);
  while (v.size() < count) {
    throw_if_cancelled(cancel);
    v.resize(std::min(count, v.size() + piece), value);
  }
}

}  // namespace morphox

#pragma once
/// Tracing a cage from an image's alpha (docs/tracing.md): the visible pixels (alpha above a
/// threshold), grown by a margin, holes filled, several shapes bridged into one, outlined and
/// simplified into one simple polygon that
/// - contains every visible pixel's square with at least `margin` px to spare (so a rest-pose
///   render with `exterior: clear` shows every visible pixel unchanged),
/// - stays within margin + tolerance + 1 px of the visible pixels, except along bridges, and
/// - has no edge shorter than 1 px, or half the tolerance up to 4 px.
/// Integer grid work and one serial simplification: the same cage on every machine.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/errors.h"
#include "morphox/image.h"
#include "morphox/trace.h"
#include "morphox/vec2.h"

namespace morphox {

/// The trace's own version: bump it whenever trace_cage may give another cage for the same
/// image and options, so that the traced-cage cache (trace_cache.h), which keys on it, traces
/// again.
inline constexpr std::uint32_t kTraceAlgorithmVersion = 2;

/// Empty if `options` are valid, else a message naming the bad option.
std::string trace_options_error(const TraceOptions& options);

// trace_cage itself is declared in morphox/trace.h.

}  // namespace morphox

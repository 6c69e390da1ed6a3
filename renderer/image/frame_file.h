#pragma once
/// The first and last steps of every frame write (direct_io.cpp and the OIIO module alike):
/// where the encoder writes (core/output_target.h: a temp beside a regular file, or a stream
/// written in place), and then the complete temp file renamed onto the target or copied into
/// the stream, or removed if the render was cancelled meanwhile.

#include <atomic>
#include <string>

#include "core/output_target.h"

namespace morphox {

/// Throws ImageIoError (its problem, naming the path) if `output` cannot be written: a
/// directory, a block device, a socket. Call before encoding.
void check_frame_output(const StagedOutput& output);

/// Commits `output` and returns true; if `cancel` is set, abandons it and returns false.
/// Throws ImageIoError if the rename or copy fails (the temp file is removed then).
bool finish_frame_file(StagedOutput& output, const std::atomic<bool>* cancel);

}  // namespace morphox

#pragma once
/// The exceptions the library throws besides SceneError (diagnostic.h). All derive from
/// std::runtime_error; what() says what failed and names the file.

#include <stdexcept>

#include "morphox/export.h"

namespace morphox {

/// An image could not be read or written (a missing or corrupt file, a full disk, an
/// unsupported format).
class MORPHOX_API ImageIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The image module (OpenImageIO, for formats other than PNG and EXR) could not be loaded: an
/// installation problem rather than a bad file.
class MORPHOX_API ImageModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Video previews: the ffmpeg program is missing or failed (its own message is on standard
/// error).
class MORPHOX_API VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad tracing input: an image with no visible pixel, or impossible options.
class MORPHOX_API TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by the library's long computations (prepare, load_scene's tracing, trace_cage, the
/// image readers and writers) when the cancellation flag they were given
/// (PrepareOptions::cancel, LoadOptions::cancel, TraceOptions::cancel, …) was set: within a
/// fraction of a second of it being set, having removed the temp files it had made.
class MORPHOX_API Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace morphox

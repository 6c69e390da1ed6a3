#pragma once
/// Where a file that morphox writes goes, whatever the path names (docs/reliability.md,
/// "Outputs that are not regular files"). Every writer (frames, GIFs, videos, text files) goes
/// through here, so that none replaces what is not a regular file:
/// - a regular file, or nothing yet: written under a temp name beside it and renamed onto it;
/// - a symbolic link (or a chain of them): followed, and the regular file it finally names
///   written that way, so the link stays a link. A dangling link's target is created (as the
///   shell's `>` does), the rename failing if its folder does not exist;
/// - a character device (/dev/null) or a FIFO: written in place, front to back, never
///   renamed over; a format whose encoder seeks is encoded to a temp file in the system's temp
///   folder first, then copied into it;
/// - a directory, a block device, a socket, a link loop: refused, the path named.

#include <string>
#include <string_view>

namespace morphox {

/// What an output path names once its symbolic links are followed.
enum class OutputKind {
  file,    ///< a regular file or nothing: temp beside it, renamed onto it
  stream,  ///< a character device or a FIFO: written in place, front to back
};

struct OutputTarget {
  OutputKind kind = OutputKind::file;
  std::string path;        ///< as given
  std::string final_path;  ///< `path` with its symbolic links followed (itself if none)
  /// Empty unless it cannot be written: "cannot write 'PATH': it is a directory (…)", naming
  /// the link's target too when `path` is a link.
  std::string problem;
};

/// Classifies `path` (never creates or changes anything). Relative link targets are taken
/// from the link's folder.
OutputTarget classify_output_path(const std::string& path);

/// Writes `bytes` to `target` (a stream) front to back; "" or the system's reason. A FIFO
/// whose reader has gone fails with EPIPE rather than killing the process with SIGPIPE.
std::string write_to_stream(const OutputTarget& target, std::string_view bytes);

/// One file an encoder writes by name, destined for `path`. Construct, check problem(),
/// encode into write_path(), then commit(); destroyed uncommitted, it removes what it staged.
class StagedOutput {
 public:
  /// `sequential`: the encoder only ever writes front to back (libpng), so that a stream can
  /// be its write_path directly; otherwise a stream gets a temp file in the system's temp
  /// folder, copied into it by commit().
  StagedOutput(const std::string& path, bool sequential);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const OutputTarget& target() const { return target_; }
  /// classify_output_path's problem: the encoder must not run if it is not empty.
  const std::string& problem() const { return target_.problem; }
  /// Where the encoder writes.
  const std::string& write_path() const { return write_path_; }
  /// Renames the temp file onto the final target, or copies it into the stream. Returns ""
  /// or the system's reason; the temp file is gone either way.
  std::string commit();
  /// Removes the temp file (a failed or cancelled write). A stream written directly keeps
  /// what it was given.
  void abandon();

 private:
  OutputTarget target_;
  std::string write_path_;
  bool staged_ = false;  // write_path_ is a temp file of ours
};

}  // namespace morphox

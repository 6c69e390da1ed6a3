#pragma once
// Progress reporting: a bar on a terminal, one parsable line per frame for farm managers.

#include <chrono>
#include <string>

#include "morphox/sequence.h"

namespace morphox::cli {

enum class ProgressStyle { none, bar, lines };

/// What a progress line looks like: `plain` is read by Tractor, Deadline and Nuke-style
/// parsers, `openjd` by Open Job Description runtimes (AWS Deadline Cloud).
enum class ProgressFormat { plain, openjd };

/// "plain" / "openjd"; "auto" → openjd inside an OpenJD session (OPENJD_SESSION_WORKING_DIR
/// set), plain otherwise.
ProgressFormat resolve_progress_format(const std::string& name);

/// "auto" → bar when stderr is a terminal, lines otherwise.
ProgressStyle resolve_progress_style(const std::string& name);

class ProgressReporter {
 public:
  ProgressReporter(ProgressStyle style, bool verbose,
                   ProgressFormat format = ProgressFormat::plain);
  /// Restarts the clock the bar's rate and time left are measured from (call it when the
  /// frames start, so that preparation does not count as rendering time).
  void start();
  /// Called once per finished frame (already serialised by the renderer). Verbose output
  /// appends the frame's seconds and their split into render and encode.
  void frame_done(const FrameDone& frame);
  /// Ends the bar line, if one is showing.
  void finish();

 private:
  ProgressStyle style_;
  bool verbose_;
  ProgressFormat format_;
  std::chrono::steady_clock::time_point start_;
};

/// `ALF_PROGRESS 42% | Progress: 42% | frame 1012 (12 of 100)`: Tractor, Deadline and
/// Nuke-style parsers all read it.
std::string progress_line(int frame, int done, int total);

/// `openjd_progress: 42.0` (percent with one decimal).
std::string openjd_progress_line(int done, int total);

/// `0.031 s`: seconds with three decimals, so that a printed split adds up to its printed
/// total to the last digit or two.
std::string seconds_text(double seconds);

/// `0.031 s | render 0.010 s, encode 0.021 s` (a skipped frame: `0.000 s | skipped`): what -v
/// appends to a progress line.
std::string frame_timing_text(const FrameDone& frame);

}  // namespace morphox::cli

#include "tools/morphox/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace morphox::cli {

ProgressStyle resolve_progress_style(const std::string& name) {
  if (name == "none") return ProgressStyle::none;
  if (name == "bar") return ProgressStyle::bar;
  if (name == "lines") return ProgressStyle::lines;
  return ::isatty(STDERR_FILENO) ? ProgressStyle::bar : ProgressStyle::lines;
}

ProgressFormat resolve_progress_format(const std::string& name) {
  if (name == "openjd") return ProgressFormat::openjd;
  if (name == "plain") return ProgressFormat::plain;
  return std::getenv("OPENJD_SESSION_WORKING_DIR") ? ProgressFormat::openjd : ProgressFormat::plain;
}

std::string openjd_progress_line(int done, int total) {
  char line[64];
  std::snprintf(line, sizeof line, "openjd_progress: %.1f",
                total > 0 ? 100.0 * double(done) / double(total) : 100.0);
  return line;
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", seconds);
  return text;
}

std::string frame_timing_text(const FrameDone& f) {
  if (f.skipped) return seconds_text(f.seconds) + " | skipped";
  return seconds_text(f.seconds) + " | render " + seconds_text(f.render_seconds) + ", encode " +
         seconds_text(f.encode_seconds);
}

std::string progress_line(int frame, int done, int total) {
  const int percent = total > 0 ? done * 100 / total : 100;
  return "ALF_PROGRESS " + std::to_string(percent) + "% | Progress: " + std::to_string(percent) +
         "% | frame " + std::to_string(frame) + " (" + std::to_string(done) + " of " +
         std::to_string(total) + ")";
}

ProgressReporter::ProgressReporter(ProgressStyle style, bool verbose, ProgressFormat format)
    : style_(style), verbose_(verbose), format_(format), start_(std::chrono::steady_clock::now()) {}

void ProgressReporter::start() {
  start_ = std::chrono::steady_clock::now();
}

void ProgressReporter::frame_done(const FrameDone& f) {
  const int frame = f.frame, done = f.done, total = f.total;
  if (style_ == ProgressStyle::lines) {
    if (format_ == ProgressFormat::openjd) {
      std::cout << openjd_progress_line(done, total);
      // OpenJD reads only the number; the frame goes on its own status line.
      if (verbose_) {
        std::cout << "\nopenjd_status: frame " << frame << " (" << done << " of " << total << ") "
                  << frame_timing_text(f);
      }
    } else {
      std::cout << progress_line(frame, done, total);
      if (verbose_) std::cout << " | " << frame_timing_text(f);
    }
    std::cout << std::endl;  // flushed: farm parsers read it live
  } else if (style_ == ProgressStyle::bar) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double left = rate > 0 ? (total - done) / rate : 0.0;
    constexpr int kWidth = 30;
    const int filled = total > 0 ? done * kWidth / total : kWidth;
    char line[160];
    std::snprintf(line, sizeof line, "\r[%-*s] %d/%d frames  %.1f fps  %.0f s left ", kWidth,
                  std::string(filled, '#').c_str(), done, total, rate, left);
    std::cerr << line << std::flush;
    if (verbose_) std::cerr << "\nframe " << frame << ": " << frame_timing_text(f) << "\n";
  } else if (verbose_) {
    std::cerr << "frame " << frame << ": " << frame_timing_text(f) << "\n";
  }
}

void ProgressReporter::finish() {
  if (style_ == ProgressStyle::bar) std::cerr << "\n";
}

}  // namespace morphox::cli

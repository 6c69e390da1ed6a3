#include "renderer/render/sequence.h"

#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "renderer/render/frame_passes.h"
#include "renderer/render/frame_renderer.h"
#include "scene/frame_spec.h"

namespace morphox {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<std::string> frame_paths(const std::string& pattern, const std::vector<int>& frames) {
  std::vector<std::string> paths;
  paths.reserve(frames.size());
  for (int f : frames) paths.push_back(expand_frame_pattern(pattern, f));
  return paths;
}

ExistingOutputsError::ExistingOutputsError(std::vector<std::string> existing_paths,
                                           std::size_t frames)
    : std::runtime_error("output '" + existing_paths.front() + "' exists (" +
                         std::to_string(existing_paths.size()) + " of " + std::to_string(frames) +
                         " frames)"),
      existing(std::move(existing_paths)),
      frame_count(frames) {}

void refuse_existing_outputs(const std::string& pattern, const std::vector<int>& frames) {
  std::vector<std::string> found;
  for (const std::string& p : frame_paths(pattern, frames)) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) found.push_back(p);
  }
  if (!found.empty()) throw ExistingOutputsError(std::move(found), frames.size());
}

SequenceReport render_sequence(const PreparedScene& prepared, const SequenceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> paths = frame_paths(options.output_pattern, options.frames);
  if (options.existing == ExistingFiles::refuse) {
    refuse_existing_outputs(options.output_pattern, options.frames);
  }
  // Folders are made up front, once, rather than racing inside the frame tasks.
  for (const std::string& p : paths) {
    const auto parent = std::filesystem::path(p).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
  }

  SequenceReport report;
  std::mutex mutex;
  std::vector<std::exception_ptr> failures(paths.size());
  std::atomic<bool> failed{false};
  const int total = int(paths.size());
  int done = 0;
  const RenderSettings& settings = prepared.settings;
  const FrameWriteSettings write_settings{settings.depth, settings.fps, settings.compression};
  auto stopped = [&] { return failed.load() || (options.cancel && options.cancel->load()); };

  parallel_for(0, paths.size(), [&](std::size_t i) {
    if (stopped()) return;
    const auto frame_start = std::chrono::steady_clock::now();
    bool wrote = false, skipped = false;
    try {
      std::error_code ec;
      if (options.existing == ExistingFiles::skip && std::filesystem::exists(paths[i], ec)) {
        skipped = true;
      } else {
        const double frame = double(options.frames[i]);
        if (has_data_passes(settings.passes)) {
          const RenderedFrame rendered = render_frame_with_passes(prepared, frame);
          if (stopped()) return;
          wrote = write_frame(paths[i], rendered.rgba, write_settings, options.cancel,
                              exr_layers(rendered.passes));
        } else {
          const Image image = render_frame(prepared, frame);
          if (stopped()) return;
          wrote = write_frame(paths[i], image, write_settings, options.cancel);
        }
      }
    } catch (...) {
      failures[i] = std::current_exception();
      failed = true;
      return;
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (skipped) ++report.skipped;
    if (wrote) ++report.rendered;
    if (wrote || skipped) {
      ++done;
      if (options.on_frame_done) {
        options.on_frame_done(options.frames[i], done, total, seconds_since(frame_start));
      }
    }
  });

  for (const auto& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  report.cancelled = options.cancel && options.cancel->load();
  report.seconds = seconds_since(start);
  return report;
}

}  // namespace morphox

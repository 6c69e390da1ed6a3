#include "renderer/render/sequence.h"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <mutex>
#include <new>
#include <stdexcept>
#include <utility>

#include "core/atomic_file.h"
#include "core/cancel.h"
#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "renderer/render/frame_passes.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/stopwatch.h"
#include "scene/frame_spec.h"

namespace morphox {

int encoder_threads_for(int threads, int unstarted, int in_flight) {
  if (unstarted > 0) return 1;
  return std::max(1, threads / std::max(1, in_flight));
}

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

std::vector<std::string> existing_outputs(const std::string& pattern,
                                          const std::vector<int>& frames) {
  std::vector<std::string> found;
  for (const std::string& p : frame_paths(pattern, frames)) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) found.push_back(p);
  }
  return found;
}

void refuse_existing_outputs(const std::string& pattern, const std::vector<int>& frames) {
  std::vector<std::string> found = existing_outputs(pattern, frames);
  if (!found.empty()) throw ExistingOutputsError(std::move(found), frames.size());
}

namespace {

// A frame's failure as "frame 7 ('out/s.0007.png'): reason", so that a message from deep in the
// renderer or an image library says which frame and file it was about.
[[noreturn]] void rethrow_naming_frame(const std::exception_ptr& failure, int frame,
                                       const std::string& path) {
  const std::string doing = "frame " + std::to_string(frame) + " ('" + path + "')";
  try {
    std::rethrow_exception(failure);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error(doing + ": out of memory");
  } catch (const std::exception& e) {
    throw std::runtime_error(doing + ": " + e.what());
  }
}

}  // namespace

SequenceReport render_sequence(const PreparedScene& prepared, const SequenceJob& job) {
  const RenderSettings& settings = prepared.settings;
  const FrameWriteSettings write = job.write ? *job.write : settings.write_settings();
  const FrameRendering render = [&](double frame) {
    FrameToWrite out;
    if (has_data_passes(settings.passes)) {
      auto rendered =
          std::make_shared<RenderedFrame>(render_frame_with_passes(prepared, frame, job.cancel));
      out.rgba = std::move(rendered->rgba);
      out.layers = exr_layers(rendered->passes);
      out.storage = std::move(rendered);
    } else {
      out.rgba = render_frame(prepared, frame, job.cancel);
    }
    return out;
  };
  return render_sequence(render, job, write);
}

SequenceReport render_sequence(const FrameRendering& render, const SequenceJob& options,
                               const FrameWriteSettings& write_settings) {
  const Stopwatch elapsed;
  const std::vector<std::string> paths = frame_paths(options.output_pattern, options.frames);
  if (options.existing == ExistingFiles::refuse) {
    refuse_existing_outputs(options.output_pattern, options.frames);
  }
  // Folders are made up front, once, rather than racing inside the frame tasks.
  for (const std::string& p : paths) {
    const auto parent = std::filesystem::path(p).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    if (ec) {
      throw std::runtime_error("cannot create the folder '" + parent.string() + "' for '" + p +
                               "': " + ec.message());
    }
  }

  // A killed render's temp files for these frames would otherwise stay forever beside them;
  // only those whose writer is gone go (another render may be writing these frames now).
  for (const std::string& orphan : orphaned_temp_files(paths)) remove_quietly(orphan);

  SequenceReport report;
  std::mutex mutex;
  std::vector<std::exception_ptr> failures(paths.size());
  std::atomic<bool> failed{false};
  const int total = int(paths.size());
  int done = 0;
  const int threads = current_concurrency();
  // Frames whose task has begun / ended, for the encoder's share of idle threads.
  std::atomic<int> started{0}, finished{0};
  auto stopped = [&] { return failed.load() || (options.cancel && options.cancel->load()); };

  parallel_for(0, paths.size(), [&](std::size_t i) {
    if (stopped()) return;
    ++started;
    struct Finish {
      std::atomic<int>& count;
      ~Finish() { ++count; }
    } finish{finished};
    Stopwatch phase;
    FrameDone timing;
    bool wrote = false;
    // Called once the frame is rendered: the write settings with the encoder's thread share.
    auto encoder_settings = [&] {
      timing.render_seconds = phase.lap();
      const int begun = started.load();
      timing.encoder_threads = encoder_threads_for(threads, total - begun, begun - finished);
      FrameWriteSettings s = write_settings;
      s.encoder_threads = timing.encoder_threads;
      return s;
    };
    try {
      std::error_code ec;
      if (options.existing == ExistingFiles::skip && std::filesystem::exists(paths[i], ec)) {
        timing.skipped = true;
      } else {
        const FrameToWrite rendered = render(double(options.frames[i]));
        if (stopped()) return;
        wrote = write_frame(paths[i], rendered.rgba, encoder_settings(), options.cancel,
                            rendered.layers, rendered.attributes);
        timing.encode_seconds = phase.lap();
      }
    } catch (const Cancelled&) {  // the encoder stopped for options.cancel: not a failure
      return;
    } catch (...) {  // named with its frame and file below (a full disk fails one frame)
      failures[i] = std::current_exception();
      failed = true;
      return;
    }
    timing.seconds =
        timing.skipped ? phase.seconds() : timing.render_seconds + timing.encode_seconds;
    std::lock_guard<std::mutex> lock(mutex);
    if (timing.skipped) ++report.skipped;
    if (wrote) {
      ++report.rendered;
      report.render_seconds += timing.render_seconds;
      report.encode_seconds += timing.encode_seconds;
    }
    if (wrote || timing.skipped) {
      timing.frame = options.frames[i];
      timing.done = ++done;
      timing.total = total;
      if (options.on_frame_done) options.on_frame_done(timing);
    }
  });

  for (std::size_t i = 0; i < failures.size(); ++i) {
    if (failures[i]) rethrow_naming_frame(failures[i], options.frames[i], paths[i]);
  }
  report.cancelled = options.cancel && options.cancel->load();
  report.seconds = elapsed.seconds();
  return report;
}

}  // namespace morphox

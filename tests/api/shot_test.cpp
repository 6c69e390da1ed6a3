// prepare / Shot / render_sequence (include/morphox/shot.h): a Shot renders what its sequence
// writes, from any thread count, and reports its phases and cancellation.
#include "morphox/shot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "morphox/image_file.h"
#include "morphox/load.h"
#include "morphox/verify.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

const std::string kStar =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/scene.yaml";

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(ApiShot, RendersWhatTheSequenceWrites) {
  // The frames render_sequence writes as float EXR read back to Shot::render's exact values.
  const testing::TempDir dir;
  LoadOptions load;
  load.overrides = {"output.depth=float"};
  load.output_pattern = dir.file("f.####.exr");
  const Scene scene = load_scene(kStar, load);
  const Shot shot = prepare(scene);
  render_sequence(shot, {1, 24, 48}, scene.output.path);
  for (int frame : {1, 24, 48}) {
    const Image image = shot.render(frame);
    const Image written = read_image(frame_path(scene.output.path, frame));
    ASSERT_EQ(image.width(), written.width());
    ASSERT_EQ(image.height(), written.height());
    EXPECT_TRUE(std::ranges::equal(image.pixels(), written.pixels())) << frame;
  }
  EXPECT_EQ(shot.canvas().width, 512);
  EXPECT_EQ(shot.frames().size(), 48u);
  EXPECT_GT(shot.report().mesh_vertices, 0u);
}

TEST(ApiShot, ThreadsAndConcurrentCallsGiveTheSameFrame) {
  const Scene scene = load_scene(kStar);
  const Image reference = prepare(scene, {.threads = 1}).render(30);
  const Shot shot = prepare(scene, {.threads = 2});
  std::vector<Image> images(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < images.size(); ++i) {
    threads.emplace_back([&, i] { images[i] = shot.render(30); });
  }
  for (std::thread& t : threads) t.join();
  for (const Image& image : images) {
    EXPECT_TRUE(std::ranges::equal(image.pixels(), reference.pixels()));
  }
}

TEST(ApiShot, PassesAreLaidOutAsTheirExrChannels) {
  const Shot shot = prepare(load_scene(kStar));
  const FramePlanes planes = shot.render_passes(24);
  ASSERT_EQ(planes.planes.size(), 3u);
  const std::size_t pixels = std::size_t(planes.width) * planes.height;
  const PassPlane* st = planes.find("st");
  const PassPlane* coverage = planes.find("coverage");
  const PassPlane* motion = planes.find("forward");
  ASSERT_TRUE(st && coverage && motion);
  EXPECT_EQ(st->channels, (std::vector<std::string>{"s", "t"}));
  EXPECT_EQ(coverage->channels, (std::vector<std::string>{"A"}));
  EXPECT_EQ(motion->channels, (std::vector<std::string>{"u", "v"}));
  EXPECT_EQ(st->values.size(), 2 * pixels);
  EXPECT_EQ(coverage->values.size(), pixels);
  EXPECT_EQ(motion->values.size(), 2 * pixels);
  // The star's centre pixel is covered and shows a point inside the source.
  const std::size_t centre = std::size_t(planes.height / 2) * planes.width + planes.width / 2;
  EXPECT_EQ(coverage->values[centre], 1.0f);
  EXPECT_GT(st->values[2 * centre], 0.0f);
  EXPECT_LT(st->values[2 * centre], 1.0f);
}

TEST(ApiShot, PhasesAreReportedInOrderAndCancellingStopsPreparing) {
  const Scene scene = load_scene(kStar);
  std::vector<PreparePhase> phases;
  PrepareOptions options;
  options.on_phase = [&](PreparePhase p) { phases.push_back(p); };
  prepare(scene, options);
  EXPECT_EQ(phases,
            (std::vector<PreparePhase>{PreparePhase::reading_image, PreparePhase::building_mesh,
                                       PreparePhase::computing_coordinates, PreparePhase::done}));
  std::atomic<bool> cancel{false};
  options.cancel = &cancel;
  options.on_phase = [&](PreparePhase p) {
    if (p == PreparePhase::building_mesh) cancel = true;
  };
  EXPECT_THROW(prepare(scene, options), Cancelled);
}

// A scene whose prepare takes long enough to cancel in the middle of its steps: a 1024 × 768
// source, a 160-vertex wobbly ellipse and a Green map deformed into a circle (its mesh is
// refined for that pose), with the coordinate cache in `dir`.
Scene long_prepare_scene(const testing::TempDir& dir) {
  write_frame(testing::pattern_image(1024, 768), dir.file("big.png"));
  std::string cage = "[";
  for (int i = 0; i < 160; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / 160.0;
    const double r = 1.0 + 0.06 * std::sin(7.0 * a);
    cage += (i ? ", [" : "[") + std::to_string(512.0 + 460.0 * r * std::cos(a)) + ", " +
            std::to_string(384.0 + 340.0 * r * std::sin(a)) + "]";
  }
  cage += "]";
  return load_scene_string("morphox: 1\nimage: big.png\ncage: " + cage +
                               "\ncoordinates: {method: green}\n"
                               "timeline:\n  frames: 1-2\n  keys:\n    - {frame: 1, pose: rest}\n"
                               "    - {frame: 2, pose: {from: rest, circle: {center: [512, 384], "
                               "radius: 330}}}\noutput: {path: out/f.####.png}\n",
                           dir.file("scene.yaml"));
}

// PrepareOptions::cancel reaches every step: set as a step starts, prepare throws Cancelled
// and announces no later step, and a step that takes long uncancelled stops in a fraction of
// that time (not timed under the sanitizers; nor the triangulation, CGAL's insertion of the
// seeds, which cannot be interrupted).
TEST(ApiShot, CancellingAsAStepStartsStopsPrepareInThatStep) {
  const testing::TempDir dir;
  const Scene scene = long_prepare_scene(dir);
  using Clock = std::chrono::steady_clock;
  PrepareOptions options;
  options.cache_dir = dir.file("cache");
  std::vector<std::pair<std::string, Clock::time_point>> steps;
  options.on_step = [&](std::string_view step) { steps.emplace_back(step, Clock::now()); };
  prepare(scene, options);
  const Clock::time_point done = Clock::now();
  ASSERT_GE(steps.size(), 8u);
  EXPECT_EQ(steps.front().first, "reading image");
  EXPECT_EQ(steps.back().first, "coordinate cache store");
  std::filesystem::remove_all(dir.file("cache"));
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string& name = steps[k].first;
    if (name.starts_with("mesh: refinement round") && name != "mesh: refinement round 1") {
      continue;  // the later rounds are short
    }
    const double uncancelled =
        std::chrono::duration<double>((k + 1 < steps.size() ? steps[k + 1].second : done) -
                                      steps[k].second)
            .count();
    std::atomic<bool> cancel{false};
    std::vector<std::string> seen;
    Clock::time_point flagged;
    options.cancel = &cancel;
    options.on_step = [&](std::string_view step) {
      seen.emplace_back(step);
      if (step == name) {
        flagged = Clock::now();
        cancel = true;
      }
    };
    EXPECT_THROW(prepare(scene, options), Cancelled) << name;
    const double stopped = std::chrono::duration<double>(Clock::now() - flagged).count();
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back(), name);
    if (!testing::kSanitized && uncancelled > 0.08 && name != "mesh: triangulation") {
      EXPECT_LT(stopped, 0.5 * uncancelled) << name << ": " << uncancelled << " s uncancelled";
    }
    RecordProperty(name, std::to_string(stopped) + " s of " + std::to_string(uncancelled));
    // Nothing half-written: the cancelled prepare left no entry and no temp file.
    EXPECT_TRUE(testing::files_in(dir.file("cache")).empty()) << name;
  }
}

TEST(ApiShot, RenderSequenceWritesTheFramesOfRender) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "morphox_api_seq";
  std::filesystem::remove_all(dir);
  LoadOptions load;
  load.overrides = {"output.depth=float"};
  load.output_pattern = (dir / "f.####.exr").string();
  const Scene scene = load_scene(kStar, load);
  const Shot shot = prepare(scene);
  const SequenceReport report = render_sequence(shot, {5, 6}, scene.output.path);
  EXPECT_EQ(report.rendered, 2);
  EXPECT_EQ(existing_outputs(scene.output.path, {5, 6, 7}).size(), 2u);
  EXPECT_THROW(render_sequence(shot, {5}, scene.output.path), ExistingOutputsError);
  // The frame written from memory is the sequence's frame, byte for byte.
  FrameWriteSettings write;
  write.depth = OutputDepth::float32;
  write.fps = scene.timeline.fps;
  write_frame(shot.render(6), dir / "mine.exr", write);
  EXPECT_EQ(slurp(dir / "mine.exr"), slurp(frame_path(scene.output.path, 6)));
  std::filesystem::remove_all(dir);
}

// A two-key scene whose source image is written into `dir`, its frames 1-3 to out.####.png there.
Scene file_scene(const testing::TempDir& dir) {
  Scene scene = testing::make_scene({{4, 4}, {28, 6}, {26, 26}, {6, 22}}, Exterior::clear);
  scene.image = dir.file("source.png");
  write_frame(testing::pattern_image(32, 32), scene.image);
  Key first, last;
  last.frame = 3;
  last.pose.base = PoseSpec::Base::vertices;
  last.pose.vertices = {{2, 6}, {30, 2}, {24, 30}, {8, 20}};
  scene.timeline.keys = {first, last};
  scene.timeline.frames = {1, 2, 3};
  scene.output.path = dir.file("out.####.png");
  return scene;
}

TEST(ApiShot, PreparesThroughTheCacheAndRendersTheSequence) {
  const testing::TempDir dir;
  const Scene scene = file_scene(dir);
  const PrepareOptions cached{.cache_dir = dir.file("cache")};
  const Shot shot = prepare(scene, cached);
  EXPECT_TRUE(shot.report().cache_used);
  EXPECT_EQ(shot.report().cache_lookup, CacheLookup::missing);
  EXPECT_TRUE(shot.report().cache_stored);
  int done = 0;
  SequenceOptions options;
  options.on_frame_done = [&](const FrameDone& frame) {
    ++done;
    EXPECT_EQ(frame.done, done);
    EXPECT_EQ(frame.total, 3);
  };
  const SequenceReport report = render_sequence(shot, shot.frames(), scene.output.path, options);
  EXPECT_FALSE(report.cancelled);
  EXPECT_EQ(report.rendered, 3);
  EXPECT_EQ(done, 3);
  for (const char* f : {"out.0001.png", "out.0002.png", "out.0003.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  }
  // A second preparation finds the cache entry, and renders the same frames over them.
  const Shot again = prepare(scene, cached);
  EXPECT_EQ(again.report().cache_lookup, CacheLookup::hit);
  options.existing = ExistingFiles::overwrite;
  options.on_frame_done = nullptr;
  EXPECT_EQ(render_sequence(again, again.frames(), scene.output.path, options).rendered, 3);
}

TEST(ApiShot, ReportsWhereThePreparationAndFrameTimeWent) {
  const testing::TempDir dir;
  const Scene scene = file_scene(dir);
  const PrepareOptions cached{.cache_dir = dir.file("cache")};
  const Shot built = prepare(scene, cached);
  const PrepareReport& first = built.report();
  EXPECT_GT(first.times.read, 0.0);
  EXPECT_GT(first.times.mesh, 0.0);
  EXPECT_GT(first.times.coordinates, 0.0);
  EXPECT_GT(first.times.cache_load, 0.0);  // the lookup that missed
  EXPECT_GT(first.times.cache_store, 0.0);
  EXPECT_LE(first.times.total(), first.seconds);
  EXPECT_NEAR(first.times.total() + first.other_seconds(), first.seconds, 1e-12);
  const SequenceReport frames = render_sequence(built, built.frames(), scene.output.path);
  EXPECT_GT(frames.render_seconds, 0.0);
  EXPECT_GT(frames.encode_seconds, 0.0);
  // From the cache: nothing is meshed or solved.
  const Shot loaded = prepare(scene, cached);
  const PrepareReport& hit = loaded.report();
  EXPECT_EQ(hit.cache_lookup, CacheLookup::hit);
  EXPECT_EQ(hit.times.mesh, 0.0);
  EXPECT_EQ(hit.times.coordinates, 0.0);
  EXPECT_EQ(hit.times.cache_store, 0.0);
  EXPECT_GT(hit.times.cache_load, 0.0);
  EXPECT_NEAR(hit.times.total() + hit.other_seconds(), hit.seconds, 1e-12);
}

TEST(ApiShot, ExistingOutputsAreFoundBeforePreparingAndRefusedBeforeAnyFrame) {
  const testing::TempDir dir;
  Scene scene = file_scene(dir);
  const std::string pattern = dir.file("f.#.png");
  write_frame(testing::pattern_image(4, 4), dir.file("f.2.png"));
  // Found without the scene's image: a caller refuses before anything is prepared.
  EXPECT_EQ(existing_outputs(pattern, {1, 2, 3}), std::vector<std::string>{dir.file("f.2.png")});
  const Shot shot = prepare(scene);
  try {
    render_sequence(shot, {1, 2, 3}, pattern);
    FAIL() << "expected ExistingOutputsError";
  } catch (const ExistingOutputsError& e) {
    EXPECT_EQ(e.existing, std::vector<std::string>{dir.file("f.2.png")});
    EXPECT_EQ(e.frame_count, 3u);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("f.1.png")));
}

TEST(ApiShot, ACancelBeforeTheFramesWritesNothing) {
  const testing::TempDir dir;
  const Scene scene = file_scene(dir);
  const Shot shot = prepare(scene);
  const std::atomic<bool> cancel{true};
  SequenceOptions options;
  options.cancel = &cancel;
  const SequenceReport report = render_sequence(shot, {1, 2}, scene.output.path, options);
  EXPECT_TRUE(report.cancelled);
  EXPECT_EQ(report.rendered, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.0001.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.0002.png")));
}

TEST(ApiShot, VerifyMeasuresTheMapError) {
  const FrameVerification v = verify(prepare(load_scene(kStar)), 24);
  EXPECT_GT(v.pixels, 1000u);
  EXPECT_LT(v.max_px, 0.1);
  EXPECT_LE(v.median_px, v.max_px);
}

TEST(ApiShot, VerifyMeasuresEachLayersMapWhereTheFramePlacesIt) {
  const Shot shot =
      prepare(load_scene(std::string(MORPHOX_SOURCE_DIR) + "/examples/08_shot/scene.yaml"));
  for (const std::string& name : shot.layers()) {
    const FrameVerification v = verify(shot, 20, name);
    EXPECT_GT(v.pixels, 500u) << name;
    EXPECT_LT(v.max_px, 0.1) << name;
  }
  EXPECT_THROW(verify(shot, 20), std::invalid_argument);
  EXPECT_THROW(verify(shot, 20, "leg"), std::invalid_argument);
  EXPECT_THROW(verify(prepare(load_scene(kStar)), 20, "body"), std::invalid_argument);
}

}  // namespace
}  // namespace morphox

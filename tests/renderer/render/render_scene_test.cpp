#include "renderer/render/render_scene.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "renderer/image/image_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

// A two-key scene whose source image is written into `dir`.
Scene file_scene(const TempDir& dir) {
  Scene scene = testing::make_scene({{4, 4}, {28, 6}, {26, 26}, {6, 22}}, Exterior::clear);
  scene.image = dir.file("source.png");
  write_frame(scene.image, testing::pattern_image(32, 32), {});
  Key first, last;
  last.frame = 3;
  last.pose.base = PoseSpec::Base::vertices;
  last.pose.vertices = {{2, 6}, {30, 2}, {24, 30}, {8, 20}};
  scene.timeline.keys = {first, last};
  scene.timeline.frames = {1, 2, 3};
  scene.output.path = dir.file("out.####.png");
  return scene;
}

// Frames 1-3 of file_scene, through a coordinate cache in `dir`.
RenderJob cached_job(const TempDir& dir) {
  RenderJob job;
  job.frames = {1, 2, 3};
  job.cache_dir = dir.file("cache");
  return job;
}

TEST(RenderScene, PreparesRendersAndReports) {
  TempDir dir;
  const Scene scene = file_scene(dir);
  RenderJob job = cached_job(dir);
  int preparing = 0, prepared = 0, done = 0;
  job.on_preparing = [&] { ++preparing; };
  job.on_prepared = [&](const PrepareReport& report) {
    ++prepared;
    EXPECT_TRUE(report.cache_used);
    EXPECT_EQ(report.cache_lookup, CacheLookup::missing);
    EXPECT_TRUE(report.cache_stored);
  };
  job.on_frame_done = [&](const FrameDone& frame) {
    ++done;
    EXPECT_EQ(frame.total, 3);
  };
  const RenderSceneReport report = render_scene(scene, job);
  EXPECT_EQ(report.output_pattern, scene.output.path);  // empty job pattern: the scene's
  EXPECT_TRUE(report.frames_started);
  EXPECT_FALSE(report.cancelled);
  EXPECT_EQ(report.frames.rendered, 3);
  EXPECT_EQ(preparing, 1);
  EXPECT_EQ(prepared, 1);
  EXPECT_EQ(done, 3);
  for (const char* f : {"out.0001.png", "out.0002.png", "out.0003.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  }
  // A rerun finds the cache entry.
  job.existing = ExistingFiles::overwrite;
  job.on_prepared = [](const PrepareReport& report) {
    EXPECT_EQ(report.cache_lookup, CacheLookup::hit);
  };
  EXPECT_EQ(render_scene(scene, job).frames.rendered, 3);
}

TEST(RenderScene, ReportsWhereThePreparationAndFrameTimeWent) {
  TempDir dir;
  const Scene scene = file_scene(dir);
  RenderJob job = cached_job(dir);
  const RenderSceneReport built = render_scene(scene, job);
  const PrepareReport& first = built.prepare;
  EXPECT_GT(first.times.read, 0.0);
  EXPECT_GT(first.times.mesh, 0.0);
  EXPECT_GT(first.times.coordinates, 0.0);
  EXPECT_GT(first.times.cache_load, 0.0);  // the lookup that missed
  EXPECT_GT(first.times.cache_store, 0.0);
  EXPECT_LE(first.times.total(), first.seconds);
  EXPECT_NEAR(first.times.total() + first.other_seconds(), first.seconds, 1e-12);
  EXPECT_GT(built.frames.render_seconds, 0.0);
  EXPECT_GT(built.frames.encode_seconds, 0.0);
  // From the cache: nothing is meshed or solved.
  job.existing = ExistingFiles::overwrite;
  const PrepareReport hit = render_scene(scene, job).prepare;
  EXPECT_EQ(hit.cache_lookup, CacheLookup::hit);
  EXPECT_EQ(hit.times.mesh, 0.0);
  EXPECT_EQ(hit.times.coordinates, 0.0);
  EXPECT_EQ(hit.times.cache_store, 0.0);
  EXPECT_GT(hit.times.cache_load, 0.0);
  EXPECT_NEAR(hit.times.total() + hit.other_seconds(), hit.seconds, 1e-12);
}

TEST(RenderScene, RefusesExistingOutputsBeforePreparing) {
  TempDir dir;
  Scene scene = file_scene(dir);
  RenderJob job;
  job.frames = {1, 2, 3};
  job.output_pattern = dir.file("f.#.png");
  write_frame(dir.file("f.2.png"), testing::pattern_image(4, 4), {});
  scene.image = dir.file("missing.png");  // preparing would throw SceneError
  bool preparing = false;
  job.on_preparing = [&] { preparing = true; };
  try {
    render_scene(scene, job);
    FAIL() << "expected ExistingOutputsError";
  } catch (const ExistingOutputsError& e) {
    EXPECT_EQ(e.existing, std::vector<std::string>{dir.file("f.2.png")});
    EXPECT_EQ(e.frame_count, 3u);
  }
  EXPECT_FALSE(preparing);
  EXPECT_FALSE(std::filesystem::exists(dir.file("f.1.png")));
}

TEST(RenderScene, CancelBeforeTheFramesWritesNothing) {
  TempDir dir;
  const Scene scene = file_scene(dir);
  std::atomic<bool> cancel{false};
  RenderJob job;
  job.frames = {1, 2};
  job.cancel = &cancel;
  job.on_prepared = [&](const PrepareReport&) { cancel = true; };
  const RenderSceneReport report = render_scene(scene, job);
  EXPECT_TRUE(report.cancelled);
  EXPECT_FALSE(report.frames_started);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.0001.png")));
}

TEST(RenderScene, OutputPatternIsTheRequestedOneOrTheScenes) {
  Scene scene;
  scene.output.path = "scene.#.png";
  EXPECT_EQ(output_pattern_for(scene, ""), "scene.#.png");
  EXPECT_EQ(output_pattern_for(scene, "given.#.exr"), "given.#.exr");
}

}  // namespace
}  // namespace morphox

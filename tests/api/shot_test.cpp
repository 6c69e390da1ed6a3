// prepare / Shot / render_sequence (include/morphox/shot.h): a Shot renders what its sequence
// writes, from any thread count, and reports its phases and cancellation.
#include "morphox/shot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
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

TEST(ApiShot, VerifyMeasuresTheMapError) {
  const FrameVerification v = verify(prepare(load_scene(kStar)), 24);
  EXPECT_GT(v.pixels, 1000u);
  EXPECT_LT(v.max_px, 0.1);
  EXPECT_LE(v.median_px, v.max_px);
}

}  // namespace
}  // namespace morphox

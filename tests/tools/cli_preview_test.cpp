// End-to-end: `morphox preview` contact sheets, GIFs and videos (through ffmpeg, and its
// clear error when ffmpeg is missing).

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/geometry.h"
#include "core/polygon.h"
#include "renderer/image/image_io.h"
#include "renderer/overlay/overlay.h"
#include "renderer/render/prepare.h"
#include "renderer/render/render_pose.h"
#include "renderer/trace/traced_scene.h"
#include "scene/scene_io.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/tools/cli_support.h"

namespace morphox::testing {
namespace {

// A 72 × 64 blob with a traced cage, 12 frames at 12 fps.
std::string write_scene(const TempDir& dir) {
  write_frame(dir.file("shape.png"), alpha_image(72, 64, blob(36, 32, 18)), {});
  std::ofstream(dir.file("scene.yaml"))
      << "morphox: 1\nimage: shape.png\ncage: {trace: {vertices: 10}}\n"
         "coordinates: {exterior: clear}\n"
         "timeline: {fps: 12, keys: [{frame: 1, pose: rest}, "
         "{frame: 12, pose: {scale: {by: [1.2, 0.8]}}}]}\n"
         "output: {path: out/f.#.png}\n";
  return dir.file("scene.yaml");
}

int subimages(const std::string& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return -1;
  width = in->spec().width;
  height = in->spec().height;
  int n = 0;
  while (in->seek_subimage(n, 0)) ++n;
  return n;
}

TEST(CliPreview, ContactSheetOfTwelveEvenlySpacedFrames) {
  TempDir dir;
  const std::string scene = write_scene(dir);
  const CommandResult r = run_cli(
      "preview " + scene + " -o " + dir.file("sheet.png") + " --scale 0.5 --progress lines", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frame 12 (12 of 12)"), std::string::npos) << r.out;  // progress
  const ImageSize size = read_image_size(dir.file("sheet.png"));
  EXPECT_EQ(size.width, 4 * 36 + 5 * 4);  // 4 columns of 36 px tiles, 4 px gaps
  EXPECT_EQ(size.height, 3 * 32 + 4 * 4);
  const CommandResult some = run_cli(
      "preview " + scene + " -o " + dir.file("two.jpg") + " --frames 1,12 --overlay cage --onion 2",
      dir);
  ASSERT_EQ(some.exit_code, 0) << some.err;
  int w = 0, h = 0;
  ASSERT_EQ(subimages(dir.file("two.jpg"), w, h), 1);
  EXPECT_EQ(w, 2 * 72 + 3 * 4);  // unscaled: fits 1280 px
}

TEST(CliPreview, GifHasEveryFrameAtTheScenesRate) {
  TempDir dir;
  const std::string scene = write_scene(dir);
  const CommandResult r =
      run_cli("preview " + scene + " -o " + dir.file("a.gif") + " --overlay mesh", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int w = 0, h = 0;
  EXPECT_EQ(subimages(dir.file("a.gif"), w, h), 12);
  EXPECT_EQ(w, 72);
  EXPECT_EQ(h, 64);
  // 12 fps: 8 1/3 hundredths a frame, so delays of 8 and 9 that add up to 1 s.
  std::vector<int> delays;
  auto in = OIIO::ImageInput::open(dir.file("a.gif"));
  ASSERT_TRUE(in);
  for (int n = 0; in->seek_subimage(n, 0); ++n) {
    const OIIO::ParamValue* p = in->spec().find_attribute("FramesPerSecond", OIIO::TypeRational);
    ASSERT_NE(p, nullptr);
    const int* rate = static_cast<const int*>(p->data());
    delays.push_back(int(std::lround(100.0 * rate[1] / rate[0])));
  }
  EXPECT_EQ(delays, (std::vector<int>{8, 9, 8, 8, 9, 8, 8, 9, 8, 8, 9, 8}));
  const CommandResult scaled =
      run_cli("preview " + scene + " -o " + dir.file("b.gif") + " --frames 1-4 --scale 2", dir);
  ASSERT_EQ(scaled.exit_code, 0) << scaled.err;
  EXPECT_EQ(subimages(dir.file("b.gif"), w, h), 4);
  EXPECT_EQ(w, 144);
}

// The largest channel difference of pixel (x, y).
double pixel_difference(const Image& a, const Image& b, int x, int y) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(a.at(x, y)[c] - b.at(x, y)[c])));
  return d;
}

// `--overlay mesh` draws the render mesh's edges: on a one-frame sheet at the rest pose,
// against the same sheet without an overlay, the pixel at the middle of every mesh edge
// changes and no pixel farther than 2 px from every edge (cage edges included) does.
TEST(CliPreview, MeshOverlayDrawsTheMeshEdgesAndNothingElse) {
  TempDir dir;
  const std::string scene = write_scene(dir);
  const std::string args = " --frames 1 --scale 2 --progress none";
  for (const std::string overlay : {"none", "mesh"}) {
    const CommandResult r = run_cli(
        "preview " + scene + " -o " + dir.file(overlay + ".png") + args + " --overlay " + overlay,
        dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const Image plain = read_source_image(dir.file("none.png"));
  const Image meshed = read_source_image(dir.file("mesh.png"));
  ASSERT_EQ(plain.width(), 144 + 2 * 4);  // one 144 × 128 tile, 4 px gaps
  ASSERT_EQ(meshed.width(), plain.width());

  SceneLoadResult loaded = load_scene_file(scene);
  ASSERT_TRUE(loaded.ok());
  ASSERT_TRUE(resolve_traced_cage(loaded.scene).empty());
  const PreparedScene prepared = prepare_scene(loaded.scene);
  const std::vector<Vec2> canvas = deformed_canvas_vertices(prepared, prepared.timeline.pose_at(1));
  std::vector<std::array<Vec2, 2>> edges;  // in sheet pixels
  const Vec2 tile{4, 4};
  for (const auto& t : prepared.mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      edges.push_back({tile + 2.0 * canvas[t[k]], tile + 2.0 * canvas[t[(k + 1) % 3]]});
    }
  }
  ASSERT_GT(edges.size(), 30u);
  const std::array<int, 2> frame_label = label_size("1", 1);  // the sheet's frame number
  auto under_label = [&](int x, int y) {
    return x < tile.x + frame_label[0] && y < tile.y + frame_label[1];
  };
  int midpoints = 0;
  for (const auto& [a, b] : edges) {
    const Vec2 m = 0.5 * (a + b);
    const bool in_tile = m.x > tile.x + 1 && m.y > tile.y + 1 && m.x < tile.x + 143 &&
                         m.y < tile.y + 127;  // edges along the canvas border are clipped
    if (length(b - a) < 2.0 || !in_tile || under_label(int(m.x), int(m.y))) continue;
    ++midpoints;
    EXPECT_GT(pixel_difference(plain, meshed, int(m.x), int(m.y)), 0.02)
        << "edge " << a.x << "," << a.y << " - " << b.x << "," << b.y;
  }
  EXPECT_GT(midpoints, 30);
  int far = 0, far_inside = 0;
  for (int y = 0; y < plain.height(); ++y) {
    for (int x = 0; x < plain.width(); ++x) {
      const Vec2 centre{x + 0.5, y + 0.5};
      double nearest = 1e300;
      for (const auto& [a, b] : edges)
        nearest = std::min(nearest, distance_to_segment(centre, a, b));
      if (nearest <= 2.0) continue;
      ++far;
      far_inside += point_in_polygon(prepared.timeline.pose_at(1), 0.5 * (centre - tile));
      ASSERT_LE(pixel_difference(plain, meshed, x, y), 1e-6) << x << "," << y;
    }
  }
  EXPECT_GT(far, 1000);
  EXPECT_GT(far_inside, 20);  // inside the cage too, between the mesh's edges
}

bool have_ffmpeg() {
  return std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
}

TEST(CliPreview, VideoThroughFfmpeg) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (tools/setup.sh installs it)";
  TempDir dir;
  const std::string scene = write_scene(dir);
  for (const std::string ext : {"mp4", "webm"}) {
    const std::string out = dir.file("a." + ext);
    const CommandResult r = run_cli("preview " + scene + " -o " + out, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string probe = dir.file("probe.txt");
    ASSERT_EQ(std::system(("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                           "stream=nb_read_frames,width,height -of csv=p=0 " +
                           out + " > " + probe)
                              .c_str()),
              0);
    EXPECT_EQ(slurp(probe), "72,64,12\n") << ext;
  }
  // Nothing but the outputs is left behind: the frames went through the pipe.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    files += entry.path().extension() != ".txt";
  }
  EXPECT_EQ(files, 4);  // shape.png, scene.yaml, a.mp4, a.webm
}

TEST(CliPreview, WithoutFfmpegAClearErrorAndNoFile) {
  TempDir dir;
  const std::string scene = write_scene(dir);
  CommandResult r = run_cli("preview " + scene + " -o " + dir.file("a.mp4"), dir, "",
                            "env PATH=" + dir.path().string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the ffmpeg program is needed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not installed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.mp4")));
  r = run_cli("preview " + scene + " -o " + dir.file("a.mov"), dir, "",
              "MORPHOX_FFMPEG=/no/such/ffmpeg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'/no/such/ffmpeg'"), std::string::npos) << r.err;
}

TEST(CliPreview, MovThroughFfmpeg) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (tools/setup.sh installs it)";
  TempDir dir;
  const std::string scene = write_scene(dir);
  const std::string out = dir.file("a.mov");
  const CommandResult r = run_cli("preview " + scene + " -o " + out + " --frames 2-9", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string probe = dir.file("probe.txt");
  ASSERT_EQ(std::system(("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                         "stream=codec_name,width,height,r_frame_rate,nb_read_frames:format="
                         "format_name -of default=nw=1 " +
                         out + " > " + probe)
                            .c_str()),
            0);
  const std::string info = slurp(probe);
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  EXPECT_NE(info.find("width=72\nheight=64"), std::string::npos) << info;
  EXPECT_NE(info.find("r_frame_rate=12/1"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=8"), std::string::npos) << info;
  EXPECT_NE(info.find("format_name=mov,mp4"), std::string::npos) << info;
}

// A 1280 × 720 source with a cage around most of it: preview frames take long enough that a
// preview of many of them is still running when the signal arrives.
std::string heavy_scene(const TempDir& dir) {
  write_frame(dir.file("big.png"), pattern_image(1280, 720), {});
  std::ofstream(dir.file("heavy.yaml"))
      << "morphox: 1\nimage: big.png\n"
         "cage: [[60, 60], [640, 40], [1220, 60], [1240, 360], [1220, 660], [640, 680],\n"
         "       [60, 660], [40, 360]]\n"
         "coordinates: {method: mean-value, exterior: deform}\n"
         "timeline:\n  frames: 1-300\n  keys:\n    - {frame: 1, pose: rest}\n"
         "    - {frame: 300, pose: {from: rest, rotate: {degrees: 40}}}\n"
         "output: {path: out/h.####.png}\n";
  return dir.file("heavy.yaml");
}

// Runs `morphox ARGS…`, sends `signal` once it reports its first frame, and returns its exit
// code (-1 if it did not exit normally).
int interrupted_after_first_frame(const std::vector<std::string>& args, int signal) {
  int out_fd = -1;
  const pid_t pid = spawn_cli(args, out_fd);
  if (pid <= 0) return -1;
  std::string out;
  read_output(out_fd, out, true);
  ::kill(pid, signal);
  read_output(out_fd, out, false);
  ::close(out_fd);
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

TEST(CliPreview, InterruptedPreviewLeavesNoPartialFile) {
  TempDir dir;
  const std::string scene = heavy_scene(dir);
  const std::vector<std::string> before = files_in(dir.path());
  std::vector<std::pair<std::string, int>> cases = {{"a.gif", SIGTERM}, {"a.png", SIGINT}};
  if (have_ffmpeg()) cases.push_back({"a.mov", SIGTERM});
  for (const auto& [name, signal] : cases) {
    const int code = interrupted_after_first_frame(
        {"preview", scene, "-o", dir.file(name), "--progress", "lines", "--threads", "2"}, signal);
    EXPECT_EQ(code, signal == SIGINT ? 130 : 143) << name;
    // Neither the preview nor a temp file of it (nor ffmpeg's) is left.
    EXPECT_EQ(files_in(dir.path()), before) << name;
  }
}

TEST(CliPreview, BadRequestsExitTwo) {
  TempDir dir;
  const std::string scene = write_scene(dir);
  EXPECT_EQ(run_cli("preview " + scene + " -o " + dir.file("a.exr"), dir).exit_code, 2);
  EXPECT_EQ(
      run_cli("preview " + scene + " -o " + dir.file("a.gif") + " --overlay cages", dir).exit_code,
      2);
  EXPECT_EQ(run_cli("preview " + scene + " -o " + dir.file("a.gif") + " --frames x", dir).exit_code,
            2);
}

}  // namespace
}  // namespace morphox::testing

// examples/07_traced end to end: its traced scene renders through the code `morphox render`
// uses, the rest poses reproduce creature.png, and the README's commands work as written
// (with outputs in a temp folder instead of the example's out/).

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "renderer/trace/traced_scene.h"
#include "scene/scene_io.h"
#include "tests/tools/cli_support.h"

namespace morphox::testing {
namespace {

namespace OIIO = OIIO_NAMESPACE;

const std::string kExample = std::string(MORPHOX_SOURCE_DIR) + "/examples/07_traced";

// The 8-bit RGBA values of a PNG as stored.
std::vector<unsigned char> png_bytes(const std::string& path, int& width, int& height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  width = in->spec().width;
  height = in->spec().height;
  std::vector<unsigned char> bytes(std::size_t(width) * height * in->spec().nchannels);
  if (!in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::UINT8, bytes.data())) {
    return {};
  }
  return bytes;
}

TEST(TracedExample, SceneTracesItsVerticesAndRestPosesShowTheImage) {
  SceneLoadResult loaded = load_scene_file(kExample + "/scene.yaml");
  ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.errors[0]);
  Scene& scene = loaded.scene;
  ASSERT_TRUE(scene.cage_trace);
  ASSERT_TRUE(scene.cage_trace->vertices);
  const std::vector<Diagnostic> errors = resolve_traced_cage(scene);
  ASSERT_TRUE(errors.empty()) << format_diagnostic(errors[0]);
  EXPECT_EQ(int(scene.cage.size()), *scene.cage_trace->vertices);

  const PreparedScene prepared = prepare_scene(scene);
  const Image source = read_source_image(kExample + "/creature.png");
  for (const double rest_frame : {1.0, 24.0, 48.0}) {  // the scene's rest keys
    const Image frame = render_frame(prepared, rest_frame);
    ASSERT_EQ(frame.width(), source.width());
    ASSERT_EQ(frame.height(), source.height());
    EXPECT_LE(max_abs_difference(frame, source), 1e-6) << "frame " << rest_frame;
  }
  // The squash of frame 10 moves the drawing: it is no longer the source.
  EXPECT_GT(max_abs_difference(render_frame(prepared, 10.0), source), 0.1);
}

// The README's commands, one test per step (each traces the cage again: ≈ 1.5 s apiece).
TEST(TracedExample, ReadmeCageAndCheck) {
  TempDir dir;
  CommandResult r = run_cli(
      "cage " + kExample + "/creature.png --vertices 24 --preview " + dir.file("cage.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A comment line, then "x y" per vertex; the summary names the minimum edge (half the
  // tolerance found, 7.3271484375 px).
  EXPECT_EQ(lines_of(r.out).size(), 25u) << r.out;
  EXPECT_NE(r.err.find("none can be under 3.66357421875 px"), std::string::npos) << r.err;
  EXPECT_GE(read_image_size(dir.file("cage.png")).width, 320);
  r = run_cli("check " + kExample + "/scene.yaml", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

TEST(TracedExample, ReadmeRenderShowsTheImageAtRest) {
  // `render --overwrite` as the README has it, into the temp folder, on two rest keys and a
  // squash (the whole sequence is the same code 48 times).
  TempDir dir;
  const CommandResult r = run_cli("render " + kExample + "/scene.yaml --overwrite -q --frames " +
                                      "1,10,24 -o " + dir.file("out/creature.####.png"),
                                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int w = 0, h = 0, sw = 0, sh = 0;
  const std::vector<unsigned char> source = png_bytes(kExample + "/creature.png", sw, sh);
  ASSERT_FALSE(source.empty());
  for (const std::string rest : {"0001", "0024"}) {
    EXPECT_EQ(png_bytes(dir.file("out/creature." + rest + ".png"), w, h), source) << rest;
  }
  EXPECT_NE(png_bytes(dir.file("out/creature.0010.png"), w, h), source);
  EXPECT_EQ(w, sw);
  EXPECT_EQ(h, sh);
}

TEST(TracedExample, ReadmePreviews) {
  // The README's previews with their options, on a few frames (the full sequence is the same
  // code per frame, and an animated GIF of all 48 takes ≈ 7 s).
  TempDir dir;
  const std::string scene = kExample + "/scene.yaml";
  CommandResult r = run_cli(
      "preview " + scene + " -o " + dir.file("creature.gif") + " --overlay cage --frames 1-6", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto gif = OIIO::ImageInput::open(dir.file("creature.gif"));
  ASSERT_TRUE(gif);
  EXPECT_EQ(gif->spec().width, 320);
  int subimages = 0;
  while (gif->seek_subimage(subimages, 0)) ++subimages;
  EXPECT_EQ(subimages, 6);
  r = run_cli("preview " + scene + " -o " + dir.file("creature.png") + " --frames 1,10,18,36", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Four 315 px tiles and their gaps fit 1280 px.
  EXPECT_NE(r.err.find("preview of 4 frame(s), 315x315 tiles"), std::string::npos) << r.err;
}

TEST(TracedExample, ReadmeVideoPreview) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ffmpeg is not installed (tools/setup.sh installs it)";
  }
  TempDir dir;
  const CommandResult r = run_cli("preview " + kExample + "/scene.yaml -o " +
                                      dir.file("creature.mp4") + " --onion 3 --frames 1-6",
                                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("preview of 6 frame(s), 320x320, written to"), std::string::npos) << r.err;
}

TEST(TracedExample, ReadmeInitRendersAsWritten) {
  TempDir dir;
  CommandResult r =
      run_cli("init " + kExample + "/creature.png -o " + dir.file("start/scene.yaml"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("render " + dir.file("start/scene.yaml") + " -q --frames 1,24", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(dir.path() / "start" / "out").size(), 2u);
}

}  // namespace
}  // namespace morphox::testing

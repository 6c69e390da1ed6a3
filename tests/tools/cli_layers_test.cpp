// Scenes with layers at the command line: `check` (and `check --json`) lists each layer with
// its image, cage, method, parent and offset; `render` renders the shot (or `--layer NAME`
// alone); the commands that read a single image's cage refuse them at `layers` (exit 2).
// `canvas: {size: fit}` is fitted by check and render.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "renderer/image/image_io.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

using testing::CommandResult;
using testing::TempDir;

// A plate without a cage, a body with a traced cage (of an opaque image: its rectangle) and an
// arm with an explicit one, keyed offset and a parent.
std::string layered_scene(const TempDir& dir) {
  write_frame(dir.file("src.png"), testing::pattern_image(32, 24), {});
  std::ofstream(dir.file("shot.yaml"))
      << "morphox: 1\n"
         "canvas: {size: [200, 100]}\n"
         "layers:\n"
         "  - name: plate\n"
         "    image: src.png\n"
         "  - name: body\n"
         "    image: src.png\n"
         "    offset: [70, 24]\n"
         "    cage: {trace: {margin: 2}}\n"
         "    coordinates: {method: harmonic}\n"
         "  - name: arm\n"
         "    image: src.png\n"
         "    offset: [{frame: 1, value: [90, 40]}, {frame: 10, value: [91, 38]}]\n"
         "    cage: [[0, 0], [20, 0], [20, 10]]\n"
         "    parent: body\n"
         "    keys: [{frame: 1, pose: rest}, {frame: 5, pose: {translate: [1, 0]}}]\n"
         "order: [{frame: 1, layers: [plate, arm, body]}]\n"
         "output: {path: out/f.####.exr}\n";
  return dir.file("shot.yaml");
}

TEST(CliLayers, CheckListsEveryLayer) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult r = testing::run_cli("check " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(scene + ": ok\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("canvas:      200x100\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("timeline:    10 frame(s) 1..10"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("    plate: " + dir.file("src.png") + ", no cage, offset [0, 0]\n"),
            std::string::npos)
      << r.out;
  // The traced cage of the opaque 32 × 24 rectangle: its corners, each cut by the margin.
  EXPECT_NE(r.out.find("    body: " + dir.file("src.png") +
                       ", traced 8-vertex cage, harmonic, 0 key(s), offset [70, 24]\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("    arm: " + dir.file("src.png") +
                       ", 3-vertex cage, mean-value, 2 key(s), parent body, offset keyed (2 "
                       "keys)\n"),
            std::string::npos)
      << r.out;
}

TEST(CliLayers, CheckJsonListsEveryLayer) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult r = testing::run_cli("check --json " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"canvas\": {\"width\": 200, \"height\": 100"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"plate\", \"image\": \"" + dir.file("src.png") +
                       "\", \"layer\": null, \"image_colorspace\": \"\", \"cage\": {\"kind\": "
                       "\"none\", "
                       "\"vertices\": 0, \"points\": []}, \"coordinates\": null"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"cage\": {\"kind\": \"traced\", \"vertices\": 8"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"coordinates\": {\"method\": \"harmonic\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"offset\": [70, 24]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"keys\": [1, 5], \"offset\": [{\"frame\": 1, \"value\": [90, 40]}, "
                       "{\"frame\": 10, \"value\": [91, 38]}], \"opacity\": 1, \"visible\": true, "
                       "\"parent\": \"body\"}"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"order\": [{\"frame\": 1, \"layers\": [\"plate\", \"arm\", \"body\"]}]"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"renderable\": true"), std::string::npos) << r.out;
}

TEST(CliLayers, RenderWritesTheShotAndTheCommandsThatReadOneCageRefuseIt) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult render = testing::run_cli("render -q " + scene, dir);
  EXPECT_EQ(render.exit_code, 0) << render.err;
  for (int frame = 1; frame <= 10; ++frame) {
    const std::string path =
        dir.file("out/f.00" + std::string(frame < 10 ? "0" : "") + std::to_string(frame) + ".exr");
    const Image image = read_image(path);
    EXPECT_EQ(image.width(), 200) << path;
    EXPECT_EQ(image.height(), 100) << path;
  }
  for (const std::string command : {"poses", "verify", "fields", "preview"}) {
    const CommandResult r = testing::run_cli(command + " " + scene +
                                                 (command == "fields"    ? " -o f.#.png"
                                                  : command == "verify"  ? " --frame 1"
                                                  : command == "preview" ? " -o p.png"
                                                                         : ""),
                                             dir);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find(scene + ":4:3: error: layers: "), std::string::npos) << command << r.err;
  }
}

TEST(CliLayers, RenderLayerRendersOneLayerAloneAndNamesTheLayersOtherwise) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult r = testing::run_cli("render -q --frames 3 --layer arm " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image arm = read_image(dir.file("out/f.0003.exr"));
  EXPECT_EQ(arm.at(2, 2)[3], 0.0f);  // the plate is not drawn: transparent there
  float peak = 0.0f;
  for (std::size_t k = 3; k < arm.pixels().size(); k += 4) peak = std::max(peak, arm.pixels()[k]);
  EXPECT_GT(peak, 0.5f);
  const CommandResult unknown = testing::run_cli("render --layer leg " + scene, dir);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err,
            "morphox: error: --layer leg: the scene has no layer of that name (its layers: "
            "plate, body, arm)\n");
}

TEST(CliLayers, CheckAndRenderFitTheCanvasToTheAnimation) {
  TempDir dir;
  write_frame(dir.file("src.png"), testing::pattern_image(32, 24), {});
  std::ofstream(dir.file("fit.yaml")) << "morphox: 1\n"
                                         "image: src.png\n"
                                         "cage: [[0, 0], [20, 0], [20, 10]]\n"
                                         "canvas: {size: fit, margin: 4}\n"
                                         "coordinates: {exterior: clear}\n"
                                         "timeline:\n"
                                         "  keys: [{frame: 1, pose: rest},\n"
                                         "         {frame: 3, pose: {translate: [-10, 0]}}]\n"
                                         "output: {path: out/f.#.png}\n";
  const CommandResult check = testing::run_cli("check " + dir.file("fit.yaml"), dir);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  // The triangle spans x 0..20 and moves to −10..10, y 0..10: 30 × 10 plus 4 on each side.
  EXPECT_NE(check.out.find("  canvas:      38x18 at [-14, -4] (fit, margin 4 px)\n"),
            std::string::npos)
      << check.out;
  const CommandResult render = testing::run_cli("render -q " + dir.file("fit.yaml"), dir);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Image last = read_image(dir.file("out/f.3.png"));
  EXPECT_EQ(last.width(), 38);
  EXPECT_EQ(last.height(), 18);
}

}  // namespace
}  // namespace morphox

// Scenes with layers at the command line: `check` (and `check --json`) lists each layer with
// its image, cage, method, parent and offset; the commands that would draw or read a single
// image's cage refuse them at `layers` (exit 2), and `render` refuses `canvas: {size: fit}` at
// canvas.size, until the renderer handles them.

#include <gtest/gtest.h>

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
  EXPECT_NE(r.out.find("ok (layered rendering is not available yet)"), std::string::npos) << r.out;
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
                       "\", \"image_colorspace\": \"\", \"cage\": {\"kind\": \"none\", "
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
  EXPECT_NE(r.out.find("\"renderable\": false"), std::string::npos) << r.out;
}

TEST(CliLayers, OtherCommandsRefuseLayersAtTheirKey) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult render = testing::run_cli("render " + scene, dir);
  EXPECT_EQ(render.exit_code, 2);
  EXPECT_EQ(render.err, scene +
                            ":4:3: error: layers: rendering a scene with layers is not available "
                            "yet (morphox check reads it)\n");
  for (const std::string command : {"poses", "verify", "fields"}) {
    const CommandResult r = testing::run_cli(command + " " + scene +
                                                 (command == "fields"   ? " -o f.#.png"
                                                  : command == "verify" ? " --frame 1"
                                                                        : ""),
                                             dir);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find(scene + ":4:3: error: layers: "), std::string::npos) << command << r.err;
  }
}

TEST(CliLayers, RenderRefusesAFittedCanvasAtItsSize) {
  TempDir dir;
  write_frame(dir.file("src.png"), testing::pattern_image(32, 24), {});
  std::ofstream(dir.file("fit.yaml")) << "morphox: 1\n"
                                         "image: src.png\n"
                                         "cage: [[0, 0], [20, 0], [20, 10]]\n"
                                         "canvas: {size: fit, margin: 4}\n"
                                         "output: {path: out/f.png}\n";
  for (const std::string command : {"check ", "render "}) {
    const CommandResult r = testing::run_cli(command + dir.file("fit.yaml"), dir);
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_EQ(r.err, dir.file("fit.yaml") +
                         ":4:16: error: canvas.size: 'fit' is not rendered yet; give the size as "
                         "[width, height]\n")
        << command;
  }
}

}  // namespace
}  // namespace morphox

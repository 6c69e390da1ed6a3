// Scenes with layers at the command line: `check` (and `check --json`) lists each layer with
// its image, cage, method, parent and offset; `render` renders the shot (or `--layer NAME`
// alone); `poses`, `verify` and `preview` read every layer (or `--layer NAME`); the commands
// that read a single image's cage (`fields`, `coords`) refuse them at `layers` (exit 2).
// `canvas: {size: fit}` is fitted by check and render.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
  for (const std::string command : {"fields", "coords"}) {
    const CommandResult r =
        testing::run_cli(command == "fields" ? "fields " + scene + " -o f.#.png"
                                             : "coords --method mean-value --scene " + scene,
                         dir);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find(scene + ":4:3: error: layers: "), std::string::npos) << command << r.err;
  }
}

// The numbers of a `poses` line after its first `skip` words.
std::vector<double> numbers_of(const std::string& line, int skip) {
  std::istringstream in(line);
  std::string word;
  for (int i = 0; i < skip; ++i) in >> word;
  std::vector<double> values;
  double v = 0.0;
  while (in >> v) values.push_back(v);
  return values;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CliLayers, PosesPrintEveryLayersCageOnTheCanvasOrOneWithLayer) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult all = testing::run_cli("poses --frames 1-2 " + scene, dir);
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const std::vector<std::string> lines = lines_of(all.out);
  // The traced body's rest cage, then each frame's layers in the list order, named.
  ASSERT_EQ(lines.size(), 7u) << all.out;
  EXPECT_TRUE(lines[0].starts_with("# traced rest cage of body: ")) << lines[0];
  EXPECT_EQ(lines[1], "plate 1 0 0 32 0 32 24 0 24");
  EXPECT_TRUE(lines[2].starts_with("body 1 ")) << lines[2];
  EXPECT_TRUE(lines[3].starts_with("arm 1 ")) << lines[3];
  EXPECT_TRUE(lines[4].starts_with("plate 2 ")) << lines[4];
  // The body (no keys) carries the arm by the identity: the arm's cage at its offset plus the
  // body's, in canvas pixels.
  const CommandResult arm = testing::run_cli("poses --layer arm --frames 1,5 " + scene, dir);
  ASSERT_EQ(arm.exit_code, 0) << arm.err;
  const std::vector<std::string> arm_lines = lines_of(arm.out);
  ASSERT_EQ(arm_lines.size(), 2u) << arm.out;
  const Vec2 at5 = Vec2{90, 40} + (4.0 / 9.0) * (Vec2{91, 38} - Vec2{90, 40});
  const std::vector<std::vector<double>> expected = {
      {160, 64, 180, 64, 180, 74},
      {at5.x + 71, at5.y + 24, at5.x + 91, at5.y + 24, at5.x + 91, at5.y + 34}};
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_TRUE(arm_lines[f].starts_with(f == 0 ? "1 " : "5 ")) << arm_lines[f];
    const std::vector<double> got = numbers_of(arm_lines[f], 1);
    ASSERT_EQ(got.size(), 6u) << arm_lines[f];
    for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(got[k], expected[f][k], 1e-9) << k;
  }
  const CommandResult unknown = testing::run_cli("poses --layer leg " + scene, dir);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--layer leg: the scene has no layer of that name"), std::string::npos)
      << unknown.err;
}

TEST(CliLayers, VerifyChecksEachLayerOrOneWithLayer) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult all = testing::run_cli("verify --frame 5 " + scene, dir);
  ASSERT_EQ(all.exit_code, 0) << all.err << all.out;
  const std::vector<std::string> lines = lines_of(all.out);
  ASSERT_EQ(lines.size(), 3u) << all.out;
  const char* names[] = {"plate", "body", "arm"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(lines[i].starts_with("layer " + std::string(names[i]) + ", frame 5: ")) << lines[i];
    EXPECT_TRUE(lines[i].ends_with(": ok")) << lines[i];
  }
  const CommandResult arm = testing::run_cli("verify --frame 5 --json --layer arm " + scene, dir);
  ASSERT_EQ(arm.exit_code, 0) << arm.err;
  EXPECT_TRUE(arm.out.starts_with("{\"layer\": \"arm\", \"frame\": 5, \"pixels\": ")) << arm.out;
  EXPECT_EQ(std::count(arm.out.begin(), arm.out.end(), '\n'), 1);
}

TEST(CliLayers, PreviewDrawsTheShotWithEveryLayersCage) {
  TempDir dir;
  const std::string scene = layered_scene(dir);
  const CommandResult plain =
      testing::run_cli("preview --frames 1,5 -o " + dir.file("plain.png") + " " + scene, dir);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CommandResult caged = testing::run_cli(
      "preview --frames 1,5 --overlay cage -o " + dir.file("caged.png") + " " + scene, dir);
  ASSERT_EQ(caged.exit_code, 0) << caged.err;
  const Image a = read_image(dir.file("plain.png"));
  const Image b = read_image(dir.file("caged.png"));
  ASSERT_EQ(a.width(), b.width());
  EXPECT_GT(testing::max_abs_difference(a, b), 0.1);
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

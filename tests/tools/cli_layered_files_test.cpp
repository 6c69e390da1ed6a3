// Layered image files at the command line: `morphox init FILE.psd|FILE.ora` writes a shot of
// one layer per layer of the file (names made valid and unique, `layer:` the file's name, the
// file's offsets, stacking order, opacity and visibility, a traced cage where there is
// something to trace, blend modes and masks reported), which `check` reads cleanly; a
// `layer:` the file does not have is located by `check`.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "morphox/load.h"
#include "renderer/image/image_io.h"
#include "tests/layered_files.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

using testing::CommandResult;
using testing::PsdTestLayer;
using testing::TempDir;

// Bottom first: a plate, a hidden half-transparent "Arm (left)", a fully transparent "rgba"
// layer (a reserved name, and nothing to trace), a multiplied shadow with a layer name that is
// also the plate's once made valid ("Plate!").
std::string write_psd(const TempDir& dir) {
  std::vector<PsdTestLayer> layers;
  layers.push_back(testing::psd_layer("Plate", 0, 0, 48, 32, {90, 90, 200, 255}, {0, 0, 48, 32}));
  layers.push_back(
      testing::psd_layer("Arm (left)", 20, 6, 16, 20, {200, 50, 50, 255}, {3, 3, 13, 17}));
  layers.back().opacity = 102;  // 0.4
  layers.back().hidden = true;
  layers.push_back(testing::psd_layer("rgba", 1, 2, 8, 8, {0, 0, 0, 0}, {0, 0, 8, 8}));
  layers.push_back(testing::psd_layer("Plate!", 4, 24, 40, 6, {0, 0, 0, 120}, {2, 1, 38, 5}));
  layers.back().blend = "mul ";
  const std::string path = dir.file("art.psd");
  std::ofstream(path, std::ios::binary) << testing::psd_file(48, 32, layers);
  return path;
}

TEST(CliLayeredFiles, InitWritesOneLayerPerLayerOfAPsd) {
  TempDir dir;
  write_psd(dir);
  std::filesystem::create_directories(dir.path() / "shot");
  const std::string scene = dir.file("shot/scene.yaml");
  CommandResult r = testing::run_cli("init " + dir.file("art.psd") + " -o " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + scene + " (4 layer(s) of " + dir.file("art.psd") +
                       ", 3 with a traced cage)"),
            std::string::npos)
      << r.err;
  // The blend mode is reported, not dropped.
  EXPECT_NE(
      r.err.find("warning: layer 'Plate!' of " + dir.file("art.psd") + " blends with 'multiply'"),
      std::string::npos)
      << r.err;
  const std::string text = testing::slurp(scene);
  EXPECT_NE(text.find("canvas: {size: [48, 32]}"), std::string::npos) << text;
  // In the file's order, back to front, with names made valid and unique.
  const std::size_t plate = text.find("  - name: Plate\n");
  const std::size_t arm = text.find("  - name: Arm_left\n");
  const std::size_t clear = text.find("  - name: layer_rgba\n");
  const std::size_t shadow = text.find("  - name: Plate_2   # blends with 'multiply'");
  ASSERT_NE(plate, std::string::npos) << text;
  ASSERT_NE(arm, std::string::npos) << text;
  ASSERT_NE(clear, std::string::npos) << text;
  ASSERT_NE(shadow, std::string::npos) << text;
  EXPECT_LT(plate, arm);
  EXPECT_LT(arm, clear);
  EXPECT_LT(clear, shadow);
  EXPECT_NE(text.find("    image: \"../art.psd\"\n    layer: \"Arm (left)\"\n"
                      "    offset: [20, 6]\n    opacity: 0.4\n    visible: false\n"
                      "    cage: {trace: {margin: 4, vertices: 16}}\n"),
            std::string::npos)
      << text;
  // Nothing visible in `rgba`: no cage.
  EXPECT_NE(text.find("    layer: \"rgba\"\n    offset: [1, 2]\n    opacity: 1\n"
                      "    visible: true\n    # no cage"),
            std::string::npos)
      << text;

  // It loads and checks cleanly, each layer picking its layer of the file.
  const Scene loaded = load_scene(scene);
  ASSERT_EQ(loaded.layers.size(), 4u);
  EXPECT_EQ(loaded.layers[1].image_layer, "Arm (left)");
  EXPECT_EQ(loaded.layers[1].offset.value.x, 20.0);
  EXPECT_DOUBLE_EQ(loaded.layers[1].opacity.value, 0.4);
  EXPECT_FALSE(loaded.layers[1].visible.value);
  EXPECT_EQ(loaded.layers[1].cage.size(), 16u);
  EXPECT_FALSE(loaded.layers[2].has_cage());
  r = testing::run_cli("check " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("    Arm_left: " + dir.file("art.psd") +
                       " (layer 'Arm (left)'), traced "
                       "16-vertex cage"),
            std::string::npos)
      << r.out;
  r = testing::run_cli("check --json " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"layer\": \"Arm (left)\""), std::string::npos) << r.out;
}

TEST(CliLayeredFiles, InitReadsAnOpenRasterStack) {
  TempDir dir;
  write_frame(dir.file("a.png"), testing::pattern_image(20, 10), {});
  write_frame(dir.file("b.png"), testing::pattern_image(8, 8), {});
  testing::write_ora(dir.file("art.ora"),
                     "<image w='64' h='40'><stack>"
                     "<layer name='top' src='data/b.png' x='30' y='12' opacity='0.25'/>"
                     "<layer name='back' src='data/a.png' visibility='hidden'/>"
                     "</stack></image>",
                     {{"data/a.png", testing::slurp(dir.file("a.png"))},
                      {"data/b.png", testing::slurp(dir.file("b.png"))}});
  const std::string scene = dir.file("scene.yaml");
  CommandResult r = testing::run_cli("init " + dir.file("art.ora") + " -o " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const std::string text = testing::slurp(scene);
  EXPECT_NE(text.find("canvas: {size: [64, 40]}"), std::string::npos) << text;
  const std::size_t back = text.find(
      "  - name: back\n    image: \"art.ora\"\n    layer: "
      "\"back\"\n    offset: [0, 0]\n    opacity: 1\n"
      "    visible: false\n");
  const std::size_t top = text.find(
      "  - name: top\n    image: \"art.ora\"\n    layer: "
      "\"top\"\n    offset: [30, 12]\n    opacity: 0.25\n"
      "    visible: true\n");
  ASSERT_NE(back, std::string::npos) << text;
  ASSERT_NE(top, std::string::npos) << text;
  EXPECT_LT(back, top);  // stack.xml lists the top first
  r = testing::run_cli("check " + scene, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CliLayeredFiles, InitRefusesNamesAFileGivesTwice) {
  TempDir dir;
  write_frame(dir.file("a.png"), testing::pattern_image(8, 8), {});
  testing::write_ora(dir.file("art.ora"),
                     "<image w='8' h='8'><stack><layer name='x' src='data/a.png'/>"
                     "<layer name='x' src='data/a.png'/></stack></image>",
                     {{"data/a.png", testing::slurp(dir.file("a.png"))}});
  const CommandResult r =
      testing::run_cli("init " + dir.file("art.ora") + " -o " + dir.file("s.yaml"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("2 layers are named 'x'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("s.yaml")));
}

TEST(CliLayeredFiles, CheckLocatesALayerTheFileDoesNotHave) {
  TempDir dir;
  write_psd(dir);
  std::ofstream(dir.file("shot.yaml")) << "morphox: 1\n"
                                          "canvas: {size: [48, 32]}\n"
                                          "layers:\n"
                                          "  - name: arm\n"
                                          "    image: art.psd\n"
                                          "    layer: Arm\n";
  const CommandResult r = testing::run_cli("check " + dir.file("shot.yaml"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shot.yaml:6:12: error: layers[0].layer: '" + dir.file("art.psd") +
                       "' has no layer named 'Arm' (its layers, back to front: 'Plate', "
                       "'Arm (left)', 'rgba', 'Plate!')"),
            std::string::npos)
      << r.err;
  // A single-image scene on an OpenRaster file: it has no single image.
  write_frame(dir.file("a.png"), testing::pattern_image(8, 8), {});
  testing::write_ora(dir.file("art.ora"),
                     "<image w='8' h='8'><stack><layer name='x' src='data/a.png'/></stack></image>",
                     {{"data/a.png", testing::slurp(dir.file("a.png"))}});
  std::ofstream(dir.file("flat.yaml")) << "morphox: 1\n"
                                          "image: art.ora\n"
                                          "cage: [[0, 0], [8, 0], [8, 8]]\n";
  const CommandResult flat = testing::run_cli("check " + dir.file("flat.yaml"), dir);
  EXPECT_EQ(flat.exit_code, 2);
  EXPECT_NE(flat.err.find("flat.yaml:2:8: error: cannot read image"), std::string::npos)
      << flat.err;
  EXPECT_NE(flat.err.find("is an OpenRaster file of layers"), std::string::npos) << flat.err;
}

}  // namespace
}  // namespace morphox

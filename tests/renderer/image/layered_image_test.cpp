// Layered image files: PSD layers (records read here, pixels through OpenImageIO's subimages)
// and OpenRaster layers (stack.xml and PNG entries), with their offsets, names, opacity,
// visibility and blend modes, and every way of picking a layer that is refused.

#include "renderer/image/layered_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "renderer/image/image_header.h"
#include "renderer/image/image_io.h"
#include "tests/layered_files.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::PsdTestLayer;
using testing::TempDir;

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

float srgb_to_linear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// A character of three layers and a group, bottom first: a plate filling the canvas, a
// group "Head" (opacity 50 %, hidden) holding an eye, and a multiplied shadow on top.
std::vector<PsdTestLayer> character_layers() {
  std::vector<PsdTestLayer> layers;
  layers.push_back(testing::psd_layer("Plate", 0, 0, 40, 30, {200, 100, 50, 255}, {0, 0, 40, 30}));
  PsdTestLayer start;  // the group's opening divider
  start.name = "</Layer group>";
  start.section = 3;
  layers.push_back(start);
  layers.push_back(testing::psd_layer("Auge", 12, 5, 9, 7, {10, 220, 30, 128}, {2, 1, 8, 6}));
  layers.back().unicode = u"Äuge";
  layers.back().opacity = 204;  // 0.8
  PsdTestLayer head;            // the group's closing record
  head.name = "Head";
  head.section = 1;
  head.opacity = 128;
  head.hidden = true;
  layers.push_back(head);
  layers.push_back(testing::psd_layer("Shadow", 3, 20, 30, 6, {0, 0, 0, 90}, {0, 0, 30, 6}));
  layers.back().blend = "mul ";
  layers.back().clipped = true;
  return layers;
}

std::string write_character_psd(const TempDir& dir) {
  const std::string path = dir.file("character.psd");
  write_bytes(path, testing::psd_file(40, 30, character_layers()));
  return path;
}

TEST(LayeredImage, PsdLayersBackToFrontWithOffsetsOpacityVisibilityAndBlend) {
  TempDir dir;
  const std::string path = write_character_psd(dir);
  EXPECT_EQ(layered_format(path), LayeredFormat::psd);
  const std::optional<LayeredImageInfo> info = read_image_layers(path);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->format, "PSD");
  EXPECT_EQ(info->width, 40);
  EXPECT_EQ(info->height, 30);
  ASSERT_EQ(info->layers.size(), 3u);  // the group's two records are not layers
  const ImageLayerInfo& plate = info->layers[0];
  EXPECT_EQ(plate.name, "Plate");
  EXPECT_EQ(plate.x, 0);
  EXPECT_EQ(plate.width, 40);
  EXPECT_EQ(plate.opacity, 1.0);
  EXPECT_TRUE(plate.visible);
  EXPECT_EQ(plate.blend, "normal");
  EXPECT_TRUE(plate.notes.empty());
  const ImageLayerInfo& eye = info->layers[1];
  EXPECT_EQ(eye.name, "Äuge");  // the Unicode name, not the Pascal one
  EXPECT_EQ(eye.x, 12);
  EXPECT_EQ(eye.y, 5);
  EXPECT_EQ(eye.width, 9);
  EXPECT_EQ(eye.height, 7);
  EXPECT_DOUBLE_EQ(eye.opacity, 204.0 / 255.0 * 128.0 / 255.0);  // times its group's
  EXPECT_FALSE(eye.visible);                                     // its group is hidden
  const ImageLayerInfo& shadow = info->layers[2];
  EXPECT_EQ(shadow.name, "Shadow");
  EXPECT_EQ(shadow.blend, "multiply");
  EXPECT_TRUE(shadow.visible);
  ASSERT_EQ(shadow.notes.size(), 1u);
  EXPECT_NE(shadow.notes[0].find("clipping mask"), std::string::npos);
}

TEST(LayeredImage, APsdLayerIsItsOwnRectangleReadThroughItsSubimage) {
  TempDir dir;
  const std::string path = write_character_psd(dir);
  // The eye is record 3 of 5 (after the plate and the group's divider): subimage 3.
  const Image eye = read_source_image(path, "", "Äuge");
  ASSERT_EQ(eye.width(), 9);
  ASSERT_EQ(eye.height(), 7);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 9; ++x) {
      const bool inside = x >= 2 && x < 8 && y >= 1 && y < 6;
      const float a = inside ? 128.0f / 255.0f : 0.0f;
      const float expected[4] = {srgb_to_linear(10.0f / 255.0f) * a,
                                 srgb_to_linear(220.0f / 255.0f) * a,
                                 srgb_to_linear(30.0f / 255.0f) * a, a};
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(eye.at(x, y)[c], expected[c], 2e-6) << x << "," << y << " c" << c;
      }
    }
  }
  const AlphaPlane alpha = read_source_alpha(path, "", "Äuge");
  ASSERT_EQ(alpha.width, 9);
  for (std::size_t i = 0; i < alpha.alpha.size(); ++i) {
    EXPECT_EQ(alpha.alpha[i], eye.pixels()[4 * i + 3]);
  }
  const Image shadow = read_source_image(path, "", "Shadow");
  EXPECT_EQ(shadow.width(), 30);
  EXPECT_NEAR(shadow.at(0, 0)[3], 90.0f / 255.0f, 1e-6);
  // Its size from the layer record alone.
  const ImageSize size = read_image_size(path, "Shadow");
  EXPECT_EQ(size.width, 30);
  EXPECT_EQ(size.height, 6);
  const std::optional<ImageSize> header = read_header_size(path, "Shadow");
  ASSERT_TRUE(header);
  EXPECT_EQ(header->height, 6);
  // Without a layer: the flattened composite, the canvas's size.
  const Image composite = read_source_image(path);
  EXPECT_EQ(composite.width(), 40);
  EXPECT_EQ(composite.height(), 30);
}

// stack.xml lists layers top first; a nested stack is a group.
const char* kStack = R"(<?xml version="1.0" encoding="UTF-8"?>
<image version="0.0.5" w="64" h="48">
  <stack>
    <layer name="top" src="data/top.png" x="30" y="4" composite-op="svg:multiply"/>
    <stack name="group" opacity="0.5" visibility="hidden">
      <layer name="inner" src="data/inner.png" x="5" y="6" opacity="0.8"/>
    </stack>
    <layer name="back" src="data/back.png" visibility="visible"/>
  </stack>
</image>
)";

// PNGs of `pattern_image`s, written by the project's writer, and an OpenRaster file of them.
std::string write_ora_file(const TempDir& dir) {
  std::vector<std::pair<std::string, std::string>> entries;
  const std::pair<const char*, std::pair<int, int>> pngs[] = {
      {"top", {10, 8}}, {"inner", {12, 9}}, {"back", {64, 48}}};
  for (const auto& [name, size] : pngs) {
    const std::string png = dir.file(std::string(name) + ".png");
    write_frame(png, testing::pattern_image(size.first, size.second), {});
    entries.emplace_back("data/" + std::string(name) + ".png", testing::slurp(png));
  }
  const std::string path = dir.file("scene.ora");
  testing::write_ora(path, kStack, entries);
  return path;
}

TEST(LayeredImage, OpenRasterLayersFromStackXml) {
  TempDir dir;
  const std::string path = write_ora_file(dir);
  EXPECT_EQ(layered_format(path), LayeredFormat::ora);
  const std::optional<LayeredImageInfo> info = read_image_layers(path);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->format, "OpenRaster");
  EXPECT_EQ(info->width, 64);
  EXPECT_EQ(info->height, 48);
  ASSERT_EQ(info->layers.size(), 3u);
  EXPECT_EQ(info->layers[0].name, "back");
  EXPECT_EQ(info->layers[0].width, 64);
  EXPECT_TRUE(info->layers[0].visible);
  const ImageLayerInfo& inner = info->layers[1];
  EXPECT_EQ(inner.name, "inner");
  EXPECT_EQ(inner.x, 5);
  EXPECT_EQ(inner.y, 6);
  EXPECT_EQ(inner.width, 12);
  EXPECT_EQ(inner.height, 9);
  EXPECT_DOUBLE_EQ(inner.opacity, 0.4);
  EXPECT_FALSE(inner.visible);
  const ImageLayerInfo& top = info->layers[2];
  EXPECT_EQ(top.name, "top");
  EXPECT_EQ(top.x, 30);
  EXPECT_EQ(top.y, 4);
  EXPECT_EQ(top.blend, "multiply");
}

TEST(LayeredImage, AnOpenRasterLayerReadsAsItsPng) {
  TempDir dir;
  const std::string path = write_ora_file(dir);
  const Image layer = read_source_image(path, "", "inner");
  const Image png = read_source_image(dir.file("inner.png"));
  ASSERT_EQ(layer.width(), png.width());
  ASSERT_EQ(layer.height(), png.height());
  EXPECT_EQ(testing::max_abs_difference(layer, png), 0.0);
  const AlphaPlane alpha = read_source_alpha(path, "", "inner");
  EXPECT_EQ(alpha.alpha, read_source_alpha(dir.file("inner.png")).alpha);
  const ImageSize size = read_image_size(path, "top");
  EXPECT_EQ(size.width, 10);
  EXPECT_EQ(size.height, 8);
}

TEST(LayeredImage, PicksThatAreRefusedSayWhy) {
  TempDir dir;
  const std::string psd = write_character_psd(dir);
  const std::string ora = write_ora_file(dir);
  const std::string png = dir.file("top.png");
  auto message = [](auto&& read) {
    try {
      read();
    } catch (const ImageIoError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message([&] { read_source_image(psd, "", "Nose"); }),
            "'" + psd +
                "' has no layer named 'Nose' (its layers, back to front: 'Plate', 'Äuge', "
                "'Shadow')");
  EXPECT_NE(message([&] { read_image_size(png, "top"); }).find("is not a layered image"),
            std::string::npos);
  const std::string unpicked = message([&] { read_source_image(ora); });
  EXPECT_NE(unpicked.find("is an OpenRaster file of layers"), std::string::npos) << unpicked;
  EXPECT_NE(unpicked.find("'back', 'inner', 'top'"), std::string::npos) << unpicked;
  EXPECT_NE(message([&] { read_image_size(ora); }).find("`layer:`"), std::string::npos);
  EXPECT_NE(message([&] { read_source_alpha(ora); }).find("`layer:`"), std::string::npos);

  // What check reports, from the structure alone, and where.
  EXPECT_FALSE(layer_pick_problem(psd, "Shadow"));
  EXPECT_FALSE(layer_pick_problem(psd, ""));  // the composite
  EXPECT_FALSE(layer_pick_problem(png, ""));
  EXPECT_FALSE(layer_pick_problem(dir.file("missing.psd"), "x"));  // its reader says
  const std::optional<LayerPickProblem> unknown = layer_pick_problem(ora, "bak");
  ASSERT_TRUE(unknown);
  EXPECT_TRUE(unknown->at_layer);
  EXPECT_NE(unknown->message.find("no layer named 'bak'"), std::string::npos);
  const std::optional<LayerPickProblem> flat = layer_pick_problem(png, "top");
  ASSERT_TRUE(flat);
  EXPECT_TRUE(flat->at_layer);
  const std::optional<LayerPickProblem> none = layer_pick_problem(ora, "");
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->at_layer);
}

TEST(LayeredImage, DuplicateNamesAndLayersWithoutPixelsAreRefused) {
  TempDir dir;
  std::vector<PsdTestLayer> layers = character_layers();
  layers[4].name = "Plate";  // the shadow
  PsdTestLayer empty;
  empty.name = "Empty";
  layers.push_back(empty);
  const std::string path = dir.file("twice.psd");
  write_bytes(path, testing::psd_file(40, 30, layers));
  try {
    read_source_image(path, "", "Plate");
    FAIL() << "read a layer whose name two layers have";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find("has 2 layers named 'Plate'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_image_size(path, "Empty"), ImageIoError);
  EXPECT_FALSE(read_header_size(path, "Empty"));
}

TEST(LayeredImage, DamagedFilesAreNamed) {
  TempDir dir;
  std::string bytes = testing::psd_file(40, 30, character_layers());
  const std::string path = dir.file("cut.psd");
  write_bytes(path, bytes.substr(0, 120));  // inside the first layer record
  try {
    read_image_layers(path);
    FAIL() << "read a truncated PSD";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find("not a readable Photoshop file"), std::string::npos)
        << e.what();
  }
  const std::string ora = dir.file("bad.ora");
  testing::write_ora(ora, "<image w='4' h='4'><stack><layer src='data/x.png'/></stack></image>",
                     {});
  EXPECT_THROW(read_image_layers(ora), ImageIoError);  // no data/x.png
  testing::write_ora(ora, "<image w='4' h='4'><stack>", {});
  EXPECT_THROW(read_image_layers(ora), ImageIoError);  // not XML
  // A zip of another kind is no layered image at all.
  testing::write_ora(ora, "<image/>", {}, "application/zip");
  EXPECT_EQ(layered_format(ora), LayeredFormat::none);
  EXPECT_FALSE(read_image_layers(ora));
}

}  // namespace
}  // namespace morphox

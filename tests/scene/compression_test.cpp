// output.compression: every spelling loads, the defaults per format come from scene_defaults,
// a value that does not fit the output's format is an error at its location, and
// compression_for_output falls back when `render --output` changes the format.

#include <gtest/gtest.h>

#include "core/output_format.h"
#include "scene/enum_names.h"
#include "scene/scene_defaults.h"
#include "scene/scene_io.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;
const std::string& head = testing::square_scene_head;

SceneLoadResult load_with(const std::string& path, const std::string& compression) {
  std::vector<std::string> overrides = {"output.path=" + path};
  if (!compression.empty()) overrides.push_back("output.compression=" + compression);
  return load_scene_string(head, overrides, "s.yaml", "/shots");
}

// The compression a scene with that path and value loads with, spelled back.
std::string loaded(const std::string& path, const std::string& compression) {
  const SceneLoadResult r = load_with(path, compression);
  EXPECT_TRUE(r.ok()) << compression << ": " << all_errors(r);
  if (!r.ok() || !r.scene.output.compression) return "unset";
  return compression_name(*r.scene.output.compression);
}

std::string first_error(const std::string& path, const std::string& compression) {
  const SceneLoadResult r = load_with(path, compression);
  return r.errors.empty() ? "" : r.errors[0].message;
}

TEST(Compression, EveryExrMethodLoadsAndSpellsBack) {
  for (const EnumName<ExrCompression>& n : exr_compression_names) {
    const SceneLoadResult r = load_with("a.####.exr", std::string(n.name));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    ASSERT_TRUE(r.scene.output.compression);
    EXPECT_EQ(r.scene.output.compression->format, Compression::Format::exr);
    EXPECT_EQ(r.scene.output.compression->exr, n.value);
    const std::string expected =
        std::string(n.name) + (exr_compression_has_level(n.value) ? ":45" : "");
    EXPECT_EQ(compression_name(*r.scene.output.compression), expected);
  }
  EXPECT_EQ(loaded("a.exr", "dwaa:1"), "dwaa:1");
  EXPECT_EQ(loaded("a.exr", "dwab:1000"), "dwab:1000");
  EXPECT_EQ(loaded("a.EXR", "piz"), "piz");
}

TEST(Compression, EveryPngLevelFilterAndStrategyLoads) {
  for (int level = 0; level <= 9; ++level) {
    // A bare level is what OIIO writes at that level: adaptive filter, zlib's default strategy.
    EXPECT_EQ(loaded("a.png", std::to_string(level)), std::to_string(level) + ":adaptive:default");
    for (const EnumName<PngFilter>& f : png_filter_names) {
      const std::string two = std::to_string(level) + ":" + std::string(f.name);
      EXPECT_EQ(loaded("a.png", two), two + ":default");
      for (const EnumName<ZlibStrategy>& s : zlib_strategy_names) {
        const std::string three = two + ":" + std::string(s.name);
        EXPECT_EQ(loaded("a.png", three), three);
      }
    }
  }
  const SceneLoadResult r = load_with("a.png", "3:sub:huffman");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r.scene.output.compression,
            (Compression{Compression::Format::png, ExrCompression::zips, 3, PngFilter::sub,
                         ZlibStrategy::huffman}));
}

TEST(Compression, DefaultsPerFormatComeFromSceneDefaults) {
  EXPECT_EQ(loaded("a.####.png", ""), "1:paeth:rle");
  EXPECT_EQ(loaded("a.####.exr", ""), "zip");
  for (const OutputFormat& f : output_formats()) {
    const SceneLoadResult r = load_with(std::string("a").append(f.extension), "");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.scene.output.compression, f.default_compression) << f.extension;
    EXPECT_EQ(default_compression(f.extension), f.default_compression);
  }
  EXPECT_FALSE(default_compression(".tif"));
  EXPECT_FALSE(default_compression(".jpg"));
  EXPECT_FALSE(default_compression(".bmp"));
  // A scene built in code leaves it unset: the written format's default applies.
  EXPECT_FALSE(Scene().output.compression);
}

TEST(Compression, ForOutputKeepsAFittingValueAndFallsBackOtherwise) {
  const Compression dwaa{Compression::Format::exr, ExrCompression::dwaa, 60};
  const Compression png9{Compression::Format::png, ExrCompression::zips, 9};
  EXPECT_EQ(compression_for_output("a.exr", dwaa), dwaa);
  EXPECT_EQ(compression_for_output("a.png", png9), png9);
  EXPECT_EQ(compression_for_output("a.PNG", dwaa), default_compression(".png"));
  EXPECT_EQ(compression_for_output("a.exr", png9), default_compression(".exr"));
  EXPECT_EQ(compression_for_output("a.exr", std::nullopt), default_compression(".exr"));
  EXPECT_EQ(compression_for_output("a.png", std::nullopt), default_compression(".png"));
  EXPECT_FALSE(compression_for_output("a.tif", dwaa));
  EXPECT_FALSE(compression_for_output("a.jpg", std::nullopt));
}

TEST(Compression, ValuesThatDoNotFitTheFormatAreErrors) {
  const std::string png =
      "a zlib level 0 to 9, optionally followed by :filter (none, sub, up, average, paeth or "
      "adaptive) and :strategy (default, filtered, huffman, rle or fixed)";
  const std::string exr =
      "none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa[:level] or dwab[:level]";
  const std::string level = "the zlib level must be from 0 to 9, got ";
  const std::string dwa = " level must be a whole number from 1 to 1000, got ";
  struct Case {
    std::string path, value, message;
  };
  const Case cases[] = {
      {"a.png", "piz", "piz is not valid for .png (expected " + png + ")"},
      {"a.exr", "6", "6 is not valid for .exr (expected " + exr + ")"},
      {"a.png", "10", level + "10"},
      {"a.png", "-1", level + "-1"},
      {"a.png", "1.5", "1.5 is not valid for .png (expected " + png + ")"},
      {"a.png", "3:blur",
       "the row filter must be none, sub, up, average, paeth or adaptive, got 'blur'"},
      {"a.png", "3:up:lz4",
       "the zlib strategy must be default, filtered, huffman, rle or fixed, got 'lz4'"},
      {"a.png", "3:up:rle:9", "3:up:rle:9 is not valid for .png (expected " + png + ")"},
      {"a.exr", "dwaa:0", "the dwaa" + dwa + "dwaa:0"},
      {"a.exr", "dwab:1001", "the dwab" + dwa + "dwab:1001"},
      {"a.exr", "dwaa:high", "the dwaa" + dwa + "dwaa:high"},
      {"a.exr", "zip:4", "zip takes no level (only dwaa and dwab do), got zip:4"},
      {"a.exr", "ZIP", "ZIP is not valid for .exr (expected " + exr + ")"},
      {"a.tif", "zip", ".tif frames take no compression setting (only .exr and .png do)"},
      {"a.png", "[1, 2]", "expected " + png + " for .png, or " + exr + " for .exr, got a list"}};
  for (const Case& c : cases) {
    EXPECT_EQ(first_error(c.path, c.value), "output.compression: " + c.message) << c.value;
  }
}

TEST(Compression, ErrorsPointAtTheValueInTheFile) {
  const std::string text = head +
                           "output:\n"
                           "  path: out/a.####.png\n"
                           "  compression: piz\n";
  const SceneLoadResult r = load_scene_string(text, {}, "s.yaml", "/shots");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_EQ(format_diagnostic(r.errors[0]).substr(0, 23), "s.yaml:6:16: error: out");
  // From --set, the error names the override.
  const SceneLoadResult set =
      load_scene_string(text, {"output.compression=dwaa:45"}, "s.yaml", "/shots");
  ASSERT_EQ(set.errors.size(), 1u);
  EXPECT_NE(format_diagnostic(set.errors[0]).find("--set output.compression=dwaa:45"),
            std::string::npos)
      << format_diagnostic(set.errors[0]);
  // Changing the path with --set re-checks the file's value against the new format.
  const SceneLoadResult exr =
      load_scene_string(text, {"output.path=a.exr", "output.compression=b44a"}, "s.yaml", "/shots");
  EXPECT_TRUE(exr.ok()) << all_errors(exr);
  EXPECT_EQ(compression_name(*exr.scene.output.compression), "b44a");
}

TEST(Compression, WithoutAPathTheSpellingPicksTheFormat) {
  const std::string text = head + "output:\n  compression: ";
  const SceneLoadResult png = load_scene_string(text + "2:up", {}, "s.yaml", "/");
  ASSERT_TRUE(png.ok()) << all_errors(png);
  EXPECT_EQ(compression_name(*png.scene.output.compression), "2:up:default");
  const SceneLoadResult exr = load_scene_string(text + "dwab", {}, "s.yaml", "/");
  ASSERT_TRUE(exr.ok()) << all_errors(exr);
  EXPECT_EQ(compression_name(*exr.scene.output.compression), "dwab:45");
  const SceneLoadResult bad = load_scene_string(text + "fast", {}, "s.yaml", "/");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.errors[0].message.substr(0, 46), "output.compression: fast is not valid for .exr");
}

}  // namespace
}  // namespace morphox

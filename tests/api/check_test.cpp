// check_scene and output_problem (include/morphox/check.h), and the spellings of spelling.h:
// what `morphox check` prints comes from these.
#include "morphox/check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "morphox/load.h"
#include "morphox/spelling.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

const std::string kExamples = std::string(MORPHOX_SOURCE_DIR) + "/examples/";
const std::string kStar = kExamples + "01_star_to_circle/scene.yaml";

Scene star(const std::vector<std::string>& overrides = {}) {
  LoadOptions options;
  options.overrides = overrides;
  return load_scene(kStar, options);
}

// The first diagnostic check_scene throws for `scene`.
Diagnostic refusal(const Scene& scene) {
  try {
    check_scene(scene);
  } catch (const SceneError& e) {
    return e.diagnostics().front();
  }
  ADD_FAILURE() << "check_scene accepted the scene";
  return {};
}

TEST(ApiCheck, ReportsTheImageCanvasOutputAndMemory) {
  const CheckReport report = check_scene(star());
  EXPECT_EQ(report.image_width, 512);
  EXPECT_EQ(report.image_height, 512);
  EXPECT_EQ(report.canvas.width, 512);
  EXPECT_EQ(report.canvas.height, 512);
  EXPECT_EQ(report.depth, OutputDepth::uint8);
  ASSERT_TRUE(report.compression);  // the .png default
  EXPECT_EQ(spelling(*report.compression), "1:paeth:rle");
  const MemoryForecast& m = report.memory;
  EXPECT_GT(m.mesh_vertices, 0u);
  EXPECT_GT(m.mesh_triangles, m.mesh_vertices);
  EXPECT_GT(m.source_bytes, 0u);
  EXPECT_GT(m.frame_bytes, 0u);
  EXPECT_EQ(m.total_bytes(), m.source_bytes + m.frame_bytes + m.mesh_bytes + m.table_bytes);
  EXPECT_GT(m.limit_bytes, 0u);
  EXPECT_TRUE(m.fits());
  EXPECT_FALSE(report.memory_problem);
  // What prepare reports it estimated is this estimate.
  EXPECT_EQ(prepare(star()).report().estimated_bytes, m.total_bytes());
}

TEST(ApiCheck, SettingsAreResolvedForTheOutputPattern) {
  // A PNG scene rendered to EXR: the EXR defaults, a canvas of its own.
  LoadOptions options;
  options.output_pattern = "/tmp/out/f.####.exr";
  options.overrides = {"canvas.size=[300, 200]", "canvas.offset=[4, -2]"};
  const CheckReport report = check_scene(load_scene(kStar, options));
  EXPECT_EQ(report.depth, OutputDepth::half);
  ASSERT_TRUE(report.compression);
  EXPECT_EQ(spelling(*report.compression), "zip");
  EXPECT_EQ(report.canvas.width, 300);
  EXPECT_EQ(report.canvas.height, 200);
  EXPECT_EQ(report.canvas.offset.x, 4.0);
  EXPECT_EQ(report.canvas.offset.y, -2.0);
  EXPECT_EQ(report.image_width, 512);
}

TEST(ApiCheck, OverTheMemoryLimitIsReportedNotThrown) {
  CheckOptions options;
  options.memory_limit = 1000000;
  const CheckReport report = check_scene(star(), options);
  EXPECT_EQ(report.memory.limit_bytes, 1000000u);
  EXPECT_FALSE(report.memory.fits());
  ASSERT_TRUE(report.memory_problem);
  EXPECT_NE(report.memory_problem->message.find("more than the memory limit of 1 MB"),
            std::string::npos)
      << report.memory_problem->message;
  // prepare refuses it with the same words.
  PrepareOptions prepare_options;
  prepare_options.memory_limit = 1000000;
  try {
    prepare(star(), prepare_options);
    FAIL() << "prepared over the limit";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.diagnostics().front().message, report.memory_problem->message);
  }
}

TEST(ApiCheck, TheFirstProblemIsThrownAtItsField) {
  const Diagnostic missing = refusal(star({"image=missing.png"}));
  EXPECT_EQ(missing.field, "image");
  EXPECT_GT(missing.location.line, 0);
  EXPECT_EQ(missing.message.rfind("cannot read image '", 0), 0u) << missing.message;

  const Diagnostic colour = refusal(star({"image_colorspace=Lineer"}));
  EXPECT_EQ(colour.field, "image_colorspace");
  EXPECT_EQ(colour.message.rfind("image_colorspace: unknown colour space 'Lineer'", 0), 0u)
      << colour.message;

  const Diagnostic pattern = refusal(star({"output.path=out/f.png"}));
  EXPECT_EQ(pattern.field, "output.path");
  EXPECT_NE(pattern.message.find("has no frame number placeholder (# or %04d), but 48 frames"),
            std::string::npos)
      << pattern.message;
  // The output is checked first, as render does before anything else.
  EXPECT_EQ(refusal(star({"output.path=out/f.png", "image=missing.png"})).field, "output.path");
}

TEST(ApiCheck, OutputProblemNamesWhatCannotBeWritten) {
  const testing::TempDir dir;
  EXPECT_EQ(output_problem(dir.file("f.####.png"), 48, 1), "");
  EXPECT_EQ(output_problem(dir.file("new/folder/f.####.exr"), 48, 1), "");  // created later
  EXPECT_EQ(output_problem(dir.file("f.png"), 1, 7), "");
  EXPECT_EQ(output_problem(dir.file("f.bmp"), 1, 1), "is not a .png, .exr, .tif or .jpg path");
  EXPECT_EQ(output_problem(dir.file("f.png"), 3, 1),
            "has no frame number placeholder (# or %04d), but 3 frames are rendered");
  std::ofstream(dir.file("file")) << "x";
  EXPECT_NE(output_problem(dir.file("file/f.#.png"), 2, 1).find("is not a folder"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("new")));  // nothing is created
}

TEST(ApiSpelling, TheWordsSceneFilesUse) {
  EXPECT_EQ(spelling(CoordinateMethod::mean_value), "mean-value");
  EXPECT_EQ(spelling(CoordinateMethod::green), "green");
  EXPECT_EQ(spelling(Mapping::inverse), "inverse");
  EXPECT_EQ(spelling(Exterior::clear), "clear");
  EXPECT_EQ(spelling(Filter::ewa), "ewa");
  EXPECT_EQ(spelling(Interpolation::catmull_rom), "catmull-rom");
  EXPECT_EQ(spelling(Pass::motion), "motion");
  EXPECT_EQ(spelling(OutputDepth::uint8), "8");
  EXPECT_EQ(spelling(OutputDepth::float32), "float");
  EXPECT_EQ(spelling(Compression{Compression::Format::exr, ExrCompression::dwaa, 45}), "dwaa:45");
  EXPECT_EQ(spelling(Compression{Compression::Format::png, ExrCompression::zips, 1,
                                 PngFilter::paeth, ZlibStrategy::rle}),
            "1:paeth:rle");
}

}  // namespace
}  // namespace morphox

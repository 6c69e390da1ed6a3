// Scenes as data (include/morphox/scene_value.h): a document built in code loads as its YAML
// text does, its problems named by field path without positions; parsing and formatting
// round-trip; resolved documents load from anywhere.
#include "morphox/scene_value.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "morphox/poses.h"
#include "morphox/shot.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;

const std::string kExamples = std::string(MORPHOX_SOURCE_DIR) + "/examples";

SceneValue::Map triangle_scene() {
  return {{"morphox", 1},
          {"image", "star.png"},
          {"cage", SceneValue::List{SceneValue::List{0, 0}, SceneValue::List{100, 0},
                                    SceneValue::List{0, 100}}}};
}

std::vector<Diagnostic> problems(const SceneValue& value,
                                 const std::vector<std::string>& overrides = {}) {
  try {
    LoadOptions options;
    options.overrides = overrides;
    load_scene_value(value, "<dict>", kExamples + "/01_star_to_circle", options);
  } catch (const SceneError& e) {
    return e.diagnostics();
  }
  return {};
}

TEST(ApiSceneValue, PlainScalarsAreTypedAsTheLoaderReadsThem) {
  const SceneValue v = parse_scene_value(
      "a: 1\nb: 1.5\nc: \"24\"\nd: true\ne: ~\nf: [1, +2]\ng: text\nh: 1e3\ni: True\nj:\n"
      "k: -.inf\n");
  EXPECT_EQ(*v.find("a"), SceneValue(1));
  EXPECT_EQ(*v.find("b"), SceneValue(1.5));
  EXPECT_EQ(*v.find("c"), SceneValue("24"));
  EXPECT_EQ(*v.find("d"), SceneValue(true));
  EXPECT_TRUE(v.find("e")->is_null());
  EXPECT_EQ(*v.find("f"), SceneValue(SceneValue::List{1, 2}));
  EXPECT_EQ(*v.find("g"), SceneValue("text"));
  EXPECT_EQ(*v.find("h"), SceneValue(1000.0));
  EXPECT_EQ(*v.find("i"), SceneValue("True"));  // the loader's booleans are true and false
  EXPECT_TRUE(v.find("j")->is_null());
  EXPECT_EQ(*v.find("k"), SceneValue(-std::numeric_limits<double>::infinity()));
  EXPECT_EQ(v.find("missing"), nullptr);
}

TEST(ApiSceneValue, FormattedTextParsesBackToTheSameValue) {
  const SceneValue v = SceneValue::Map{
      {"text", SceneValue::List{"24", "true", "", "a: b", "~", "null", "- x", "#", "1-48",
                                "plain words", "1.5"}},
      {"numbers",
       SceneValue::List{0.1, 1e22, -0.0, 24.0, 1.0 / 3.0, std::int64_t(-9007199254740993)}},
      {"24", SceneValue::Map{}},
      {"empty", SceneValue::List{}},
      {"nested", SceneValue::List{SceneValue::Map{{"frame", 1}, {"pose", "rest"}},
                                  SceneValue::List{SceneValue::List{1, 2}}, SceneValue()}}};
  const std::string text = format_scene_value(v);
  EXPECT_EQ(parse_scene_value(text), v) << text;
  EXPECT_NE(text.find("- [1, 2]"), std::string::npos) << "a point is not written [x, y]:\n" << text;
}

TEST(ApiSceneValue, ADocumentLoadsAsItsFileDoes) {
  const std::string path = kExamples + "/01_star_to_circle/scene.yaml";
  const SceneValue value = parse_scene_value(testing::slurp(path), path);
  const Scene from_file = load_scene(path);
  const Scene from_value = load_scene_value(value, "<dict>", kExamples + "/01_star_to_circle");
  EXPECT_EQ(from_value.file, "<dict>");
  EXPECT_EQ(from_value.image, from_file.image);
  EXPECT_EQ(from_value.output.path, from_file.output.path);
  EXPECT_EQ(from_value.timeline.frames, from_file.timeline.frames);
  const PoseTimeline a(from_file), b(from_value);
  for (const double frame : {1.0, 17.5, 48.0}) {
    const Pose pa = a.pose_at(frame), pb = b.pose_at(frame);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      EXPECT_EQ(pa[i].x, pb[i].x);
      EXPECT_EQ(pa[i].y, pb[i].y);
    }
  }
  EXPECT_EQ(location_of(from_value, "timeline.keys[1]").line, 0);
  EXPECT_EQ(from_value.timeline.keys[1].location.line, 0);
}

TEST(ApiSceneValue, ProblemsAreNamedByTheFieldsPathWithoutAPosition) {
  SceneValue::Map scene = triangle_scene();
  scene.push_back(
      {"timeline", SceneValue::Map{{"fps", 24},
                                   {"keys",
                                    SceneValue::List{
                                        SceneValue::Map{{"frame", 1}, {"pose", "rest"}},
                                        SceneValue::Map{{"frame", "24"}, {"pose", "rest"}},
                                    }},
                                   {"speed", 2}}});
  const std::vector<Diagnostic> d = problems(scene);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].file, "<dict>");
  EXPECT_EQ(d[0].location.line, 0);
  EXPECT_EQ(d[0].field, "timeline.speed");  // an unknown key, by its own path
  // Text is text, even when it spells a number, as a quoted "24" is in a file.
  EXPECT_EQ(d[1].field, "timeline.keys[1].frame");
  EXPECT_EQ(d[1].location.line, 0);
  EXPECT_EQ(format_diagnostic(d[1]),
            "<dict>: error: timeline.keys[1].frame: expected a whole number, got '24'");

  SceneValue::Map no_cage = triangle_scene();
  no_cage.pop_back();
  const std::vector<Diagnostic> missing = problems(no_cage);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].field, "cage");
  EXPECT_EQ(missing[0].location.line, 0);
}

TEST(ApiSceneValue, AnOverridesProblemIsNamedAsTheOverride) {
  const std::vector<Diagnostic> d = problems(triangle_scene(), {"timeline.fps=-3"});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].file, "--set timeline.fps=-3");
  EXPECT_EQ(d[0].field, "timeline.fps");
  // And a good one applies.
  LoadOptions options;
  options.overrides = {"sampling.filter=bicubic"};
  EXPECT_EQ(load_scene_value(triangle_scene(), "<dict>", "/x", options).sampling.filter,
            Filter::bicubic);
}

TEST(ApiSceneValue, RelativePathsResolveAgainstTheBaseFolder) {
  const Scene scene = load_scene_value(triangle_scene(), "<dict>", "/data/shots");
  EXPECT_EQ(scene.image, "/data/shots/star.png");
  EXPECT_EQ(load_scene_value(triangle_scene()).image, "star.png");  // the current folder
}

TEST(ApiSceneValue, PrepareProblemsOfADocumentHaveNoPositionButAField) {
  SceneValue::Map scene = triangle_scene();
  scene[1].second = "missing.png";
  const Scene loaded = load_scene_value(scene, "<dict>", "/nonexistent");
  try {
    prepare(loaded);
    FAIL() << "missing image prepared";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].location.line, 0);
    EXPECT_EQ(e.diagnostics()[0].field, "image");
  }
}

TEST(ApiSceneValue, ALayersPrepareProblemIsNamedByItsPathInTheShot) {
  const std::string path = kExamples + "/08_shot/scene.yaml";
  SceneValue value = parse_scene_value(testing::slurp(path), path);
  auto& layers = std::get<SceneValue::List>(value.find("layers")->value);
  *layers[2].find("image") = "missing.png";  // body, with a traced cage
  *layers[0].find("image") = "gone.png";     // plate, no cage
  try {
    prepare(load_scene_value(value, "<dict>", kExamples + "/08_shot"));
    FAIL() << "missing images prepared";
  } catch (const SceneError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_TRUE(e.diagnostics()[0].field == "layers[2].image" ||
                e.diagnostics()[0].field == "layers[0].image")
        << e.diagnostics()[0].field << ": " << e.what();
  }
  *layers[2].find("image") = "body.png";
  try {
    prepare(load_scene_value(value, "<dict>", kExamples + "/08_shot"));
    FAIL() << "missing plate prepared";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].field, "layers[0].image");
  }
}

TEST(ApiSceneValue, ResolvedDocumentsApplyOverridesAndMakePathsAbsolute) {
  SceneValue::Map scene = triangle_scene();
  scene.push_back({"output", SceneValue::Map{{"path", "out/f.####.png"}}});
  scene.push_back({"layers", SceneValue::List{SceneValue::Map{{"image", "../a.png"}}}});
  const SceneValue resolved =
      resolved_scene_value(scene, "/data/shots", {"sampling.filter=ewa", "image=/abs.png"});
  EXPECT_EQ(*resolved.find("image"), SceneValue("/abs.png"));
  EXPECT_EQ(*resolved.find("output")->find("path"), SceneValue("/data/shots/out/f.####.png"));
  EXPECT_EQ(*std::get<SceneValue::List>(resolved.find("layers")->value)[0].find("image"),
            SceneValue("/data/a.png"));
  EXPECT_EQ(*resolved.find("sampling")->find("filter"), SceneValue("ewa"));
  EXPECT_THROW(resolved_scene_value(scene, "/", {"cage[7]=[1, 2]"}), SceneError);
}

TEST(ApiSceneValue, InvalidYamlIsASceneErrorAtItsPosition) {
  try {
    parse_scene_value("a: [1, 2\n", "s.yaml");
    FAIL() << "invalid YAML parsed";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.diagnostics()[0].file, "s.yaml");
    EXPECT_GT(e.diagnostics()[0].location.line, 0);
  }
}

}  // namespace
}  // namespace morphox

// The table of enumeration spellings (scene/enum_names.h): every value has one name that reads
// back as itself, and the loader accepts every listed name where the scene format uses it.

#include "scene/enum_names.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "scene/easing.h"
#include "scene/scene_io.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

// Every value from the first enumerator to `last` has a name, names are unique, and
// name → value → name gives the name back.
template <typename E>
void expect_round_trip(E last) {
  std::set<std::string_view> seen;
  for (int i = 0; i <= int(last); ++i) {
    const E value = E(i);
    const std::string_view name = enum_name(value);
    EXPECT_NE(name, "?") << "value " << i << " has no name";
    EXPECT_TRUE(seen.insert(name).second) << "'" << name << "' names two values";
    const std::optional<E> back = enum_from_name<E>(name);
    ASSERT_TRUE(back) << name;
    EXPECT_EQ(*back, value) << name;
  }
  EXPECT_EQ(enum_names<E>().size(), std::size_t(int(last) + 1)) << "names for unknown values";
  for (const EnumName<E>& n : enum_names<E>())
    EXPECT_EQ(enum_name(*enum_from_name<E>(n.name)), n.name);
}

TEST(EnumNames, EveryValueRoundTripsThroughItsName) {
  expect_round_trip(CoordinateMethod::green);
  expect_round_trip(Mapping::inverse);
  expect_round_trip(Exterior::clear);
  expect_round_trip(Filter::adaptive);
  expect_round_trip(Interpolation::arap);
  expect_round_trip(Pass::cryptomatte);
  expect_round_trip(OutputDepth::float32);
  expect_round_trip(PoseOperation::Kind::regular);
}

TEST(EnumNames, SpellingsAreTheDocumentedOnes) {
  EXPECT_EQ(enum_name(CoordinateMethod::mean_value), "mean-value");
  EXPECT_EQ(enum_name(Interpolation::catmull_rom), "catmull-rom");
  EXPECT_EQ(enum_name(OutputDepth::uint16), "16");
  EXPECT_EQ(enum_name(OutputDepth::float32), "float");
  EXPECT_EQ(enum_name_list<Filter>(), "nearest, bilinear, bicubic, ewa or adaptive");
  EXPECT_EQ(enum_name_list<Mapping>(), "forward or inverse");
  EXPECT_EQ(enum_name_list<CoordinateMethod>(), "mean-value, harmonic or green");
  EXPECT_FALSE(enum_from_name<Filter>("Bilinear"));  // exact match only
  EXPECT_FALSE(enum_from_name<Filter>(""));
}

TEST(EnumNames, EasingKeywordsAreTheOnesTheTimelineReads) {
  std::set<std::string_view> seen;
  for (const EasingKeyword& k : easing_keywords) {
    EXPECT_TRUE(seen.insert(k.name).second) << k.name;
    const std::optional<Easing> easing = easing_from_keyword(k.name);
    ASSERT_TRUE(easing) << k.name;
    EXPECT_EQ(easing->bezier, k.easing.bezier) << k.name;
  }
  EXPECT_EQ(spelled_list(std::span<const EasingKeyword>(easing_keywords)),
            "linear, ease, ease-in, ease-out or ease-in-out");
}

// ---------------------------------------------------------------------------------------------
// The loader accepts every name in the table.
// ---------------------------------------------------------------------------------------------

const std::string kScene = testing::square_scene_head +
                           "timeline:\n"
                           "  keys:\n"
                           "    - {frame: 1, pose: rest}\n"
                           "    - {frame: 5, pose: {translate: [5, 0]}}\n";

Scene load_with(const std::vector<std::string>& overrides) {
  const SceneLoadResult r = load_scene_string(kScene, overrides, "s.yaml", "/shots");
  EXPECT_TRUE(r.ok()) << testing::all_errors(r);
  return r.scene;
}

TEST(EnumNames, LoaderAcceptsEverySpelling) {
  for (const auto& n : coordinate_method_names) {
    EXPECT_EQ(load_with({"coordinates.method=" + std::string(n.name)}).coordinates.method, n.value);
  }
  for (const auto& n : mapping_names) {
    EXPECT_EQ(load_with({"coordinates.mapping=" + std::string(n.name)}).coordinates.mapping,
              n.value);
  }
  for (const auto& n : exterior_names) {
    EXPECT_EQ(load_with({"coordinates.exterior=" + std::string(n.name)}).coordinates.exterior,
              n.value);
  }
  for (const auto& n : filter_names) {
    EXPECT_EQ(load_with({"sampling.filter=" + std::string(n.name)}).sampling.filter, n.value);
  }
  for (const auto& n : interpolation_names) {
    const Scene s = load_with({"timeline.interpolation=" + std::string(n.name),
                               "timeline.keys[0].interpolation=" + std::string(n.name)});
    EXPECT_EQ(s.timeline.interpolation, n.value);
    EXPECT_EQ(s.timeline.keys[0].interpolation, n.value);
  }
  for (const auto& n : pass_names) {
    // A shot's passes are read in a single-image scene too, then refused there for want of
    // layers (read_layers_test.cpp reads them in a shot).
    const SceneLoadResult r = load_scene_string(
        kScene, {"output.path=a.####.exr", "output.passes=[" + std::string(n.name) + "]"}, "s.yaml",
        "/shots");
    EXPECT_EQ(r.scene.output.passes, std::vector<Pass>{n.value});
    const bool shot_pass = n.value == Pass::layers || n.value == Pass::cryptomatte;
    EXPECT_EQ(r.ok(), !shot_pass) << testing::all_errors(r);
  }
  // Each depth with a format that allows it.
  for (const auto& n : depth_names) {
    const std::string path = n.value == OutputDepth::half ? "a.####.exr" : "a.####.tif";
    EXPECT_EQ(
        load_with({"output.path=" + path, "output.depth=" + std::string(n.name)}).output.depth,
        n.value);
  }
  for (const EasingKeyword& k : easing_keywords) {
    EXPECT_EQ(
        load_with({"timeline.keys[0].ease=" + std::string(k.name)}).timeline.keys[0].ease.bezier,
        k.easing.bezier);
  }
}

TEST(EnumNames, LoaderAcceptsEveryPoseOperation) {
  // One valid argument per operation.
  const std::map<PoseOperation::Kind, std::string> arguments = {
      {PoseOperation::Kind::translate, "[1, 2]"},
      {PoseOperation::Kind::rotate, "{degrees: 10}"},
      {PoseOperation::Kind::scale, "{by: 2}"},
      {PoseOperation::Kind::move, "{1: [3, 4]}"},
      {PoseOperation::Kind::circle, "{center: [50, 50], radius: 20}"},
      {PoseOperation::Kind::regular, "{center: [50, 50], radius: 20}"}};
  for (const auto& n : pose_operation_names) {
    const Scene s = load_with(
        {"timeline.keys[1].pose={" + std::string(n.name) + ": " + arguments.at(n.value) + "}"});
    ASSERT_EQ(s.timeline.keys[1].pose.operations.size(), 1u) << n.name;
    EXPECT_EQ(s.timeline.keys[1].pose.operations[0].kind, n.value) << n.name;
  }
}

TEST(EnumNames, LoaderMessagesListTheTable) {
  const SceneLoadResult r = load_scene_string(kScene, {"sampling.filter=cubic"}, "s.yaml", "/");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].message,
            "sampling.filter: expected nearest, bilinear, bicubic, ewa or adaptive, got 'cubic'");
  const SceneLoadResult e =
      load_scene_string(kScene, {"timeline.keys[0].ease=slow"}, "s.yaml", "/");
  ASSERT_EQ(e.errors.size(), 1u);
  EXPECT_EQ(e.errors[0].message,
            "timeline.keys[0].ease: expected linear, ease, ease-in, ease-out, ease-in-out or "
            "[x1, y1, x2, y2], got 'slow'");
  const SceneLoadResult p = load_scene_string(
      kScene, {"output.path=a.####.exr", "output.passes=[rgba, depth]"}, "s.yaml", "/");
  ASSERT_EQ(p.errors.size(), 1u);
  EXPECT_EQ(p.errors[0].message,
            "output.passes[1]: expected rgba, st, coverage, motion, layers or cryptomatte, got "
            "'depth'");
}

TEST(EnumNames, ValidationNamesPassesFromTheTable) {
  const SceneLoadResult r =
      load_scene_string(kScene,
                        {"coordinates.mapping=inverse", "output.path=a.####.exr",
                         "output.passes=[rgba, st, coverage, motion]"},
                        "s.yaml", "/");
  ASSERT_EQ(r.errors.size(), 3u);
  const char* names[] = {"st", "coverage", "motion"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.errors[i].message,
              std::string("output.passes: pass '") + names[i] +
                  "' needs coordinates.mapping: forward (the inverse mapping has no mesh to take "
                  "it from)");
  }
}

}  // namespace
}  // namespace morphox

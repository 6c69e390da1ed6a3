// The YAML reading helpers under every section reader: 1-based locations, field paths, the
// typed reads with their diagnostics, and the checks on maps (unknown, repeated and non-word
// keys, missing required ones). A malformed value is marked unparsed, which is what keeps
// validation from reporting follow-on problems about it.

#include "scene/yaml_reader.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <string_view>

#include "tests/scene/scene_text.h"
#include "tests/scene/section_reader.h"

namespace morphox {
namespace {

using namespace yaml_io;
using testing::expect_one_error;
using testing::read_section;
using testing::SectionRead;
const std::string& head = testing::square_scene_head;

struct MapRead {
  std::optional<Fields> fields;
  SectionRead read;
};

// Reader::map on the value of the one key of `yaml`, with that key as its path.
MapRead read_map(const std::string& yaml, std::initializer_list<std::string_view> allowed) {
  MapRead out;
  out.read =
      read_section(yaml, [&](Reader& r, const Entry& e) { out.fields = r.map(e, e.key, allowed); });
  return out;
}

// ---- locations and paths ----

TEST(YamlReader, LocationsAreOneBasedAndANullMarkHasNoLine) {
  const YAML::Node root = YAML::Load("a: 1\nb: [2, 3]\n");
  const SourceLocation three = to_location(root["b"][1].Mark());
  EXPECT_EQ(three.line, 2);
  EXPECT_EQ(three.column, 8);
  EXPECT_EQ(to_location(YAML::Mark::null_mark()).line, 0);
}

TEST(YamlReader, AnEntryIsAtItsValueOrAtItsKeyWhenTheValueIsEmpty) {
  // yaml-cpp marks an empty value at the next token (here `next` on line 3).
  const YAML::Node root = YAML::Load("key:   value\nempty:\nnext: 1\n");
  std::vector<Entry> entries;
  for (auto it = root.begin(); it != root.end(); ++it) {
    entries.push_back({it->first.Scalar(), it->first, it->second});
  }
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].where().line, 1);
  EXPECT_EQ(entries[0].where().column, 8);
  EXPECT_EQ(entries[1].where().line, 2);
  EXPECT_EQ(entries[1].where().column, 1);
}

TEST(YamlReader, PathsJoinKeysWithDotsAndIndicesWithBrackets) {
  EXPECT_EQ(join_path("timeline", "keys"), "timeline.keys");
  EXPECT_EQ(join_path("", "cage"), "cage");  // the root map's path is empty
  EXPECT_EQ(index_path("timeline.keys", 2), "timeline.keys[2]");
  EXPECT_EQ(label(""), "the scene");
  EXPECT_EQ(label("output"), "output");
}

TEST(YamlReader, MessagesNameANodeByItsTextOrItsKind) {
  const YAML::Node root = YAML::Load("s: text\nl: [1]\nm: {a: 1}\nn:\n");
  EXPECT_EQ(quoted_scalar(root["s"]), "'text'");
  EXPECT_EQ(quoted_scalar(root["l"]), "a list");
  EXPECT_EQ(quoted_scalar(root["m"]), "a map");
  EXPECT_EQ(quoted_scalar(root["n"]), "nothing");
}

TEST(YamlReader, QuotedScalarsAreNotPlain) {
  const YAML::Node root = YAML::Load("a: 3\nb: '3'\nc: \"3\"\nd: [3]\n");
  EXPECT_TRUE(is_plain_scalar(root["a"]));
  EXPECT_FALSE(is_plain_scalar(root["b"]));
  EXPECT_FALSE(is_plain_scalar(root["c"]));
  EXPECT_FALSE(is_plain_scalar(root["d"]));
}

TEST(YamlReader, ParseDoubleTakesTheWholeTextAsAFiniteNumber) {
  double v = 0.0;
  EXPECT_TRUE(parse_double("+1.5", v));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(parse_double("-2.5e3", v));
  EXPECT_EQ(v, -2500.0);
  for (const char* bad : {"", "+", "1.5x", " 1", "1 ", "inf", "nan", "1e400", "0x10"}) {
    EXPECT_FALSE(parse_double(bad, v)) << bad;
  }
}

TEST(YamlReader, ParseIntTakesTheWholeTextAsAnInt) {
  int v = 0;
  EXPECT_TRUE(parse_int("+3", v));
  EXPECT_EQ(v, 3);
  EXPECT_TRUE(parse_int("-7", v));
  EXPECT_EQ(v, -7);
  for (const char* bad : {"", "+", "3.0", "1e2", "0x10", "2147483648"}) {
    EXPECT_FALSE(parse_int(bad, v)) << bad;
  }
}

TEST(YamlReader, FormatNumberWritesWhatAnOstreamWrites) {
  EXPECT_EQ(format_number(1e6), "1e+06");
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(-3.0), "-3");
}

TEST(YamlReader, RelativePathsResolveAgainstTheFolderAndOthersAreKept) {
  EXPECT_EQ(resolve_path("/shots/a", "../f.png"), "/shots/f.png");
  EXPECT_EQ(resolve_path("dir", "./x/../y.png"), "dir/y.png");
  EXPECT_EQ(resolve_path("/shots/a", "/abs/f.png"), "/abs/f.png");
  EXPECT_EQ(resolve_path("", "x/../f.png"), "x/../f.png");  // no folder: kept as written
}

// ---- the Reader's bookkeeping ----

TEST(YamlReader, ErrorsNameTheScenesFileAndThePosition) {
  const SectionRead read = read_section("a: 1\n", [](Reader& r, const Entry&) {
    r.error({3, 4}, "something is wrong");
  });
  EXPECT_EQ(read.messages(), "s.yaml:3:4: error: something is wrong\n");
}

TEST(YamlReader, EveryTypedReadRecordsTheFieldsLocation) {
  const SectionRead read = read_section("n:\n  - 7\n", [](Reader& r, const Entry& e) {
    int v = 0;
    r.integer(e.value[0], to_location(e.value[0].Mark()), "n[0]", v);
  });
  ASSERT_TRUE(read.scene.locations.contains("n[0]"));
  EXPECT_EQ(read.scene.locations.at("n[0]").line, 2);
  EXPECT_EQ(read.scene.locations.at("n[0]").column, 5);
}

TEST(YamlReader, AMalformedValueIsMarkedUnparsedAndTheReadReturnsFalse) {
  bool ok = true;
  const SectionRead read = read_section("n: many\n", [&](Reader& r, const Entry& e) {
    double v = 0.0;
    ok = r.number(e, "n", v);
  });
  EXPECT_FALSE(ok);
  EXPECT_EQ(read.unparsed, (UnparsedPaths{"n"}));
  EXPECT_EQ(read.messages(), "s.yaml:1:4: error: n: expected a number, got 'many'\n");
}

// ---- maps ----

TEST(YamlReader, AMapKeepsItsKnownEntriesInFileOrder) {
  const auto [fields, read] = read_map("sec: {b: 1, a: 2, c: 3}\n", {"a", "b", "c"});
  ASSERT_TRUE(fields);
  ASSERT_EQ(fields->entries.size(), 3u);
  EXPECT_EQ(fields->entries[0].key, "b");
  EXPECT_EQ(fields->entries[1].key, "a");
  EXPECT_EQ(fields->entries[2].key, "c");
  ASSERT_TRUE(fields->find("a"));
  EXPECT_EQ(fields->find("a")->value.Scalar(), "2");
  EXPECT_EQ(fields->find("d"), nullptr);
  EXPECT_EQ(fields->location.column, 6);
}

TEST(YamlReader, AnUnknownKeyIsLeftOutAndTheMessageListsTheKnownOnes) {
  const auto [fields, read] = read_map("sec: {a: 1, z: 2}\n", {"a", "b"});
  ASSERT_TRUE(fields);
  ASSERT_EQ(fields->entries.size(), 1u);
  EXPECT_EQ(fields->entries[0].key, "a");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:13: error: unknown key 'z' in sec (expected one of: a, b)\n");
}

TEST(YamlReader, AMapWithoutAllowedKeysTakesAnyKey) {
  const auto [fields, read] = read_map("groups: {arm: [1], leg: [2]}\n", {});
  ASSERT_TRUE(fields);
  EXPECT_EQ(fields->entries.size(), 2u);
  EXPECT_TRUE(read.errors.empty()) << read.messages();
}

TEST(YamlReader, ARepeatedKeyKeepsItsFirstValue) {
  const auto [fields, read] = read_map("sec:\n  a: 1\n  b: 2\n  a: 3\n", {"a", "b"});
  ASSERT_TRUE(fields);
  ASSERT_TRUE(fields->find("a"));
  EXPECT_EQ(fields->find("a")->value.Scalar(), "1");
  EXPECT_EQ(fields->entries.size(), 2u);
  EXPECT_EQ(read.messages(),
            "s.yaml:4:3: error: duplicate key 'a' in sec (first given at line 2)\n");
}

TEST(YamlReader, KeysThatAreNotWordsAreRefusedAndTheOthersKept) {
  const auto [fields, read] = read_map("sec:\n  ? [1, 2]\n  : x\n  a: 1\n", {"a"});
  ASSERT_TRUE(fields);
  ASSERT_EQ(fields->entries.size(), 1u);
  EXPECT_EQ(fields->entries[0].key, "a");
  EXPECT_EQ(read.messages(), "s.yaml:2:5: error: sec: keys must be plain words\n");
}

TEST(YamlReader, ANonMapIsRefusedAndMarkedUnparsed) {
  const auto [fields, read] = read_map("sec: 5\n", {"a"});
  EXPECT_FALSE(fields);
  EXPECT_EQ(read.unparsed, (UnparsedPaths{"sec"}));
  EXPECT_EQ(read.messages(), "s.yaml:1:6: error: sec: expected a map, got '5'\n");
}

TEST(YamlReader, TheRootMapIsCalledTheScene) {
  const SectionRead read = read_section("a: 1\n", [&](Reader& r, const Entry&) {
    r.map(YAML::Load("[1, 2]"), {1, 1}, "", {});
  });
  EXPECT_EQ(read.messages(), "s.yaml:1:1: error: the scene: expected a map, got a list\n");
}

TEST(YamlReader, AMissingRequiredKeyIsMarkedUnparsedUnderItsParent) {
  const Entry* found = nullptr;
  const SectionRead read = read_section("sec:\n  a: 1\n", [&](Reader& r, const Entry& e) {
    if (auto fields = r.map(e, "sec", {"a", "b"})) found = r.required(*fields, "b", "sec");
  });
  EXPECT_EQ(found, nullptr);
  EXPECT_EQ(read.unparsed, (UnparsedPaths{"sec.b"}));
  EXPECT_EQ(read.messages(), "s.yaml:2:3: error: missing required key 'b' in sec\n");
}

// ---- typed values ----

TEST(YamlReader, AnEmptyValueIsNothingAtItsKey) {
  const SectionRead read = read_section("n:\nnext: 1\n", [](Reader& r, const Entry& e) {
    double v = 0.0;
    r.number(e, "n", v);
  });
  EXPECT_EQ(read.messages(), "s.yaml:1:1: error: n: expected a number, got nothing\n");
}

TEST(YamlReader, PositiveRefusesZeroAndNegativeNumbers) {
  for (const char* value : {"0", "-0.5"}) {
    const SectionRead read =
        read_section(std::string("n: ") + value + "\n", [](Reader& r, const Entry& e) {
          double v = 0.0;
          r.positive(e, "n", v);
        });
    EXPECT_EQ(read.messages(),
              std::string("s.yaml:1:4: error: n: must be greater than 0, got ") + value + "\n");
    EXPECT_EQ(read.unparsed, (UnparsedPaths{"n"}));
  }
  double v = 0.0;
  EXPECT_TRUE(read_section("n: 1e-9\n", [&](Reader& r, const Entry& e) {
                r.positive(e, "n", v);
              }).errors.empty());
  EXPECT_EQ(v, 1e-9);
}

TEST(YamlReader, TextTakesAnyScalarButNotAList) {
  std::string text;
  EXPECT_TRUE(read_section("t: 42\n", [&](Reader& r, const Entry& e) {
                r.text(e, "t", text);
              }).errors.empty());
  EXPECT_EQ(text, "42");
  const SectionRead read =
      read_section("t: [a]\n", [&](Reader& r, const Entry& e) { r.text(e, "t", text); });
  EXPECT_EQ(read.messages(), "s.yaml:1:4: error: t: expected text, got a list\n");
}

TEST(YamlReader, APointIsAListOfTwoNumbers) {
  Vec2 p;
  EXPECT_TRUE(read_section("p: [1.5, -2]\n", [&](Reader& r, const Entry& e) {
                r.vec2(e, "p", p);
              }).errors.empty());
  EXPECT_EQ(p, (Vec2{1.5, -2}));
  EXPECT_EQ(read_section("p: [1, 2, 3]\n", [&](Reader& r, const Entry& e) { r.vec2(e, "p", p); })
                .messages(),
            "s.yaml:1:4: error: p: expected a point [x, y], got a list of 3 values\n");
  EXPECT_EQ(
      read_section("p: 7\n", [&](Reader& r, const Entry& e) { r.vec2(e, "p", p); }).messages(),
      "s.yaml:1:4: error: p: expected a point [x, y], got '7'\n");
}

TEST(YamlReader, ABadCoordinateIsReportedAtItselfAndMarksThePoint) {
  Vec2 p;
  const SectionRead read =
      read_section("p: [1, x]\n", [&](Reader& r, const Entry& e) { r.vec2(e, "p", p); });
  EXPECT_EQ(read.messages(), "s.yaml:1:8: error: p[1]: expected a number, got 'x'\n");
  EXPECT_EQ(read.unparsed, (UnparsedPaths{"p", "p[1]"}));
}

TEST(YamlReader, EveryBadPointOfAListIsReported) {
  std::vector<Vec2> points;
  bool ok = true;
  const SectionRead read = read_section(
      "c: [[0, 0], [1], [2, 2], 5]\n",
      [&](Reader& r, const Entry& e) { ok = r.points(e.value, e.where(), "c", points); });
  EXPECT_FALSE(ok);
  EXPECT_EQ(read.messages(),
            "s.yaml:1:13: error: c[1]: expected a point [x, y], got a list of 1 values\n"
            "s.yaml:1:26: error: c[3]: expected a point [x, y], got '5'\n");
  EXPECT_TRUE(read.unparsed.contains("c"));
}

TEST(YamlReader, AChoiceTakesOneOfTheEnumsSpellings) {
  Filter filter = Filter::adaptive;
  EXPECT_TRUE(read_section("f: ewa\n", [&](Reader& r, const Entry& e) {
                r.choice(e, "f", filter);
              }).errors.empty());
  EXPECT_EQ(filter, Filter::ewa);
  const SectionRead read =
      read_section("f: [ewa]\n", [&](Reader& r, const Entry& e) { r.choice(e, "f", filter); });
  EXPECT_EQ(read.messages(),
            "s.yaml:1:4: error: f: expected nearest, bilinear, bicubic, ewa or adaptive, got a "
            "list\n");
  EXPECT_EQ(filter, Filter::ewa);  // a refused value leaves the field as it was
}

// ---- through the loader: the same rules in every section ----

TEST(YamlReader, UnknownKeys) {
  expect_one_error(head + "colour: red\n", 4, 1, "unknown key 'colour'");
  expect_one_error(head + "coordinates:\n  mesh: {spacing: 4, size: 3}\n", 5, 22,
                   "unknown key 'size' in coordinates.mesh");
  expect_one_error(
      head + "timeline:\n  keys:\n    - {frame: 1, pose: {rotate: {degrees: 3, pivt: [0, 0]}}}\n",
      6, 46, "unknown key 'pivt'");
}

TEST(YamlReader, DuplicateKeys) {
  expect_one_error(head + "image: other.png\n", 4, 1, "duplicate key 'image'");
  expect_one_error(head + "canvas: {size: [1, 1], size: [2, 2]}\n", 4, 24,
                   "duplicate key 'size' in canvas (first given at line 4)");
}

TEST(YamlReader, WrongTypes) {
  expect_one_error(head + "canvas: {offset: [1, x]}\n", 4, 22,
                   "canvas.offset[1]: expected a number");
  expect_one_error(head + "canvas: {offset: [1, '2']}\n", 4, 22, "expected a number, got '2'");
  expect_one_error(head + "coordinates: fast\n", 4, 14, "coordinates: expected a map");
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1.5, pose: rest}\n", 6, 15,
                   "expected a whole number, got '1.5'");
  expect_one_error(head + "timeline: {keys: {frame: 1}}\n", 4, 18,
                   "timeline.keys: expected a list");
  expect_one_error(head + "coordinates: {method: mvc}\n", 4, 23,
                   "expected mean-value, harmonic or green, got 'mvc'");
}

TEST(YamlReader, MissingRequiredKeysAtTheParentMap) {
  expect_one_error("morphox: 1\ncage: [[0, 0], [1, 0], [0, 1]]\n", 1, 1,
                   "missing required key 'image'");
  expect_one_error(head + "timeline:\n  keys:\n    - pose: rest\n", 6, 7,
                   "missing required key 'frame' in timeline.keys[0]");
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: {rotate: {pivot: [0, 0]}}}\n",
                   6, 33, "missing required key 'degrees' in timeline.keys[0].pose.rotate");
}

TEST(YamlReader, EmptyValueReportedAtItsKey) {
  expect_one_error(head + "image2:\n", 4, 1, "unknown key 'image2'");
  expect_one_error(head + "sampling:\n  filter:\n", 5, 3, "sampling.filter: expected");
}

}  // namespace
}  // namespace morphox

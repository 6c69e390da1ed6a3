#pragma once
/// Internal to scene/ (the only folder that includes yaml-cpp): reading typed values out of
/// YAML nodes, with every problem recorded as a diagnostic and every field's position recorded
/// in Scene::locations.
///
/// yaml-cpp 0.7 pitfalls handled here: marks are 0-based; nodes are only ever
/// looked at through const references (a non-const operator[] inserts missing keys); duplicate
/// keys are accepted silently by yaml-cpp, so maps are iterated and checked by hand.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/scene.h"
#include "scene/enum_names.h"
#include "scene/scene_validate.h"

namespace morphox::yaml_io {

/// A yaml-cpp mark (0-based) as a 1-based location; line 0 for a null mark.
SourceLocation to_location(const YAML::Mark& mark);

/// A value in a map, with the key's position: yaml-cpp places an empty value's mark at the next
/// token, so problems with empty values are reported at their key instead.
struct Entry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
  SourceLocation where() const;
};

/// The checked entries of one map.
struct Fields {
  std::vector<Entry> entries;  ///< file order, unknown and repeated keys left out
  SourceLocation location;     ///< the map itself, for "missing key" errors
  const Entry* find(std::string_view key) const;
};

/// "a.b" from "a" and "b"; just "b" under the root (empty) path.
std::string join_path(const std::string& parent, std::string_view key);
/// "a[2]".
std::string index_path(const std::string& parent, std::size_t i);
/// How a path is named in messages: the root map has the empty path, "the scene".
std::string label(const std::string& path);
/// A node for a message: 'text', a list, a map or nothing.
std::string quoted_scalar(const YAML::Node& node);
/// A plain (unquoted) scalar: `'3'` is text, not a number.
bool is_plain_scalar(const YAML::Node& node);
/// The whole of `text` as a finite number ("+1.5" allowed).
bool parse_double(std::string_view text, double& out);
/// The whole of `text` as an int ("+3" allowed).
bool parse_int(std::string_view text, int& out);
/// A number as `ostream <<` writes it, for messages.
std::string format_number(double v);
/// `path` resolved against the scene's folder (absolute paths and an empty folder keep it).
std::string resolve_path(const std::string& base_dir, const std::string& path);

/// Reads values into a scene: each typed reader records the field's location, reports a
/// malformed value as a diagnostic and marks its path unparsed (then returns false).
class Reader {
 public:
  Reader(Scene& scene, std::vector<Diagnostic>& errors, UnparsedPaths& unparsed)
      : scene_(scene), errors_(errors), unparsed_(unparsed) {}

  Scene& scene() { return scene_; }

  /// The file's own lines: nodes past them were parsed from `--set` overrides
  /// (scene_overrides.h). 0 = unknown (every node counts as the file's).
  void set_file_lines(int lines) { file_lines_ = lines; }
  /// Whether `e` was written in the file rather than given by an override.
  bool from_file(const Entry& e) const;

  /// Records a problem; its field is the path the message starts with ("timeline.fps: …").
  void error(SourceLocation at, std::string message);
  /// Records a problem about `field`, for messages that do not start with its path.
  void error(SourceLocation at, std::string message, std::string field);
  void record(const std::string& path, SourceLocation at);

  /// Marks a field as malformed so validation does not report follow-on problems about it.
  /// Always returns false.
  bool fail(const std::string& path);

  /// Checks that `node` is a map with only `allowed` keys (any key when empty), each at most
  /// once.
  std::optional<Fields> map(const YAML::Node& node, SourceLocation at, const std::string& path,
                            std::initializer_list<std::string_view> allowed);
  std::optional<Fields> map(const Entry& e, const std::string& path,
                            std::initializer_list<std::string_view> allowed);

  /// The entry for `key`, or a "missing required key" error.
  const Entry* required(const Fields& fields, std::string_view key, const std::string& parent);

  bool number(const YAML::Node& node, SourceLocation at, const std::string& path, double& out);
  bool number(const Entry& e, const std::string& path, double& out);
  /// A number greater than 0.
  bool positive(const Entry& e, const std::string& path, double& out);
  bool integer(const YAML::Node& node, SourceLocation at, const std::string& path, int& out);
  bool integer(const Entry& e, const std::string& path, int& out);
  bool text(const Entry& e, const std::string& path, std::string& out);
  /// `true` or `false`.
  bool boolean(const Entry& e, const std::string& path, bool& out);
  /// A point [x, y].
  bool vec2(const YAML::Node& node, SourceLocation at, const std::string& path, Vec2& out);
  bool vec2(const Entry& e, const std::string& path, Vec2& out);
  /// Checks |value| ≤ kMaxCoordinate (scene_validate.h); vec2 and points check it for both
  /// numbers.
  bool within_coordinate_range(SourceLocation at, const std::string& path, double value);
  /// A list of points [[x, y], …].
  bool points(const YAML::Node& node, SourceLocation at, const std::string& path,
              std::vector<Vec2>& out);
  /// Checks that the value is a list.
  bool sequence(const Entry& e, const std::string& path);

  /// One of the spellings of `E` (enum_names.h).
  template <typename E>
  bool choice(const Entry& e, const std::string& path, E& out) {
    record(path, e.where());
    if (e.value.IsScalar()) {
      if (std::optional<E> value = enum_from_name<E>(e.value.Scalar())) {
        out = *value;
        return true;
      }
    }
    error(e.where(),
          path + ": expected " + enum_name_list<E>() + ", got " + quoted_scalar(e.value));
    return fail(path);
  }

 private:
  Scene& scene_;
  std::vector<Diagnostic>& errors_;
  UnparsedPaths& unparsed_;
  int file_lines_ = 0;
};

}  // namespace morphox::yaml_io

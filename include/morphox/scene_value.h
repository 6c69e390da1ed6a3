#pragma once
/// Scenes as data: the YAML structure of a scene file (maps, lists, numbers, text) built in
/// code, loaded as a scene file is, with every problem named by its field's path.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "morphox/export.h"
#include "morphox/load.h"
#include "morphox/scene.h"

namespace morphox {

/// One value of a scene document: null, true/false, a whole number, a number, text, a list or
/// a map (keys in order). What a YAML scene file holds, without its positions: text is always
/// text (the YAML file's `"24"`, not its `24`), whole numbers and numbers are distinct (a
/// key's `frame` takes a whole number; `24.0` is refused as it is in a file).
struct SceneValue {
  using List = std::vector<SceneValue>;
  using Map = std::vector<std::pair<std::string, SceneValue>>;
  std::variant<std::monostate, bool, std::int64_t, double, std::string, List, Map> value;

  SceneValue() = default;
  SceneValue(bool v) : value(v) {}
  SceneValue(int v) : value(std::int64_t(v)) {}
  SceneValue(std::int64_t v) : value(v) {}
  SceneValue(double v) : value(v) {}
  SceneValue(const char* v) : value(std::string(v)) {}
  SceneValue(std::string v) : value(std::move(v)) {}
  SceneValue(List v) : value(std::move(v)) {}
  SceneValue(Map v) : value(std::move(v)) {}

  bool is_null() const { return std::holds_alternative<std::monostate>(value); }
  /// The map's value for `key`, or nullptr (also when this is not a map).
  const SceneValue* find(std::string_view key) const;
  SceneValue* find(std::string_view key);
  bool operator==(const SceneValue&) const = default;
};

/// Loads, overrides, validates and completes the scene document `value` exactly as load_scene
/// does a file holding it: relative paths resolve against `base_dir` (empty = the current
/// folder), `cage: {trace: …}` is traced. Throws SceneError listing every problem, each with
/// `file` = `origin`, no line or column (location line 0) and `field` the path of the field it
/// is about (`timeline.keys[1].frame`; a missing key's path, `timeline.fps`; empty when it is
/// about no one field); an override's problems are named `--set KEY=VALUE` as load_scene
/// names them. The scene's recorded locations are all line 0, so later diagnostics (prepare's)
/// carry no position either.
MORPHOX_API Scene load_scene_value(const SceneValue& value, std::string_view origin = "<value>",
                                   const std::filesystem::path& base_dir = {},
                                   const LoadOptions& options = {});

/// The document in YAML `text`, as load_scene_string reads it: quoted scalars are text; a plain
/// scalar is null (`~`, `null`, nothing), true or false, a whole number (64-bit), a finite
/// number, or else text. Throws SceneError (file `origin`, at the error's line and column) for
/// text that is not YAML or holds what a document cannot (anchors are resolved; a map key that
/// is not text is refused).
MORPHOX_API SceneValue parse_scene_value(std::string_view text,
                                         std::string_view origin = "<string>");

/// `value` as YAML text (block style; lists of plain values in flow style, `[x, y]`) that
/// parse_scene_value reads back to the same value and load_scene_string loads as
/// load_scene_value loads `value`: text that would read as another kind of value is quoted,
/// numbers are written in the shortest form that reads back to the same double.
MORPHOX_API std::string format_scene_value(const SceneValue& value);

/// `value` with `overrides` applied as LoadOptions::overrides are (KEY=VALUE, in order) and its
/// relative paths (`image`, each layer's `image`, `output.path`) made absolute against
/// `base_dir` (empty = the current folder): a document that loads to the same scene from any
/// folder. Throws SceneError for an override that cannot be applied (as load_scene reports it).
MORPHOX_API SceneValue resolved_scene_value(SceneValue value, const std::filesystem::path& base_dir,
                                            const std::vector<std::string>& overrides = {});

}  // namespace morphox

#include "scene/scene_overrides.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "scene/yaml_reader.h"

namespace morphox {
namespace {

using yaml_io::label;

bool is_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// Parses `text` as if it started on 1-based line `line`.
YAML::Node load_at_line(const std::string& text, int line) {
  return YAML::Load(std::string(std::size_t(line - 1), '\n') + text);
}

std::optional<std::size_t> as_index(const std::string& key) {
  std::size_t value = 0;
  auto [ptr, ec] = std::from_chars(key.data(), key.data() + key.size(), value);
  if (key.empty() || ec != std::errc() || ptr != key.data() + key.size()) return std::nullopt;
  return value;
}

// Finds `key` in a map node; an invalid node when absent.
YAML::Node find_in_map(YAML::Node map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// Applies one override to `root`; returns an error message or "".
std::string apply_override(YAML::Node& root, const std::string& key_path,
                           const std::string& value_text, int line) {
  std::vector<OverrideStep> steps;
  if (std::string error = split_override_path(key_path, steps); !error.empty()) return error;
  YAML::Node value;
  try {
    value = load_at_line(value_text, line);
  } catch (const YAML::Exception& e) {
    return "invalid YAML value: " + e.msg;
  }
  if (root.IsNull()) root = load_at_line("{}", line);
  if (!root.IsMap()) return "the scene file is not a map, so it has no '" + key_path + "'";

  YAML::Node node = root;
  std::string walked;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const OverrideStep& step = steps[s];
    const bool last = s + 1 == steps.size();
    std::optional<std::size_t> index = step.index;
    if (!index && node.IsSequence()) index = as_index(step.key);
    const std::string here = step.bracketed ? walked + "[" + std::to_string(*step.index) + "]"
                                            : (walked.empty() ? step.key : walked + "." + step.key);
    if (index) {
      if (!node.IsSequence()) {
        return "'" + label(walked) + "' is not a sequence, so it has no item [" +
               std::to_string(*index) + "]";
      }
      if (*index >= node.size()) {
        return "'" + walked + "' has " + std::to_string(node.size()) + " item(s), so it has no [" +
               std::to_string(*index) + "] (sequence indices count from 0; items cannot be added)";
      }
      YAML::Node item = node[*index];
      if (last) {
        item = value;
        return "";
      }
      node.reset(item);  // rebinding: `=` would overwrite the node it refers to
    } else {
      if (node.IsNull()) node = load_at_line("{}", line);
      if (!node.IsMap()) {
        return "'" + label(walked) + "' is " +
               (node.IsSequence() ? std::string("a sequence: give an index, e.g. ") + walked + "[0]"
                                  : "a single value") +
               ", so it has no key '" + step.key + "'";
      }
      YAML::Node child = find_in_map(node, step.key);
      if (last || !child.IsDefined()) {
        // A fresh key node (placed on the override's line) and the new value or an empty map.
        YAML::Node replacement = last ? value : load_at_line("{}", line);
        if (child.IsDefined()) node.remove(step.key);
        node.force_insert(load_at_line(step.key, line), replacement);
        if (last) return "";
        child.reset(find_in_map(node, step.key));
      }
      node.reset(child);
    }
    walked = here;
  }
  return "";
}

}  // namespace

std::string split_override_path(const std::string& path, std::vector<OverrideStep>& steps) {
  std::size_t i = 0;
  bool expect_key = true;
  while (i < path.size()) {
    if (path[i] == '[') {
      std::size_t close = path.find(']', i);
      std::size_t value = 0;
      auto [ptr, ec] =
          std::from_chars(path.data() + i + 1, path.data() + std::min(close, path.size()), value);
      if (close == std::string::npos || close == i + 1 || ec != std::errc() ||
          ptr != path.data() + close) {
        return "'" + path + "': '[' must hold a sequence index, e.g. cage[0]";
      }
      if (steps.empty()) return "'" + path + "' must start with a key";
      steps.push_back({"", value, true});
      i = close + 1;
      expect_key = false;
      continue;
    }
    if (path[i] == '.') {
      if (expect_key) return "'" + path + "' has an empty key";
      ++i;
      expect_key = true;
      continue;
    }
    if (!expect_key) return "'" + path + "': expected '.' or '[' after '" + path.substr(0, i) + "'";
    std::size_t end = i;
    while (end < path.size() && is_key_char(path[end])) ++end;
    if (end == i) return "'" + path + "': unexpected '" + path.substr(i, 1) + "' in the key";
    OverrideStep step{path.substr(i, end - i), std::nullopt, false};
    steps.push_back(step);
    i = end;
    expect_key = false;
  }
  if (steps.empty() || expect_key) return "'" + path + "' has an empty key";
  return "";
}

int line_count(const std::string& text) {
  return int(std::count(text.begin(), text.end(), '\n')) + 1;
}

std::vector<OverrideLines> apply_overrides(YAML::Node& root,
                                           const std::vector<std::string>& overrides,
                                           int first_line, std::vector<Diagnostic>& errors) {
  std::vector<OverrideLines> applied;
  int next_line = first_line;
  for (const std::string& assignment : overrides) {
    const std::string name = "--set " + assignment;
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      errors.push_back({name, {}, "expected KEY=VALUE, e.g. coordinates.method=green"});
      continue;
    }
    const std::string value = assignment.substr(equals + 1);
    OverrideLines lines{next_line, next_line + line_count(value) - 1, name};
    next_line = lines.last + 2;
    if (std::string error = apply_override(root, assignment.substr(0, equals), value, lines.first);
        !error.empty()) {
      errors.push_back({name, {}, error});
      continue;
    }
    applied.push_back(lines);
  }
  return applied;
}

void attribute_to_overrides(std::vector<Diagnostic>& diagnostics,
                            const std::vector<OverrideLines>& lines) {
  for (Diagnostic& d : diagnostics) {
    for (const OverrideLines& l : lines) {
      if (d.location.line >= l.first && d.location.line <= l.last) {
        d.file = l.label;
        d.location = {};
      }
    }
  }
}

}  // namespace morphox

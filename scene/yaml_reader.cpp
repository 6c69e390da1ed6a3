#include "scene/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace morphox::yaml_io {

SourceLocation to_location(const YAML::Mark& mark) {
  if (mark.is_null()) return {};
  return {mark.line + 1, mark.column + 1};
}

SourceLocation Entry::where() const {
  return value.IsNull() ? to_location(key_node.Mark()) : to_location(value.Mark());
}

const Entry* Fields::find(std::string_view key) const {
  for (const Entry& e : entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

std::string label(const std::string& path) {
  return path.empty() ? "the scene" : path;
}

std::string quoted_scalar(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

bool is_plain_scalar(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() != "!";
}

bool parse_double(std::string_view text, double& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

bool parse_int(std::string_view text, int& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string resolve_path(const std::string& base_dir, const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_absolute() || base_dir.empty()) return path;
  return (fs::path(base_dir) / p).lexically_normal().string();
}

void Reader::error(SourceLocation at, std::string message) {
  // Every reader message starts with the field's path ("timeline.fps: …").
  const std::size_t colon = message.find(": ");
  std::string field = colon == std::string::npos ? std::string() : message.substr(0, colon);
  if (field.find(' ') != std::string::npos) field.clear();
  error(at, std::move(message), std::move(field));
}

void Reader::error(SourceLocation at, std::string message, std::string field) {
  errors_.push_back({scene_.file, at, std::move(message), std::move(field)});
}

bool Reader::from_file(const Entry& e) const {
  return file_lines_ == 0 || e.where().line <= file_lines_;
}

void Reader::record(const std::string& path, SourceLocation at) {
  scene_.locations[path] = at;
}

bool Reader::fail(const std::string& path) {
  unparsed_.insert(path);
  return false;
}

std::optional<Fields> Reader::map(const YAML::Node& node, SourceLocation at,
                                  const std::string& path,
                                  std::initializer_list<std::string_view> allowed) {
  record(path, at);
  if (!node.IsMap()) {
    error(at, label(path) + ": expected a map, got " + quoted_scalar(node));
    fail(path);
    return std::nullopt;
  }
  Fields fields;
  fields.location = at;
  std::vector<Entry> seen;  // every key so far, known or not, for duplicate detection
  for (auto it = node.begin(); it != node.end(); ++it) {
    // A copy: `it->first` lives in a proxy that dies with the statement.
    const YAML::Node key_node = it->first;
    SourceLocation key_at = to_location(key_node.Mark());
    if (!key_node.IsScalar()) {
      error(key_at, label(path) + ": keys must be plain words", path);
      continue;
    }
    Entry entry{key_node.Scalar(), key_node, it->second};
    auto first =
        std::find_if(seen.begin(), seen.end(), [&](const Entry& s) { return s.key == entry.key; });
    if (first != seen.end()) {
      error(key_at,
            "duplicate key '" + entry.key + "' in " + label(path) + " (first given at line " +
                std::to_string(to_location(first->key_node.Mark()).line) + ")",
            join_path(path, entry.key));
      continue;
    }
    seen.push_back(entry);
    bool known = allowed.size() == 0 ||
                 std::find(allowed.begin(), allowed.end(), entry.key) != allowed.end();
    if (!known) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      error(
          key_at,
          "unknown key '" + entry.key + "' in " + label(path) + " (expected one of: " + list + ")",
          join_path(path, entry.key));
      continue;
    }
    fields.entries.push_back(std::move(entry));
  }
  return fields;
}

std::optional<Fields> Reader::map(const Entry& e, const std::string& path,
                                  std::initializer_list<std::string_view> allowed) {
  return map(e.value, e.where(), path, allowed);
}

const Entry* Reader::required(const Fields& fields, std::string_view key,
                              const std::string& parent) {
  const Entry* e = fields.find(key);
  if (!e) {
    error(
        fields.location,
        "missing required key '" + std::string(key) + "'" + (parent.empty() ? "" : " in " + parent),
        join_path(parent, key));
    fail(join_path(parent, key));
  }
  return e;
}

bool Reader::number(const YAML::Node& node, SourceLocation at, const std::string& path,
                    double& out) {
  record(path, at);
  if (!is_plain_scalar(node) || !parse_double(node.Scalar(), out)) {
    error(at, path + ": expected a number, got " + quoted_scalar(node));
    return fail(path);
  }
  return true;
}
bool Reader::number(const Entry& e, const std::string& path, double& out) {
  return number(e.value, e.where(), path, out);
}

bool Reader::positive(const Entry& e, const std::string& path, double& out) {
  if (!number(e, path, out)) return false;
  if (out <= 0.0) {
    error(e.where(), path + ": must be greater than 0, got " + e.value.Scalar());
    return fail(path);
  }
  return true;
}

bool Reader::integer(const YAML::Node& node, SourceLocation at, const std::string& path, int& out) {
  record(path, at);
  if (!is_plain_scalar(node) || !parse_int(node.Scalar(), out)) {
    error(at, path + ": expected a whole number, got " + quoted_scalar(node));
    return fail(path);
  }
  return true;
}
bool Reader::integer(const Entry& e, const std::string& path, int& out) {
  return integer(e.value, e.where(), path, out);
}

bool Reader::text(const Entry& e, const std::string& path, std::string& out) {
  record(path, e.where());
  if (!e.value.IsScalar()) {
    error(e.where(), path + ": expected text, got " + quoted_scalar(e.value));
    return fail(path);
  }
  out = e.value.Scalar();
  return true;
}

bool Reader::boolean(const Entry& e, const std::string& path, bool& out) {
  record(path, e.where());
  const std::string text = e.value.IsScalar() ? e.value.Scalar() : "";
  if (text != "true" && text != "false") {
    error(e.where(), path + ": expected true or false, got " + quoted_scalar(e.value));
    return fail(path);
  }
  out = text == "true";
  return true;
}

bool Reader::vec2(const YAML::Node& node, SourceLocation at, const std::string& path, Vec2& out) {
  record(path, at);
  if (!node.IsSequence() || node.size() != 2) {
    error(at, path + ": expected a point [x, y], got " +
                  (node.IsSequence() ? "a list of " + std::to_string(node.size()) + " values"
                                     : quoted_scalar(node)));
    return fail(path);
  }
  bool ok = true;
  for (int i = 0; i < 2; ++i) {
    const SourceLocation item_at = to_location(node[i].Mark());
    double& v = i == 0 ? out.x : out.y;
    if (!number(node[i], item_at, index_path(path, i), v)) {
      ok = false;
    } else if (!within_coordinate_range(item_at, index_path(path, i), v)) {
      ok = false;
    }
  }
  return ok || fail(path);
}

bool Reader::within_coordinate_range(SourceLocation at, const std::string& path, double value) {
  if (std::abs(value) <= kMaxCoordinate) return true;
  error(at, path + ": " + format_number(value) + " is out of range (positions, offsets, radii " +
                "and scale factors must be within ±" + format_number(kMaxCoordinate) + ")");
  return fail(path);
}
bool Reader::vec2(const Entry& e, const std::string& path, Vec2& out) {
  return vec2(e.value, e.where(), path, out);
}

bool Reader::points(const YAML::Node& node, SourceLocation at, const std::string& path,
                    std::vector<Vec2>& out) {
  record(path, at);
  if (!node.IsSequence()) {
    error(at, path + ": expected a list of points [[x, y], …], got " + quoted_scalar(node));
    return fail(path);
  }
  bool ok = true;
  out.clear();
  for (std::size_t i = 0; i < node.size(); ++i) {
    Vec2 p;
    ok = vec2(node[i], to_location(node[i].Mark()), index_path(path, i), p) && ok;
    out.push_back(p);
  }
  return ok || fail(path);
}

bool Reader::sequence(const Entry& e, const std::string& path) {
  record(path, e.where());
  if (!e.value.IsSequence()) {
    error(e.where(), path + ": expected a list, got " + quoted_scalar(e.value));
    return fail(path);
  }
  return true;
}

}  // namespace morphox::yaml_io

#include "scene/scene_value.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "scene/scene_overrides.h"
#include "scene/yaml_reader.h"

namespace morphox {
namespace {

using yaml_io::to_location;

// A plain scalar as a value (YAML 1.2's core schema, narrowed to what the loader accepts:
// only `true` and `false` are booleans, so `True` stays the text the loader refuses).
SceneValue plain_scalar_value(const std::string& text) {
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") {
    return {};
  }
  if (text == "true") return true;
  if (text == "false") return false;
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  if (!digits.empty()) {
    std::int64_t i = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), i);
    if (ec == std::errc() && end == digits.data() + digits.size()) return i;
    double d = 0.0;
    auto [dend, dec] = std::from_chars(digits.data(), digits.data() + digits.size(), d);
    if (dec == std::errc() && dend == digits.data() + digits.size() && std::isfinite(d)) return d;
  }
  for (const char* inf : {".inf", ".Inf", ".INF"}) {
    const double value = std::numeric_limits<double>::infinity();
    if (text == inf || text == std::string("+") + inf) return value;
    if (text == std::string("-") + inf) return -value;
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return text;
}

// Whether `text` written plain would read back as text.
bool reads_as_text(const std::string& text) {
  return std::holds_alternative<std::string>(plain_scalar_value(text).value);
}

// The shortest text that reads back to `v`, always with a '.' or an exponent so that it reads
// as a number, not a whole number.
std::string number_text(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char text[32];
  auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  std::string out(text, end);
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

SceneValue value_of(const YAML::Node& node, std::string_view origin) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return {};
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") return node.Scalar();  // quoted: text
      return plain_scalar_value(node.Scalar());
    case YAML::NodeType::Sequence: {
      SceneValue::List items;
      for (const YAML::Node& item : node) items.push_back(value_of(item, origin));
      return items;
    }
    case YAML::NodeType::Map: {
      SceneValue::Map entries;
      for (auto it = node.begin(); it != node.end(); ++it) {
        const YAML::Node key = it->first;
        if (!key.IsScalar()) {
          throw SceneError({{std::string(origin), to_location(key.Mark()),
                             "a map key must be text, not a list or a map"}});
        }
        entries.emplace_back(key.Scalar(), value_of(it->second, origin));
      }
      return entries;
    }
  }
  return {};
}

bool is_plain_value(const SceneValue& v) {
  return !std::holds_alternative<SceneValue::List>(v.value) &&
         !std::holds_alternative<SceneValue::Map>(v.value);
}

void emit(YAML::Emitter& out, const SceneValue& v) {
  if (v.is_null()) {
    out << YAML::Null;
  } else if (const bool* b = std::get_if<bool>(&v.value)) {
    out << (*b ? "true" : "false");
  } else if (const std::int64_t* i = std::get_if<std::int64_t>(&v.value)) {
    out << std::to_string(*i);
  } else if (const double* d = std::get_if<double>(&v.value)) {
    out << number_text(*d);
  } else if (const std::string* s = std::get_if<std::string>(&v.value)) {
    if (reads_as_text(*s)) {
      out << *s;  // the emitter quotes what needs quoting as YAML
    } else {
      out << YAML::DoubleQuoted << *s;
    }
  } else if (const SceneValue::List* list = std::get_if<SceneValue::List>(&v.value)) {
    bool flat = true;
    for (const SceneValue& item : *list) flat = flat && is_plain_value(item);
    if (flat) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const SceneValue& item : *list) emit(out, item);
    out << YAML::EndSeq;
  } else if (const SceneValue::Map* map = std::get_if<SceneValue::Map>(&v.value)) {
    if (map->empty()) out << YAML::Flow;
    out << YAML::BeginMap;
    for (const auto& [key, item] : *map) {
      out << YAML::Key;
      if (reads_as_text(key)) {
        out << key;
      } else {
        out << YAML::DoubleQuoted << key;
      }
      out << YAML::Value;
      emit(out, item);
    }
    out << YAML::EndMap;
  }
}

// `path` as the loader resolves it against `base_dir`, made absolute.
void make_absolute(SceneValue* path, const std::filesystem::path& base_dir) {
  if (!path) return;
  std::string* text = std::get_if<std::string>(&path->value);
  if (!text || text->empty()) return;
  const std::filesystem::path p(*text);
  if (p.is_absolute()) return;
  *text = std::filesystem::absolute(base_dir / p).lexically_normal().string();
}

}  // namespace

const SceneValue* SceneValue::find(std::string_view key) const {
  const Map* map = std::get_if<Map>(&value);
  if (!map) return nullptr;
  for (const auto& [k, v] : *map) {
    if (k == key) return &v;
  }
  return nullptr;
}

SceneValue* SceneValue::find(std::string_view key) {
  return const_cast<SceneValue*>(std::as_const(*this).find(key));
}

YAML::Node yaml_node_of(const SceneValue& v) {
  if (v.is_null()) return YAML::Node(YAML::NodeType::Null);
  if (const bool* b = std::get_if<bool>(&v.value)) return YAML::Node(*b ? "true" : "false");
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v.value)) {
    return YAML::Node(std::to_string(*i));
  }
  if (const double* d = std::get_if<double>(&v.value)) return YAML::Node(number_text(*d));
  if (const std::string* s = std::get_if<std::string>(&v.value)) {
    YAML::Node text(*s);
    text.SetTag("!");  // as a quoted scalar: "24" is text (yaml_io::is_plain_scalar)
    return text;
  }
  if (const SceneValue::List* list = std::get_if<SceneValue::List>(&v.value)) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (const SceneValue& item : *list) node.push_back(yaml_node_of(item));
    return node;
  }
  YAML::Node node(YAML::NodeType::Map);
  for (const auto& [key, item] : std::get<SceneValue::Map>(v.value)) {
    node.force_insert(YAML::Node(key), yaml_node_of(item));
  }
  return node;
}

SceneValue parse_scene_value(std::string_view text, std::string_view origin) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw SceneError({{std::string(origin), to_location(e.mark), "invalid YAML: " + e.msg}});
  }
  return value_of(root, origin);
}

std::string format_scene_value(const SceneValue& value) {
  YAML::Emitter out;
  out.SetIndent(2);
  emit(out, value);
  return std::string(out.c_str()) + "\n";
}

SceneValue resolved_scene_value(SceneValue value, const std::filesystem::path& base_dir,
                                const std::vector<std::string>& overrides) {
  if (!overrides.empty()) {
    YAML::Node root = yaml_node_of(value);
    std::vector<Diagnostic> errors;
    apply_overrides(root, overrides, 1, errors);
    if (!errors.empty()) throw SceneError(std::move(errors));
    value = value_of(root, "");
  }
  make_absolute(value.find("image"), base_dir);
  if (SceneValue* output = value.find("output")) make_absolute(output->find("path"), base_dir);
  if (SceneValue* layers = value.find("layers")) {
    if (SceneValue::List* list = std::get_if<SceneValue::List>(&layers->value)) {
      for (SceneValue& layer : *list) make_absolute(layer.find("image"), base_dir);
    }
  }
  return value;
}

}  // namespace morphox

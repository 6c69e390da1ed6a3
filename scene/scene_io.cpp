#include "scene/scene_io.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <sstream>
#include <string_view>

#include "scene/easing.h"
#include "scene/frame_spec.h"
#include "scene/scene_validate.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Reading typed values out of YAML nodes, with every problem recorded as a diagnostic.
//
// yaml-cpp 0.7 pitfalls handled here (PIPELINE.md §6): marks are 0-based; nodes are only ever
// looked at through const references (a non-const operator[] inserts missing keys); duplicate
// keys are accepted silently by yaml-cpp, so maps are iterated and checked by hand.
// ---------------------------------------------------------------------------------------------

SourceLocation to_location(const YAML::Mark& mark) {
  if (mark.is_null()) return {};
  return {mark.line + 1, mark.column + 1};
}

// A value in a map, with the key's position: yaml-cpp places an empty value's mark at the next
// token, so problems with empty values are reported at their key instead.
struct Entry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
  SourceLocation where() const {
    return value.IsNull() ? to_location(key_node.Mark()) : to_location(value.Mark());
  }
};

struct Fields {
  std::vector<Entry> entries;  // file order, unknown and repeated keys left out
  SourceLocation location;     // the map itself, for "missing key" errors
  const Entry* find(std::string_view key) const {
    for (const Entry& e : entries) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }
};

std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

// How a path is named in messages: the root map has the empty path.
std::string label(const std::string& path) {
  return path.empty() ? "the scene" : path;
}

std::string quoted_scalar(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

// A plain (unquoted) scalar: `'3'` is text, not a number.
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

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

template <typename E>
struct EnumName {
  std::string_view name;
  E value;
};

template <typename E, std::size_t N>
std::string expected_list(const EnumName<E> (&names)[N]) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += (i + 1 == N) ? " or " : ", ";
    out += names[i].name;
  }
  return out;
}

class Reader {
 public:
  Reader(Scene& scene, std::vector<Diagnostic>& errors, UnparsedPaths& unparsed)
      : scene_(scene), errors_(errors), unparsed_(unparsed) {}

  Scene& scene() { return scene_; }

  void error(SourceLocation at, std::string message) {
    errors_.push_back({scene_.file, at, std::move(message)});
  }

  void record(const std::string& path, SourceLocation at) { scene_.locations[path] = at; }

  // Marks a field as malformed so validation does not report follow-on problems about it.
  bool fail(const std::string& path) {
    unparsed_.insert(path);
    return false;
  }

  // Checks that `node` is a map with only `allowed` keys, each at most once.
  std::optional<Fields> map(const YAML::Node& node, SourceLocation at, const std::string& path,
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
      const YAML::Node& key_node = it->first;
      SourceLocation key_at = to_location(key_node.Mark());
      if (!key_node.IsScalar()) {
        error(key_at, label(path) + ": keys must be plain words");
        continue;
      }
      Entry entry{key_node.Scalar(), key_node, it->second};
      auto first = std::find_if(seen.begin(), seen.end(),
                                [&](const Entry& s) { return s.key == entry.key; });
      if (first != seen.end()) {
        error(key_at, "duplicate key '" + entry.key + "' in " + label(path) +
                          " (first given at line " +
                          std::to_string(to_location(first->key_node.Mark()).line) + ")");
        continue;
      }
      seen.push_back(entry);
      bool known = allowed.size() == 0 ||
                   std::find(allowed.begin(), allowed.end(), entry.key) != allowed.end();
      if (!known) {
        std::string list;
        for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        error(key_at, "unknown key '" + entry.key + "' in " + label(path) +
                          " (expected one of: " + list + ")");
        continue;
      }
      fields.entries.push_back(std::move(entry));
    }
    return fields;
  }

  std::optional<Fields> map(const Entry& e, const std::string& path,
                            std::initializer_list<std::string_view> allowed) {
    return map(e.value, e.where(), path, allowed);
  }

  const Entry* required(const Fields& fields, std::string_view key, const std::string& parent) {
    const Entry* e = fields.find(key);
    if (!e) {
      error(fields.location, "missing required key '" + std::string(key) + "'" +
                                 (parent.empty() ? "" : " in " + parent));
      fail(join_path(parent, key));
    }
    return e;
  }

  bool number(const YAML::Node& node, SourceLocation at, const std::string& path, double& out) {
    record(path, at);
    if (!is_plain_scalar(node) || !parse_double(node.Scalar(), out)) {
      error(at, path + ": expected a number, got " + quoted_scalar(node));
      return fail(path);
    }
    return true;
  }
  bool number(const Entry& e, const std::string& path, double& out) {
    return number(e.value, e.where(), path, out);
  }

  bool positive(const Entry& e, const std::string& path, double& out) {
    if (!number(e, path, out)) return false;
    if (out <= 0.0) {
      error(e.where(), path + ": must be greater than 0, got " + e.value.Scalar());
      return fail(path);
    }
    return true;
  }

  bool integer(const YAML::Node& node, SourceLocation at, const std::string& path, int& out) {
    record(path, at);
    if (!is_plain_scalar(node) || !parse_int(node.Scalar(), out)) {
      error(at, path + ": expected a whole number, got " + quoted_scalar(node));
      return fail(path);
    }
    return true;
  }
  bool integer(const Entry& e, const std::string& path, int& out) {
    return integer(e.value, e.where(), path, out);
  }

  bool text(const Entry& e, const std::string& path, std::string& out) {
    record(path, e.where());
    if (!e.value.IsScalar()) {
      error(e.where(), path + ": expected text, got " + quoted_scalar(e.value));
      return fail(path);
    }
    out = e.value.Scalar();
    return true;
  }

  bool vec2(const YAML::Node& node, SourceLocation at, const std::string& path, Vec2& out) {
    record(path, at);
    if (!node.IsSequence() || node.size() != 2) {
      error(at, path + ": expected a point [x, y], got " +
                    (node.IsSequence() ? "a list of " + std::to_string(node.size()) + " values"
                                       : quoted_scalar(node)));
      return fail(path);
    }
    bool ok = number(node[0], to_location(node[0].Mark()), index_path(path, 0), out.x);
    ok = number(node[1], to_location(node[1].Mark()), index_path(path, 1), out.y) && ok;
    return ok || fail(path);
  }
  bool vec2(const Entry& e, const std::string& path, Vec2& out) {
    return vec2(e.value, e.where(), path, out);
  }

  bool points(const YAML::Node& node, SourceLocation at, const std::string& path,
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

  bool sequence(const Entry& e, const std::string& path) {
    record(path, e.where());
    if (!e.value.IsSequence()) {
      error(e.where(), path + ": expected a list, got " + quoted_scalar(e.value));
      return fail(path);
    }
    return true;
  }

  template <typename E, std::size_t N>
  bool choice(const Entry& e, const std::string& path, const EnumName<E> (&names)[N], E& out) {
    record(path, e.where());
    if (e.value.IsScalar()) {
      for (const auto& n : names) {
        if (e.value.Scalar() == n.name) {
          out = n.value;
          return true;
        }
      }
    }
    error(e.where(),
          path + ": expected " + expected_list(names) + ", got " + quoted_scalar(e.value));
    return fail(path);
  }

 private:
  Scene& scene_;
  std::vector<Diagnostic>& errors_;
  UnparsedPaths& unparsed_;
};

// ---------------------------------------------------------------------------------------------
// Enumerations as spelled in scene files.
// ---------------------------------------------------------------------------------------------

constexpr EnumName<CoordinateMethod> method_names[] = {{"mean-value", CoordinateMethod::mean_value},
                                                       {"harmonic", CoordinateMethod::harmonic},
                                                       {"green", CoordinateMethod::green}};
constexpr EnumName<Mapping> mapping_names[] = {{"forward", Mapping::forward},
                                               {"inverse", Mapping::inverse}};
constexpr EnumName<Exterior> exterior_names[] = {{"deform", Exterior::deform},
                                                 {"clear", Exterior::clear}};
constexpr EnumName<Filter> filter_names[] = {{"nearest", Filter::nearest},
                                             {"bilinear", Filter::bilinear},
                                             {"bicubic", Filter::bicubic},
                                             {"ewa", Filter::ewa}};
constexpr EnumName<Interpolation> interpolation_names[] = {
    {"step", Interpolation::step},
    {"linear", Interpolation::linear},
    {"catmull-rom", Interpolation::catmull_rom},
    {"tcb", Interpolation::tcb},
    {"arap", Interpolation::arap}};
constexpr EnumName<Pass> pass_names[] = {
    {"rgba", Pass::rgba}, {"st", Pass::st}, {"coverage", Pass::coverage}, {"motion", Pass::motion}};
constexpr EnumName<OutputDepth> depth_names[] = {{"8", OutputDepth::uint8},
                                                 {"16", OutputDepth::uint16},
                                                 {"half", OutputDepth::half},
                                                 {"float", OutputDepth::float32}};

std::string resolve_path(const std::string& base_dir, const std::string& path) {
  fs::path p(path);
  if (p.is_absolute() || base_dir.empty()) return path;
  return (fs::path(base_dir) / p).lexically_normal().string();
}

// ---------------------------------------------------------------------------------------------
// Sections of the scene file.
// ---------------------------------------------------------------------------------------------

void read_canvas(Reader& r, const Entry& e) {
  auto fields = r.map(e, "canvas", {"size", "offset", "background"});
  if (!fields) return;
  CanvasSettings& canvas = r.scene().canvas;
  if (const Entry* size = fields->find("size")) {
    const std::string path = "canvas.size";
    r.record(path, size->where());
    std::array<int, 2> wh{0, 0};
    if (!size->value.IsSequence() || size->value.size() != 2) {
      r.error(size->where(),
              path + ": expected [width, height], got " + quoted_scalar(size->value));
      r.fail(path);
    } else {
      bool ok = true;
      for (std::size_t i = 0; i < 2; ++i) {
        const YAML::Node& v = size->value[i];
        SourceLocation at = to_location(v.Mark());
        if (!r.integer(v, at, index_path(path, i), wh[i])) {
          ok = false;
        } else if (wh[i] <= 0) {
          r.error(at, path + ": width and height must be greater than 0, got " + v.Scalar());
          ok = false;
        }
      }
      if (ok) canvas.size = wh;
    }
  }
  if (const Entry* offset = fields->find("offset")) r.vec2(*offset, "canvas.offset", canvas.offset);
  if (const Entry* bg = fields->find("background")) {
    const std::string path = "canvas.background";
    r.record(path, bg->where());
    if (!bg->value.IsSequence() || bg->value.size() != 4) {
      r.error(bg->where(),
              path + ": expected 4 numbers [r, g, b, a], got " +
                  (bg->value.IsSequence() ? std::to_string(bg->value.size()) + " values"
                                          : quoted_scalar(bg->value)));
      r.fail(path);
    } else {
      for (std::size_t i = 0; i < 4; ++i) {
        double v = 0.0;
        if (r.number(bg->value[i], to_location(bg->value[i].Mark()), index_path(path, i), v)) {
          canvas.background[i] = float(v);
        }
      }
    }
  }
}

void read_groups(Reader& r, const Entry& e) {
  auto fields = r.map(e, "groups", {});
  if (!fields) return;
  for (const Entry& g : fields->entries) {
    const std::string path = join_path("groups", g.key);
    if (!r.sequence(g, path)) continue;
    std::vector<int> members;
    for (std::size_t i = 0; i < g.value.size(); ++i) {
      int index = 0;
      if (r.integer(g.value[i], to_location(g.value[i].Mark()), index_path(path, i), index)) {
        members.push_back(index);
      } else {
        r.fail(path);
      }
    }
    r.scene().groups[g.key] = std::move(members);
  }
}

void read_coordinates(Reader& r, const Entry& e) {
  auto fields = r.map(e, "coordinates", {"method", "mapping", "exterior", "mesh", "green"});
  if (!fields) return;
  CoordinateSettings& c = r.scene().coordinates;
  if (const Entry* m = fields->find("method"))
    r.choice(*m, "coordinates.method", method_names, c.method);
  if (const Entry* m = fields->find("mapping")) {
    r.choice(*m, "coordinates.mapping", mapping_names, c.mapping);
  }
  // The exterior default depends on the method: mean value coordinates are defined everywhere,
  // harmonic and green ones only inside the cage.
  c.exterior = c.method == CoordinateMethod::mean_value ? Exterior::deform : Exterior::clear;
  if (const Entry* x = fields->find("exterior")) {
    r.choice(*x, "coordinates.exterior", exterior_names, c.exterior);
  }
  if (const Entry* mesh = fields->find("mesh")) {
    if (auto mf = r.map(*mesh, "coordinates.mesh", {"spacing", "tolerance"})) {
      if (const Entry* s = mf->find("spacing")) {
        r.positive(*s, "coordinates.mesh.spacing", c.mesh.spacing);
      }
      if (const Entry* t = mf->find("tolerance")) {
        r.positive(*t, "coordinates.mesh.tolerance", c.mesh.tolerance);
      }
    }
  }
  if (const Entry* green = fields->find("green")) {
    if (auto gf = r.map(*green, "coordinates.green", {"open_edges"})) {
      if (const Entry* edges = gf->find("open_edges")) {
        const std::string path = "coordinates.green.open_edges";
        if (r.sequence(*edges, path)) {
          for (std::size_t i = 0; i < edges->value.size(); ++i) {
            const YAML::Node& v = edges->value[i];
            int edge = 0;
            if (r.integer(v, to_location(v.Mark()), index_path(path, i), edge)) {
              c.green.open_edges.push_back(edge);
            } else {
              r.fail(path);
            }
          }
        }
      }
    }
  }
}

void read_sampling(Reader& r, const Entry& e) {
  auto fields = r.map(e, "sampling", {"filter", "feather"});
  if (!fields) return;
  if (const Entry* f = fields->find("filter")) {
    r.choice(*f, "sampling.filter", filter_names, r.scene().sampling.filter);
  }
  if (const Entry* f = fields->find("feather")) {
    double value = 0.0;
    if (r.number(*f, "sampling.feather", value)) {
      if (!(value >= 0.0 && value <= 1e4)) {
        r.error(f->where(),
                "sampling.feather: must be from 0 to 10000 pixels, got " + f->value.Scalar());
        r.fail("sampling.feather");
      } else {
        r.scene().sampling.feather = value;
      }
    }
  }
}

// 24, 29.97, "24000/1001". Decimals that are the usual spellings of the NTSC rates (23.976,
// 29.97, 59.94, …: N·1000/1001 rounded) become N·1000/1001; other decimals are taken exactly.
bool read_fps(Reader& r, const Entry& e) {
  const std::string path = "timeline.fps";
  r.record(path, e.where());
  Rational& fps = r.scene().timeline.fps;
  const std::string text = e.value.IsScalar() ? e.value.Scalar() : "";
  auto bad = [&](const std::string& why) {
    r.error(e.where(), path + ": " + why);
    return r.fail(path);
  };
  if (!e.value.IsScalar())
    return bad("expected a frame rate (24, 29.97 or 24000/1001), got " + quoted_scalar(e.value));
  if (auto slash = text.find('/'); slash != std::string::npos) {
    int num = 0;
    int den = 0;
    if (!parse_int(text.substr(0, slash), num) || !parse_int(text.substr(slash + 1), den)) {
      return bad("expected a frame rate (24, 29.97 or 24000/1001), got '" + text + "'");
    }
    if (num <= 0 || den <= 0) return bad("frame rate must be greater than 0, got '" + text + "'");
    int g = std::gcd(num, den);
    fps = {num / g, den / g};
    return true;
  }
  double value = 0.0;
  if (!is_plain_scalar(e.value) || !parse_double(text, value)) {
    return bad("expected a frame rate (24, 29.97 or 24000/1001), got '" + text + "'");
  }
  if (value <= 0.0) return bad("frame rate must be greater than 0, got '" + text + "'");
  if (value > 1e6) return bad("frame rate is too large: '" + text + "'");
  if (value == std::floor(value)) {
    fps = {int(value), 1};
    return true;
  }
  const double ntsc = std::round(value * 1.001);
  if (ntsc >= 1.0 && std::abs(ntsc * 1000.0 / 1001.0 - value) < 0.005) {
    fps = {int(ntsc) * 1000, 1001};
    return true;
  }
  // Exact decimal: digits after the point give the denominator (capped to stay in int).
  auto point = text.find('.');
  int decimals = point == std::string::npos ? 0 : int(text.size() - point - 1);
  if (text.find_first_of("eE") != std::string::npos || decimals > 6) {
    return bad("frame rate '" + text + "' has too many decimals; write it as a ratio N/D");
  }
  int den = 1;
  for (int i = 0; i < decimals; ++i) den *= 10;
  int num = int(std::llround(value * den));
  int g = std::gcd(num, den);
  fps = {num / g, den / g};
  return true;
}

bool read_ease(Reader& r, const Entry& e, const std::string& path, Easing& out) {
  r.record(path, e.where());
  if (e.value.IsScalar()) {
    if (auto easing = easing_from_keyword(e.value.Scalar())) {
      out = *easing;
      return true;
    }
  } else if (e.value.IsSequence() && e.value.size() == 4) {
    std::array<double, 4> b{};
    bool ok = true;
    for (std::size_t i = 0; i < 4; ++i) {
      const YAML::Node& v = e.value[i];
      ok = r.number(v, to_location(v.Mark()), index_path(path, i), b[i]) && ok;
    }
    if (!ok) return r.fail(path);
    for (std::size_t i : {0u, 2u}) {
      if (b[i] < 0.0 || b[i] > 1.0) {
        r.error(to_location(e.value[i].Mark()), path + ": x" + std::to_string(i / 2 + 1) +
                                                    " must lie in [0, 1], got " +
                                                    format_number(b[i]));
        ok = false;
      }
    }
    if (!ok) return r.fail(path);
    out.bezier = b;
    return true;
  }
  r.error(e.where(), path +
                         ": expected linear, ease, ease-in, ease-out, ease-in-out or "
                         "[x1, y1, x2, y2], got " +
                         quoted_scalar(e.value));
  return r.fail(path);
}

// `from:` in a pose map: rest | previous | key N.
void read_pose_base(Reader& r, const Entry& e, const std::string& path, PoseSpec& pose) {
  r.record(path, e.where());
  if (e.value.IsScalar()) {
    const std::string& s = e.value.Scalar();
    if (s == "rest") {
      pose.base = PoseSpec::Base::rest;
      return;
    }
    if (s == "previous") {
      pose.base = PoseSpec::Base::previous;
      return;
    }
    std::string_view rest = s;
    if (rest.starts_with("key ")) {
      rest.remove_prefix(4);
      while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
      int frame = 0;
      if (parse_int(rest, frame)) {
        pose.base = PoseSpec::Base::key;
        pose.base_key_frame = frame;
        return;
      }
    }
  }
  r.error(e.where(), path + ": expected rest, previous or 'key N' (N = a key's frame), got " +
                         quoted_scalar(e.value));
  r.fail(path);
}

// The optional `pivot` and `group` shared by several operations.
void read_pivot_and_group(Reader& r, const Fields& f, const std::string& path, PoseOperation& op) {
  if (const Entry* pivot = f.find("pivot")) {
    Vec2 p;
    if (r.vec2(*pivot, join_path(path, "pivot"), p)) op.pivot = p;
  }
  if (const Entry* group = f.find("group")) r.text(*group, join_path(path, "group"), op.group);
}

bool read_operation(Reader& r, const Entry& e, const std::string& path, PoseOperation& op) {
  using Kind = PoseOperation::Kind;
  op.location = e.where();
  r.record(path, op.location);
  if (e.key == "translate") {
    op.kind = Kind::translate;
    // [dx, dy], or {by: [dx, dy], group: name} to name a group.
    if (e.value.IsSequence()) return r.vec2(e, path, op.offset);
    auto f = r.map(e, path, {"by", "group"});
    if (!f) return false;
    const Entry* by = r.required(*f, "by", path);
    bool ok = by && r.vec2(*by, join_path(path, "by"), op.offset);
    if (const Entry* group = f->find("group")) r.text(*group, join_path(path, "group"), op.group);
    return ok;
  }
  if (e.key == "rotate") {
    op.kind = Kind::rotate;
    auto f = r.map(e, path, {"degrees", "pivot", "group"});
    if (!f) return false;
    const Entry* degrees = r.required(*f, "degrees", path);
    bool ok = degrees && r.number(*degrees, join_path(path, "degrees"), op.degrees);
    read_pivot_and_group(r, *f, path, op);
    return ok;
  }
  if (e.key == "scale") {
    op.kind = Kind::scale;
    auto f = r.map(e, path, {"by", "pivot", "group"});
    if (!f) return false;
    bool ok = false;
    if (const Entry* by = r.required(*f, "by", path)) {
      const std::string by_path = join_path(path, "by");
      if (by->value.IsSequence()) {
        ok = r.vec2(*by, by_path, op.factor);
      } else {
        double s = 1.0;
        ok = r.number(*by, by_path, s);
        op.factor = {s, s};
      }
    }
    read_pivot_and_group(r, *f, path, op);
    return ok;
  }
  if (e.key == "move") {
    op.kind = Kind::move;
    // Keys are vertex indices (or `group`), so any key is allowed by the map reader.
    auto f = r.map(e, path, {});
    if (!f) return false;
    bool ok = true;
    for (const Entry& m : f->entries) {
      if (m.key == "group") {
        r.text(m, join_path(path, "group"), op.group);
        continue;
      }
      const std::string move_path = join_path(path, m.key);
      SourceLocation key_at = to_location(m.key_node.Mark());
      r.record(move_path, key_at);
      int index = 0;
      if (!parse_int(m.key, index)) {
        r.error(key_at, path + ": keys must be vertex indices (0, 1, …), got '" + m.key + "'");
        ok = r.fail(move_path);
        continue;
      }
      Vec2 offset;
      if (r.vec2(m.value, m.where(), move_path + ".offset", offset)) {
        op.moves.emplace_back(index, offset);
      } else {
        ok = false;
      }
    }
    return ok;
  }
  if (e.key == "circle" || e.key == "regular") {
    const bool regular = e.key == "regular";
    op.kind = regular ? Kind::regular : Kind::circle;
    auto f = regular ? r.map(e, path, {"center", "radius", "rotation", "group"})
                     : r.map(e, path, {"center", "radius", "group"});
    if (!f) return false;
    const Entry* center = r.required(*f, "center", path);
    bool ok = center && r.vec2(*center, join_path(path, "center"), op.center);
    const Entry* radius = r.required(*f, "radius", path);
    ok = radius && r.positive(*radius, join_path(path, "radius"), op.radius) && ok;
    if (regular) {
      if (const Entry* rot = f->find("rotation")) {
        ok = r.number(*rot, join_path(path, "rotation"), op.degrees) && ok;
      }
    }
    if (const Entry* group = f->find("group")) r.text(*group, join_path(path, "group"), op.group);
    return ok;
  }
  return false;  // unreachable: the pose map only lets operation names through
}

void read_pose(Reader& r, const Entry& e, const std::string& path, PoseSpec& pose) {
  pose.location = e.where();
  r.record(path, pose.location);
  if (e.value.IsScalar()) {
    if (e.value.Scalar() == "rest") {
      pose.base = PoseSpec::Base::rest;
      return;
    }
    if (e.value.Scalar() == "previous") {
      pose.base = PoseSpec::Base::previous;
      return;
    }
  }
  if (e.value.IsSequence()) {
    pose.base = PoseSpec::Base::vertices;
    r.points(e.value, pose.location, path, pose.vertices);
    return;
  }
  if (!e.value.IsMap()) {
    r.error(pose.location, path +
                               ": expected rest, previous, a list of vertices or a map of "
                               "operations, got " +
                               quoted_scalar(e.value));
    r.fail(path);
    return;
  }
  auto f = r.map(e, path, {"from", "translate", "rotate", "scale", "move", "circle", "regular"});
  if (!f) return;
  for (const Entry& field : f->entries) {
    if (field.key == "from") {
      read_pose_base(r, field, join_path(path, "from"), pose);
      continue;
    }
    PoseOperation op;
    if (read_operation(r, field, join_path(path, field.key), op)) {
      pose.operations.push_back(std::move(op));
    } else {
      r.fail(path);
    }
  }
}

void read_key(Reader& r, const YAML::Node& node, const std::string& path, Key& key) {
  key.location = to_location(node.Mark());
  auto f = r.map(node, key.location, path,
                 {"frame", "pose", "interpolation", "ease", "tension", "continuity", "bias"});
  if (!f) return;
  if (const Entry* frame = r.required(*f, "frame", path)) {
    r.integer(*frame, join_path(path, "frame"), key.frame);
  }
  if (const Entry* pose = r.required(*f, "pose", path)) {
    read_pose(r, *pose, join_path(path, "pose"), key.pose);
  }
  if (const Entry* interp = f->find("interpolation")) {
    Interpolation value = Interpolation::linear;
    if (r.choice(*interp, join_path(path, "interpolation"), interpolation_names, value)) {
      key.interpolation = value;
    }
  }
  if (const Entry* ease = f->find("ease")) read_ease(r, *ease, join_path(path, "ease"), key.ease);
  auto tcb = [&](const char* name, double& out) {
    const Entry* entry = f->find(name);
    if (!entry) return;
    const std::string p = join_path(path, name);
    if (!r.number(*entry, p, out)) return;
    if (out < -1.0 || out > 1.0) {
      r.error(entry->where(), p + ": must lie in [-1, 1], got " + entry->value.Scalar());
      r.fail(p);
    }
  };
  tcb("tension", key.tcb.tension);
  tcb("continuity", key.tcb.continuity);
  tcb("bias", key.tcb.bias);
}

void read_timeline(Reader& r, const Entry& e) {
  auto f = r.map(e, "timeline", {"fps", "frames", "interpolation", "keys"});
  if (!f) return;
  Timeline& t = r.scene().timeline;
  if (const Entry* fps = f->find("fps")) read_fps(r, *fps);
  if (const Entry* interp = f->find("interpolation")) {
    r.choice(*interp, "timeline.interpolation", interpolation_names, t.interpolation);
  }
  if (const Entry* keys = f->find("keys")) {
    if (r.sequence(*keys, "timeline.keys")) {
      for (std::size_t i = 0; i < keys->value.size(); ++i) {
        Key key;
        read_key(r, keys->value[i], index_path("timeline.keys", i), key);
        t.keys.push_back(std::move(key));
      }
    }
  }
  if (const Entry* frames = f->find("frames")) {
    const std::string path = "timeline.frames";
    if (r.text(*frames, path, t.frames_spec)) {
      FrameSpecResult spec = parse_frame_spec(t.frames_spec);
      if (spec.ok()) {
        t.frames = std::move(spec.frames);
      } else {
        r.error(frames->where(), path + ": " + spec.error);
        r.fail(path);
      }
    }
  }
}

// Default output depth per format: 8-bit for the integer formats, half for EXR.
std::optional<OutputDepth> default_depth(const std::string& extension) {
  if (extension == ".png" || extension == ".tif" || extension == ".tiff" || extension == ".jpg" ||
      extension == ".jpeg") {
    return OutputDepth::uint8;
  }
  if (extension == ".exr") return OutputDepth::half;
  return std::nullopt;
}

bool depth_allowed(const std::string& extension, OutputDepth depth) {
  switch (depth) {
    case OutputDepth::uint8:
      return extension != ".exr";
    case OutputDepth::uint16:
      return extension == ".png" || extension == ".tif" || extension == ".tiff";
    case OutputDepth::half:
      return extension == ".exr";
    case OutputDepth::float32:
      return extension == ".exr" || extension == ".tif" || extension == ".tiff";
  }
  return false;
}

std::string allowed_depths(const std::string& extension) {
  if (extension == ".png") return "8 or 16";
  if (extension == ".exr") return "half or float";
  if (extension == ".tif" || extension == ".tiff") return "8, 16 or float";
  return "8";
}

// output.motion_blur: {shutter: fraction of the frame interval in [0, 1], samples: 1 to 256}.
void read_motion_blur(Reader& r, const Entry& e, MotionBlurSettings& blur) {
  const std::string path = "output.motion_blur";
  auto f = r.map(e, path, {"shutter", "samples"});
  if (!f) return;
  if (const Entry* shutter = f->find("shutter")) {
    const std::string p = join_path(path, "shutter");
    double value = 0.0;
    if (r.number(*shutter, p, value)) {
      if (value < 0.0 || value > 1.0) {
        r.error(shutter->where(),
                p + ": must lie in [0, 1] (a fraction of the frame interval), got " +
                    shutter->value.Scalar());
        r.fail(p);
      } else {
        blur.shutter = value;
      }
    }
  }
  if (const Entry* samples = f->find("samples")) {
    const std::string p = join_path(path, "samples");
    int value = 1;
    if (r.integer(*samples, p, value)) {
      if (value < 1 || value > 256) {
        r.error(samples->where(), p + ": must be from 1 to 256, got " + samples->value.Scalar());
        r.fail(p);
      } else {
        blur.samples = value;
      }
    }
  }
}

void read_output(Reader& r, const Entry& e) {
  auto f = r.map(e, "output", {"path", "depth", "passes", "motion_blur"});
  if (!f) return;
  Scene& scene = r.scene();
  OutputSettings& out = scene.output;
  scene.output_location = f->location;
  std::string extension;
  if (const Entry* path = f->find("path")) {
    std::string value;
    if (r.text(*path, "output.path", value)) {
      extension = lower(fs::path(value).extension().string());
      if (value.empty()) {
        r.error(path->where(), "output.path: must not be empty");
        r.fail("output.path");
      } else if (!default_depth(extension)) {
        r.error(path->where(), "output.path: unsupported image format '" + extension +
                                   "' (expected .png, .exr, .tif, .tiff, .jpg or .jpeg)");
        r.fail("output.path");
        extension.clear();
      } else {
        out.path = resolve_path(scene.base_dir, value);
        out.depth = *default_depth(extension);
      }
    }
  }
  if (const Entry* depth = f->find("depth")) {
    OutputDepth value = OutputDepth::uint8;
    if (r.choice(*depth, "output.depth", depth_names, value)) {
      if (!extension.empty() && !depth_allowed(extension, value)) {
        r.error(depth->where(), "output.depth: " + depth->value.Scalar() + " is not valid for " +
                                    extension + " (expected " + allowed_depths(extension) + ")");
        r.fail("output.depth");
      } else {
        out.depth = value;
      }
    }
  }
  if (const Entry* passes = f->find("passes")) {
    const std::string path = "output.passes";
    if (r.sequence(*passes, path)) {
      out.passes.clear();
      for (std::size_t i = 0; i < passes->value.size(); ++i) {
        const std::string item_path = index_path(path, i);
        Entry item{item_path, passes->value[i], passes->value[i]};
        Pass pass = Pass::rgba;
        if (!r.choice(item, item_path, pass_names, pass)) continue;
        if (std::find(out.passes.begin(), out.passes.end(), pass) != out.passes.end()) {
          r.error(item.where(), path + ": pass '" + item.value.Scalar() + "' is listed twice");
          continue;
        }
        if (pass != Pass::rgba && !extension.empty() && extension != ".exr") {
          r.error(item.where(), path + ": pass '" + item.value.Scalar() +
                                    "' needs an .exr output (output.path is " + extension + ")");
          continue;
        }
        out.passes.push_back(pass);
      }
    }
  }
  if (const Entry* blur = f->find("motion_blur")) read_motion_blur(r, *blur, out.motion_blur);
}

void read_scene(Reader& r, const YAML::Node& root) {
  Scene& scene = r.scene();
  if (!root.IsDefined() || root.IsNull()) {
    r.error({1, 1}, "the scene is empty (expected at least 'morphox: 1', 'image' and 'cage')");
    r.fail("cage");
    return;
  }
  auto f = r.map(root, to_location(root.Mark()), "",
                 {"morphox", "image", "image_colorspace", "canvas", "cage", "groups", "coordinates",
                  "sampling", "timeline", "output"});
  if (!f) {
    r.fail("cage");
    return;
  }

  if (const Entry* version = r.required(*f, "morphox", "")) {
    int v = 0;
    if (r.integer(*version, "morphox", v)) {
      scene.version = v;
      if (v != 1) {
        r.error(version->where(), "morphox: scene format version " + std::to_string(v) +
                                      " is not supported (this program reads version 1)");
      }
    }
  }
  if (const Entry* image = r.required(*f, "image", "")) {
    scene.image_location = image->where();
    std::string value;
    if (r.text(*image, "image", value)) {
      if (value.empty()) {
        r.error(image->where(), "image: must not be empty");
        r.fail("image");
      } else {
        scene.image = resolve_path(scene.base_dir, value);
      }
    }
  }
  if (const Entry* colour = f->find("image_colorspace")) {
    std::string value;
    if (r.text(*colour, "image_colorspace", value)) {
      if (value.empty()) {
        r.error(colour->where(),
                "image_colorspace: must not be empty (leave the key out to use "
                "the file's own colour space)");
        r.fail("image_colorspace");
      } else {
        scene.image_colorspace = value;
      }
    }
  }
  if (const Entry* cage = r.required(*f, "cage", "")) {
    scene.cage_location = cage->where();
    if (!r.points(cage->value, cage->where(), "cage", scene.cage)) scene.cage.clear();
  }
  // Sections are read in a fixed order (coordinates before timeline) whatever their order in
  // the file; diagnostics are sorted by position afterwards.
  if (const Entry* e = f->find("canvas")) read_canvas(r, *e);
  if (const Entry* e = f->find("groups")) read_groups(r, *e);
  if (const Entry* e = f->find("coordinates")) read_coordinates(r, *e);
  if (const Entry* e = f->find("sampling")) read_sampling(r, *e);
  if (const Entry* e = f->find("timeline")) read_timeline(r, *e);
  if (const Entry* e = f->find("output")) read_output(r, *e);

  // Without `timeline.frames`, render the frames from the first key to the last (frame 1 when
  // there are no keys).
  Timeline& t = scene.timeline;
  if (!scene.locations.contains("timeline.frames")) {
    int first = t.keys.empty() ? 1 : t.keys.front().frame;
    int last = t.keys.empty() ? 1 : t.keys.back().frame;
    for (int frame = first; frame <= last && t.frames.size() < 1'000'000; ++frame) {
      t.frames.push_back(frame);
    }
    if (t.frames.empty()) t.frames.push_back(first);
  }
}

}  // namespace

SourceLocation location_of(const Scene& scene, const std::string& path) {
  std::string p = path;
  while (true) {
    if (auto it = scene.locations.find(p); it != scene.locations.end()) return it->second;
    auto cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p.resize(cut);
  }
  if (auto it = scene.locations.find(""); it != scene.locations.end()) return it->second;
  return {};
}

namespace {

// ---------------------------------------------------------------------------------------------
// `--set KEY=VALUE` overrides, applied to the YAML tree before it is decoded, so an overridden
// value goes through exactly the checks a value in the file does.
//
// Each override's nodes are parsed from text placed on lines past the end of the file (the
// value text preceded by that many newlines), so their marks, and every diagnostic located by
// them, fall in a line range that belongs to that override alone; such diagnostics are then
// renamed to `--set KEY=VALUE`. yaml-cpp offers no way to set a node's mark directly.
// ---------------------------------------------------------------------------------------------

struct OverrideStep {
  std::string key;                   // map key (also the digits of a `.N` step)
  std::optional<std::size_t> index;  // set for `[N]`, and for `.N` when the node is a sequence
  bool bracketed = false;
};

struct OverrideLines {
  int first = 0;
  int last = 0;
  std::string label;  // "--set KEY=VALUE"
};

bool is_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// "timeline.keys[1].pose" → timeline, keys, [1], pose. Returns an error message or "".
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

SceneLoadResult load_scene_string(const std::string& text, const std::string& file,
                                  const std::string& base_dir) {
  return load_scene_string(text, std::vector<std::string>{}, file, base_dir);
}

SceneLoadResult load_scene_string(const std::string& text,
                                  const std::vector<std::string>& overrides,
                                  const std::string& file, const std::string& base_dir) {
  SceneLoadResult result;
  Scene& scene = result.scene;
  scene.file = file;
  scene.base_dir = base_dir;
  UnparsedPaths unparsed;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLocation at = to_location(e.mark);
    result.errors.push_back({file, at, "invalid YAML: " + e.msg});
    return result;
  }
  std::vector<OverrideLines> override_lines;
  int next_line = line_count(text) + 2;
  for (const std::string& assignment : overrides) {
    const std::string name = "--set " + assignment;
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      result.errors.push_back({name, {}, "expected KEY=VALUE, e.g. coordinates.method=green"});
      continue;
    }
    const std::string value = assignment.substr(equals + 1);
    OverrideLines lines{next_line, next_line + line_count(value) - 1, name};
    next_line = lines.last + 2;
    if (std::string error = apply_override(root, assignment.substr(0, equals), value, lines.first);
        !error.empty()) {
      result.errors.push_back({name, {}, error});
      continue;
    }
    override_lines.push_back(lines);
  }
  if (!result.errors.empty()) return result;
  Reader reader(scene, result.errors, unparsed);
  read_scene(reader, root);
  for (Diagnostic& d : validate_scene(scene, unparsed)) result.errors.push_back(std::move(d));
  std::stable_sort(result.errors.begin(), result.errors.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return std::pair(a.location.line, a.location.column) <
                            std::pair(b.location.line, b.location.column);
                   });
  for (Diagnostic& d : result.errors) {
    for (const OverrideLines& lines : override_lines) {
      if (d.location.line >= lines.first && d.location.line <= lines.last) {
        d.file = lines.label;
        d.location = {};
      }
    }
  }
  return result;
}

SceneLoadResult load_scene_file(const std::string& path) {
  return load_scene_file(path, std::vector<std::string>{});
}

SceneLoadResult load_scene_file(const std::string& path,
                                const std::vector<std::string>& overrides) {
  std::string text;
  std::string base_dir = ".";
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    text = buffer.str();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      SceneLoadResult result;
      result.scene.file = path;
      result.errors.push_back(
          {path, {}, std::string("cannot read the scene file: ") + std::strerror(errno)});
      return result;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) base_dir = parent.string();
  }
  return load_scene_string(text, overrides, path, base_dir);
}

}  // namespace morphox

// The timeline section: frame rate, frames, default interpolation and keys.

#include "scene/read_sections.h"

#include <cmath>
#include <numeric>

#include "scene/easing.h"
#include "scene/frame_spec.h"

namespace morphox::yaml_io {
namespace {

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

}  // namespace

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
  // "linear, ease, … or [x1, y1, x2, y2]": the keywords, then the Bézier form.
  constexpr std::size_t n = std::size(easing_keywords);
  const std::string expected = or_list(n + 1, [](std::size_t i) {
    return i < n ? easing_keywords[i].name : std::string_view("[x1, y1, x2, y2]");
  });
  r.error(e.where(), path + ": expected " + expected + ", got " + quoted_scalar(e.value));
  return r.fail(path);
}

void read_segment_shape(Reader& r, const Fields& f, const std::string& path,
                        std::optional<Interpolation>& interpolation, Easing& ease,
                        TcbParameters& tcb) {
  if (const Entry* interp = f.find("interpolation")) {
    Interpolation value = Interpolation::linear;
    if (r.choice(*interp, join_path(path, "interpolation"), value)) interpolation = value;
  }
  if (const Entry* e = f.find("ease")) read_ease(r, *e, join_path(path, "ease"), ease);
  auto parameter = [&](const char* name, double& out) {
    const Entry* entry = f.find(name);
    if (!entry) return;
    const std::string p = join_path(path, name);
    if (!r.number(*entry, p, out)) return;
    if (out < -1.0 || out > 1.0) {
      r.error(entry->where(), p + ": must lie in [-1, 1], got " + entry->value.Scalar());
      r.fail(p);
    }
  };
  parameter("tension", tcb.tension);
  parameter("continuity", tcb.continuity);
  parameter("bias", tcb.bias);
}

namespace {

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
  read_segment_shape(r, *f, path, key.interpolation, key.ease, key.tcb);
}

}  // namespace

void read_keys_at(Reader& r, const Entry& e, const std::string& path, std::vector<Key>& keys) {
  if (!r.sequence(e, path)) return;
  for (std::size_t i = 0; i < e.value.size(); ++i) {
    Key key;
    read_key(r, e.value[i], index_path(path, i), key);
    keys.push_back(std::move(key));
  }
}

void read_timeline(Reader& r, const Entry& e) {
  auto f = r.map(e, "timeline", {"fps", "frames", "interpolation", "keys"});
  if (!f) return;
  Timeline& t = r.scene().timeline;
  if (const Entry* fps = f->find("fps")) read_fps(r, *fps);
  if (const Entry* interp = f->find("interpolation")) {
    r.choice(*interp, "timeline.interpolation", t.interpolation);
  }
  if (const Entry* keys = f->find("keys")) read_keys_at(r, *keys, "timeline.keys", t.keys);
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

}  // namespace morphox::yaml_io

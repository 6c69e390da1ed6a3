// Poses of timeline keys: rest, previous, a vertex list, or `from:` and operations.

#include "scene/read_sections.h"

#include <optional>
#include <string_view>

namespace morphox::yaml_io {
namespace {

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
  const std::optional<Kind> kind = enum_from_name<Kind>(e.key);
  if (!kind) return false;  // unreachable: the pose map only lets operation names through
  op.kind = *kind;
  switch (*kind) {
    case Kind::translate: {
      // [dx, dy], or {by: [dx, dy], group: name} to name a group.
      if (e.value.IsSequence()) return r.vec2(e, path, op.offset);
      auto f = r.map(e, path, {"by", "group"});
      if (!f) return false;
      const Entry* by = r.required(*f, "by", path);
      bool ok = by && r.vec2(*by, join_path(path, "by"), op.offset);
      if (const Entry* group = f->find("group")) r.text(*group, join_path(path, "group"), op.group);
      return ok;
    }
    case Kind::rotate: {
      auto f = r.map(e, path, {"degrees", "pivot", "group"});
      if (!f) return false;
      const Entry* degrees = r.required(*f, "degrees", path);
      bool ok = degrees && r.number(*degrees, join_path(path, "degrees"), op.degrees);
      read_pivot_and_group(r, *f, path, op);
      return ok;
    }
    case Kind::scale: {
      auto f = r.map(e, path, {"by", "pivot", "group"});
      if (!f) return false;
      bool ok = false;
      if (const Entry* by = r.required(*f, "by", path)) {
        const std::string by_path = join_path(path, "by");
        if (by->value.IsSequence()) {
          ok = r.vec2(*by, by_path, op.factor);
        } else {
          double s = 1.0;
          ok = r.number(*by, by_path, s) && r.within_coordinate_range(by->where(), by_path, s);
          op.factor = {s, s};
        }
      }
      read_pivot_and_group(r, *f, path, op);
      return ok;
    }
    case Kind::move: {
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
    case Kind::circle:
    case Kind::regular: {
      const bool regular = *kind == Kind::regular;
      auto f = regular ? r.map(e, path, {"center", "radius", "rotation", "group"})
                       : r.map(e, path, {"center", "radius", "group"});
      if (!f) return false;
      const Entry* center = r.required(*f, "center", path);
      bool ok = center && r.vec2(*center, join_path(path, "center"), op.center);
      const Entry* radius = r.required(*f, "radius", path);
      ok = radius && r.positive(*radius, join_path(path, "radius"), op.radius) &&
           r.within_coordinate_range(radius->where(), join_path(path, "radius"), op.radius) && ok;
      if (regular) {
        if (const Entry* rot = f->find("rotation")) {
          ok = r.number(*rot, join_path(path, "rotation"), op.degrees) && ok;
        }
      }
      if (const Entry* group = f->find("group")) r.text(*group, join_path(path, "group"), op.group);
      return ok;
    }
  }
  return false;
}

}  // namespace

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

}  // namespace morphox::yaml_io

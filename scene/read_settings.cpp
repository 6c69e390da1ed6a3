// The scene sections that are plain settings: canvas, groups, coordinates, sampling, and the
// image fields (read at the top level and in each layer).

#include "scene/read_sections.h"

#include <array>

#include "scene/scene_defaults.h"

namespace morphox::yaml_io {

void read_canvas(Reader& r, const Entry& e) {
  auto fields = r.map(e, "canvas", {"size", "margin", "offset", "background"});
  if (!fields) return;
  CanvasSettings& canvas = r.scene().canvas;
  if (const Entry* size = fields->find("size")) {
    const std::string path = "canvas.size";
    r.record(path, size->where());
    std::array<int, 2> wh{0, 0};
    if (is_plain_scalar(size->value) && size->value.Scalar() == "fit") {
      canvas.fit = true;
    } else if (!size->value.IsSequence() || size->value.size() != 2) {
      r.error(size->where(),
              path + ": expected [width, height] or fit, got " + quoted_scalar(size->value));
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
  if (const Entry* margin = fields->find("margin")) {
    const std::string path = "canvas.margin";
    double value = 0.0;
    if (!r.number(*margin, path, value)) {
      // reported by number()
    } else if (!canvas.fit) {
      r.error(margin->where(),
              path + ": only with size: fit (the margin around the fitted canvas)");
      r.fail(path);
    } else if (!(value >= 0.0 && value <= kMaxCoordinate)) {
      r.error(margin->where(), path + ": must be from 0 to " + format_number(kMaxCoordinate) +
                                   " pixels, got " + margin->value.Scalar());
      r.fail(path);
    } else {
      canvas.margin = value;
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

void read_groups_at(Reader& r, const Entry& e, const std::string& path,
                    std::map<std::string, std::vector<int>>& groups) {
  auto fields = r.map(e, path, {});
  if (!fields) return;
  for (const Entry& g : fields->entries) {
    const std::string group_path = join_path(path, g.key);
    if (!r.sequence(g, group_path)) continue;
    std::vector<int> members;
    for (std::size_t i = 0; i < g.value.size(); ++i) {
      int index = 0;
      if (r.integer(g.value[i], to_location(g.value[i].Mark()), index_path(group_path, i), index)) {
        members.push_back(index);
      } else {
        r.fail(group_path);
      }
    }
    groups[g.key] = std::move(members);
  }
}

void read_groups(Reader& r, const Entry& e) {
  read_groups_at(r, e, "groups", r.scene().groups);
}

void read_coordinates_at(Reader& r, const Entry& e, const std::string& path,
                         CoordinateSettings& c) {
  auto fields = r.map(e, path, {"method", "mapping", "exterior", "mesh", "green"});
  if (!fields) return;
  const auto at = [&](std::string_view key) { return join_path(path, key); };
  if (const Entry* m = fields->find("method")) r.choice(*m, at("method"), c.method);
  if (const Entry* m = fields->find("mapping")) r.choice(*m, at("mapping"), c.mapping);
  c.exterior = default_exterior(c.method);
  if (const Entry* x = fields->find("exterior")) r.choice(*x, at("exterior"), c.exterior);
  if (const Entry* mesh = fields->find("mesh")) {
    if (auto mf = r.map(*mesh, at("mesh"), {"spacing", "tolerance", "map_tolerance"})) {
      if (const Entry* s = mf->find("spacing")) r.positive(*s, at("mesh.spacing"), c.mesh.spacing);
      if (const Entry* t = mf->find("tolerance")) {
        r.positive(*t, at("mesh.tolerance"), c.mesh.tolerance);
      }
      if (const Entry* t = mf->find("map_tolerance")) {
        r.positive(*t, at("mesh.map_tolerance"), c.mesh.map_tolerance);
      }
    }
  }
  if (const Entry* green = fields->find("green")) {
    if (auto gf = r.map(*green, at("green"), {"open_edges"})) {
      if (const Entry* edges = gf->find("open_edges")) {
        const std::string edges_path = at("green.open_edges");
        if (r.sequence(*edges, edges_path)) {
          for (std::size_t i = 0; i < edges->value.size(); ++i) {
            const YAML::Node& v = edges->value[i];
            int edge = 0;
            if (r.integer(v, to_location(v.Mark()), index_path(edges_path, i), edge)) {
              c.green.open_edges.push_back(edge);
            } else {
              r.fail(edges_path);
            }
          }
        }
      }
    }
  }
}

void read_coordinates(Reader& r, const Entry& e) {
  read_coordinates_at(r, e, "coordinates", r.scene().coordinates);
}

void read_sampling_at(Reader& r, const Entry& e, const std::string& path, SamplingSettings& s) {
  auto fields = r.map(e, path, {"filter", "feather"});
  if (!fields) return;
  if (const Entry* f = fields->find("filter")) r.choice(*f, join_path(path, "filter"), s.filter);
  if (const Entry* f = fields->find("feather")) {
    const std::string feather = join_path(path, "feather");
    double value = 0.0;
    if (r.number(*f, feather, value)) {
      if (!(value >= 0.0 && value <= 1e4)) {
        r.error(f->where(), feather + ": must be from 0 to 10000 pixels, got " + f->value.Scalar());
        r.fail(feather);
      } else {
        s.feather = value;
      }
    }
  }
}

void read_sampling(Reader& r, const Entry& e) {
  read_sampling_at(r, e, "sampling", r.scene().sampling);
}

void read_image_at(Reader& r, const Entry& e, const std::string& path, std::string& image,
                   SourceLocation& location) {
  location = e.where();
  std::string value;
  if (!r.text(e, path, value)) return;
  if (value.empty()) {
    r.error(e.where(), path + ": must not be empty");
    r.fail(path);
  } else {
    image = resolve_path(r.scene().base_dir, value);
  }
}

void read_colorspace_at(Reader& r, const Entry& e, const std::string& path, std::string& out) {
  std::string value;
  if (!r.text(e, path, value)) return;
  if (value.empty()) {
    r.error(e.where(), path +
                           ": must not be empty (leave the key out to use "
                           "the file's own colour space)");
    r.fail(path);
  } else {
    out = value;
  }
}

}  // namespace morphox::yaml_io

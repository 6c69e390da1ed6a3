// The scene sections that are plain settings: canvas, groups, coordinates, sampling.

#include "scene/read_sections.h"

#include <array>

#include "scene/scene_defaults.h"

namespace morphox::yaml_io {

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
  if (const Entry* m = fields->find("method")) r.choice(*m, "coordinates.method", c.method);
  if (const Entry* m = fields->find("mapping")) {
    r.choice(*m, "coordinates.mapping", c.mapping);
  }
  c.exterior = default_exterior(c.method);
  if (const Entry* x = fields->find("exterior")) {
    r.choice(*x, "coordinates.exterior", c.exterior);
  }
  if (const Entry* mesh = fields->find("mesh")) {
    if (auto mf = r.map(*mesh, "coordinates.mesh", {"spacing", "tolerance", "map_tolerance"})) {
      if (const Entry* s = mf->find("spacing")) {
        r.positive(*s, "coordinates.mesh.spacing", c.mesh.spacing);
      }
      if (const Entry* t = mf->find("tolerance")) {
        r.positive(*t, "coordinates.mesh.tolerance", c.mesh.tolerance);
      }
      if (const Entry* t = mf->find("map_tolerance")) {
        r.positive(*t, "coordinates.mesh.map_tolerance", c.mesh.map_tolerance);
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
    r.choice(*f, "sampling.filter", r.scene().sampling.filter);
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

}  // namespace morphox::yaml_io

// The rest cage: a list of points, or `{trace: {…}}` to trace it from the image's alpha
// (docs/scene-format.md "cage"). The traced cage itself is filled in above the scene layer
// (renderer/trace/traced_scene.h), which reads the image; here only the options are read.

#include "scene/read_sections.h"

namespace morphox::yaml_io {
namespace {

void read_trace_options(Reader& r, const Entry& e, const std::string& path, CageTrace& trace) {
  r.record(path, e.where());
  if (e.value.IsNull()) return;  // `trace:` alone: every option at its default
  auto f = r.map(e, path, {"alpha", "margin", "tolerance", "vertices", "largest"});
  if (!f) return;
  if (const Entry* alpha = f->find("alpha")) {
    double value = 0.0;
    if (r.number(*alpha, path + ".alpha", value)) trace.alpha = value;
  }
  if (const Entry* margin = f->find("margin")) r.number(*margin, path + ".margin", trace.margin);
  if (const Entry* tolerance = f->find("tolerance")) {
    r.number(*tolerance, path + ".tolerance", trace.tolerance);
  }
  if (const Entry* vertices = f->find("vertices")) {
    int value = 0;
    if (r.integer(*vertices, path + ".vertices", value)) trace.vertices = value;
  }
  if (const Entry* largest = f->find("largest")) {
    r.boolean(*largest, path + ".largest", trace.largest);
  }
}

}  // namespace

void read_cage_at(Reader& r, const Entry& e, const std::string& path, std::vector<Vec2>& cage,
                  SourceLocation& location, std::optional<CageTrace>& trace) {
  location = e.where();
  if (!e.value.IsMap()) {
    if (!r.points(e.value, e.where(), path, cage)) cage.clear();
    return;
  }
  r.record(path, e.where());
  auto f = r.map(e, path, {"trace"});
  const Entry* trace_entry = f ? r.required(*f, "trace", path) : nullptr;
  if (!trace_entry) {
    r.fail(path);
    return;
  }
  trace.emplace();
  read_trace_options(r, *trace_entry, join_path(path, "trace"), *trace);
}

void read_cage(Reader& r, const Entry& e) {
  Scene& scene = r.scene();
  read_cage_at(r, e, "cage", scene.cage, scene.cage_location, scene.cage_trace);
}

}  // namespace morphox::yaml_io

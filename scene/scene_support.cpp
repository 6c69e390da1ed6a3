// The one list of scene features that are parsed but not implemented yet. When a feature lands,
// delete its line here (and its "not supported yet" mark in docs/scene-format.md).

#include <string>

#include "scene/scene_io.h"
#include "scene/scene_validate.h"

namespace morphox {
namespace {

class Refuser {
 public:
  explicit Refuser(const Scene& scene) : scene_(scene) {}

  // Refuses `what` at the recorded position of `path` (or its nearest recorded parent).
  void refuse(const std::string& path, const std::string& what) {
    errors_.push_back({scene_.file, location_of(scene_, path), what + " is not supported yet"});
  }
  std::vector<Diagnostic> take() { return std::move(errors_); }

 private:
  const Scene& scene_;
  std::vector<Diagnostic> errors_;
};

const char* interpolation_name(Interpolation i) {
  switch (i) {
    case Interpolation::step:
      return "step";
    case Interpolation::linear:
      return "linear";
    case Interpolation::catmull_rom:
      return "catmull-rom";
    case Interpolation::tcb:
      return "tcb";
    case Interpolation::arap:
      return "arap";
  }
  return "?";
}

bool interpolation_supported(Interpolation i) {
  return i == Interpolation::step || i == Interpolation::linear;
}

}  // namespace

std::vector<Diagnostic> check_supported(const Scene& scene) {
  Refuser r(scene);
  const CoordinateSettings& c = scene.coordinates;
  if (c.method == CoordinateMethod::harmonic) {
    r.refuse("coordinates.method", "coordinates.method 'harmonic'");
  }
  if (c.method == CoordinateMethod::green)
    r.refuse("coordinates.method", "coordinates.method 'green'");
  if (scene.locations.contains("coordinates.green")) {
    r.refuse("coordinates.green", "the coordinates.green block");
  }
  if (scene.sampling.filter == Filter::bicubic)
    r.refuse("sampling.filter", "sampling.filter 'bicubic'");
  if (scene.sampling.filter == Filter::ewa) r.refuse("sampling.filter", "sampling.filter 'ewa'");
  if (!interpolation_supported(scene.timeline.interpolation)) {
    r.refuse("timeline.interpolation", std::string("timeline.interpolation '") +
                                           interpolation_name(scene.timeline.interpolation) + "'");
  }
  if (scene.locations.contains("groups")) r.refuse("groups", "the groups block (vertex groups)");
  for (std::size_t k = 0; k < scene.timeline.keys.size(); ++k) {
    const Key& key = scene.timeline.keys[k];
    const std::string path = "timeline.keys[" + std::to_string(k) + "]";
    if (key.interpolation && !interpolation_supported(*key.interpolation)) {
      r.refuse(path + ".interpolation",
               "interpolation '" + std::string(interpolation_name(*key.interpolation)) + "'");
    }
    if (!key.ease.is_linear()) r.refuse(path + ".ease", "ease other than linear");
    for (const char* name : {"tension", "continuity", "bias"}) {
      if (scene.locations.contains(path + "." + name)) {
        r.refuse(path + "." + name, std::string("'") + name + "' (tcb interpolation)");
      }
    }
    if (key.pose.base == PoseSpec::Base::key) r.refuse(path + ".pose.from", "pose 'from: key N'");
    for (const PoseOperation& op : key.pose.operations) {
      const std::string op_path = path + ".pose." + pose_operation_name(op.kind);
      if (op.kind == PoseOperation::Kind::regular)
        r.refuse(op_path, "the pose operation 'regular'");
      if (!op.group.empty()) r.refuse(op_path + ".group", "'group:' targets on pose operations");
    }
  }
  for (std::size_t i = 0; i < scene.output.passes.size(); ++i) {
    Pass p = scene.output.passes[i];
    if (p == Pass::rgba) continue;
    const char* name = p == Pass::st ? "st" : p == Pass::coverage ? "coverage" : "motion";
    r.refuse("output.passes[" + std::to_string(i) + "]", std::string("output pass '") + name + "'");
  }
  return r.take();
}

}  // namespace morphox

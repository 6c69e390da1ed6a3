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

}  // namespace

std::vector<Diagnostic> check_supported(const Scene& scene) {
  Refuser r(scene);
  return r.take();
}

}  // namespace morphox

// The output section: frame path, depth, passes and motion blur.

#include "scene/read_sections.h"

#include <algorithm>

#include "scene/scene_defaults.h"

namespace morphox::yaml_io {
namespace {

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

}  // namespace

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
      extension = output_extension(value);
      if (value.empty()) {
        r.error(path->where(), "output.path: must not be empty");
        r.fail("output.path");
      } else if (!default_depth(extension)) {
        r.error(path->where(), "output.path: unsupported image format '" + extension +
                                   "' (expected " + output_extension_list() + ")");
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
    if (r.choice(*depth, "output.depth", value)) {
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
        if (!r.choice(item, item_path, pass)) continue;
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

}  // namespace morphox::yaml_io

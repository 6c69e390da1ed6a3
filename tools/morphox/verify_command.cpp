// `morphox verify SCENE --frame N`: checks a rendered frame's map against the exact coordinates.
// The frame's st pass gives, for every pixel y whose centre a drawn triangle claims, the source
// point x it shows; the exact deformation F (the scene's coordinates at the frame's pose) must
// take x back to y. Reports max and median |F(x) − y| in canvas pixels.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/parallel.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/deform/green_map.h"
#include "renderer/inspect/coordinate_fields.h"
#include "renderer/render/frame_passes.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "tools/morphox/commands.h"
#include "tools/morphox/common.h"

namespace morphox::cli {
namespace {

struct VerifyOptions {
  std::string scene;
  int frame = 0;
  double tolerance = 0.1;
  bool json = false;
  std::vector<std::string> overrides;  // --set KEY=VALUE
};

struct VerifyResult {
  std::size_t pixels = 0;
  double max_px = 0.0;
  double median_px = 0.0;
};

// The exact deformed position of rest point x, in canvas pixels; nullopt where the scene's map
// is not defined there (harmonic outside the cage, green beyond every open edge).
class ExactMap {
 public:
  ExactMap(const Scene& scene, Pose pose) : scene_(scene), pose_(std::move(pose)) {
    if (scene.coordinates.method == CoordinateMethod::harmonic) {
      harmonic_ = std::make_unique<CoordinateSampler>(scene);
    }
  }
  std::optional<Vec2> operator()(Vec2 x, std::vector<double>& scratch) const {
    const std::vector<Vec2>& cage = scene_.cage;
    Vec2 y{0.0, 0.0};
    if (scene_.coordinates.method == CoordinateMethod::green) {
      const int branch = green_branch(cage, scene_.coordinates.green.open_edges, x);
      if (branch == kGreenNotDrawn) return std::nullopt;
      y = green_map(cage, pose_, branch, x);
    } else {
      scratch.resize(cage.size());
      if (harmonic_) {
        if (!harmonic_->evaluate(x, scratch)) return std::nullopt;
      } else {
        mean_value_coordinates(cage, x, scratch);
      }
      for (std::size_t i = 0; i < cage.size(); ++i) y += scratch[i] * pose_[i];
    }
    return y + scene_.canvas.offset;
  }

 private:
  const Scene& scene_;
  Pose pose_;
  std::unique_ptr<CoordinateSampler> harmonic_;
};

VerifyResult verify_frame(const PreparedScene& prepared, Scene scene, int frame) {
  scene.output.passes = {Pass::st};
  const FramePasses passes = render_frame_with_passes(prepared, frame, scene.output.passes).passes;
  const Pose pose = prepared.timeline.pose_at(frame);
  const std::vector<std::int32_t> claimed = coverage_counts(prepared, pose);
  const ExactMap exact(scene, pose);
  const int width = passes.width, height = passes.height;
  const double source_w = prepared.source.width, source_h = prepared.source.height;
  // Per row, then concatenated in row order: the same list for any thread count.
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(height));
  parallel_for(0, std::size_t(height), [&](std::size_t row) {
    std::vector<double> scratch;
    for (int col = 0; col < width; ++col) {
      const std::size_t i = row * std::size_t(width) + std::size_t(col);
      if (claimed[i] <= 0) continue;
      // Back from the STMap convention to source pixel space (y down).
      const Vec2 x{double(passes.st[2 * i]) * source_w,
                   (1.0 - double(passes.st[2 * i + 1])) * source_h};
      const std::optional<Vec2> y = exact(x, scratch);
      if (!y) continue;
      rows[row].push_back(length(*y - Vec2{col + 0.5, double(row) + 0.5}));
    }
  });
  std::vector<double> errors;
  for (const auto& r : rows) errors.insert(errors.end(), r.begin(), r.end());
  VerifyResult result;
  result.pixels = errors.size();
  if (errors.empty()) return result;
  const auto middle = errors.begin() + std::ptrdiff_t(errors.size() / 2);
  std::nth_element(errors.begin(), middle, errors.end());
  result.median_px = *middle;
  result.max_px = *std::max_element(errors.begin(), errors.end());
  return result;
}

int run_verify(const VerifyOptions& o) {
  std::optional<Scene> scene = load_scene_or_report(o.scene, o.overrides);
  if (!scene) return kExitUsage;
  if (scene->coordinates.mapping != Mapping::forward) {
    print_error("verify needs coordinates.mapping: forward (it checks the st pass of the mesh)");
    return kExitUsage;
  }
  VerifyResult result;
  try {
    const PreparedScene prepared = prepare_scene(*scene);
    result = verify_frame(prepared, *scene, o.frame);
  } catch (const SceneError& e) {
    print_diagnostics(e.diagnostics);
    return kExitUsage;
  } catch (const std::exception& e) {
    print_error(e.what());
    return kExitFailure;
  }
  const bool pass = result.max_px < o.tolerance;
  if (o.json) {
    std::printf(
        "{\"frame\": %d, \"pixels\": %zu, \"max_px\": %.6g, \"median_px\": %.6g, "
        "\"tolerance_px\": %.6g, \"pass\": %s}\n",
        o.frame, result.pixels, result.max_px, result.median_px, o.tolerance,
        pass ? "true" : "false");
  } else {
    std::printf("frame %d: %zu pixels, max %.4g px, median %.4g px (tolerance %.4g px): %s\n",
                o.frame, result.pixels, result.max_px, result.median_px, o.tolerance,
                pass ? "ok" : "FAILED");
  }
  return pass ? kExitOk : kExitFailure;
}

}  // namespace

Command add_verify_command(CLI::App& app) {
  auto options = std::make_shared<VerifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "verify", "Check a frame's map against the exact coordinates through its st pass");
  sub->add_option("scene", options->scene, "Scene file (- = standard input)")->required();
  sub->add_option("--frame", options->frame, "The frame to check")->required();
  sub->add_option("--tolerance", options->tolerance,
                  "Largest accepted position error in px (default 0.1)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", options->json, "Print the result as one JSON object");
  add_set_option(*sub, options->overrides);
  return [options] { return run_verify(*options); };
}

}  // namespace morphox::cli

#include "renderer/inspect/verify.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "core/parallel.h"
#include "renderer/inspect/exact_map.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/frame_passes.h"

namespace morphox {

FrameVerification verify_frame(const PreparedScene& prepared, double frame) {
  return verify_pose(prepared, prepared.timeline.pose_at(frame));
}

FrameVerification verify_pose(const PreparedScene& prepared, const Pose& pose, Vec2 shift) {
  DeformedMesh deformed = deformed_mesh(prepared, pose, shift);
  const FramePasses passes =
      render_data_passes(prepared, deformed, std::span<const Vec2>{}, {Pass::st});
  const Vec2 offset = prepared.settings.canvas_offset + shift;
  const ExactMap exact(prepared.settings.coordinate_spec());
  const int width = passes.width, height = passes.height;
  const double source_w = prepared.source.width(), source_h = prepared.source.height();
  // Per row, then concatenated in row order: the same list for any thread count.
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(height));
  parallel_for(0, std::size_t(height), [&](std::size_t row) {
    std::vector<double> scratch;
    for (int col = 0; col < width; ++col) {
      const std::size_t i = row * std::size_t(width) + std::size_t(col);
      if (deformed.owners[i] == kNoOwner) continue;  // no drawn triangle claims the centre
      // Back from the STMap convention to source pixel space (y down).
      const Vec2 x{double(passes.st[2 * i]) * source_w,
                   (1.0 - double(passes.st[2 * i + 1])) * source_h};
      const std::optional<Vec2> y = exact(x, pose, scratch);
      if (!y) continue;
      rows[row].push_back(length(*y + offset - Vec2{col + 0.5, double(row) + 0.5}));
    }
  });
  std::vector<double> errors;
  for (const auto& r : rows) errors.insert(errors.end(), r.begin(), r.end());
  FrameVerification result;
  result.pixels = errors.size();
  if (errors.empty()) return result;
  const auto middle = errors.begin() + std::ptrdiff_t(errors.size() / 2);
  std::nth_element(errors.begin(), middle, errors.end());
  result.median_px = *middle;
  result.max_px = *std::max_element(errors.begin(), errors.end());
  return result;
}

}  // namespace morphox

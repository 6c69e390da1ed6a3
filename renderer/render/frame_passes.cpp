#include "renderer/render/frame_passes.h"

#include <algorithm>
#include <stdexcept>

#include "core/parallel.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/render_internal.h"

namespace morphox {
namespace {

bool wants(const std::vector<Pass>& passes, Pass pass) {
  return std::find(passes.begin(), passes.end(), pass) != passes.end();
}

// st and motion: rasterize the deformed mesh exactly as the RGBA renderer does (same snapped
// triangles, same lowest-key-wins ownership), evaluating each owner triangle's affine maps at
// the pixel centre.
void render_mesh_passes(const PreparedScene& prepared, double frame, bool want_st, bool want_motion,
                        FramePasses& out) {
  const int width = out.width, height = out.height;
  const RestMesh& mesh = prepared.mesh;
  const std::vector<Vec2> canvas =
      deformed_canvas_vertices(prepared, prepared.timeline.pose_at(frame));
  const std::vector<Vec2> next =
      want_motion ? deformed_canvas_vertices(prepared, prepared.timeline.pose_at(frame + 1))
                  : std::vector<Vec2>{};
  const SnappedTriangles snapped =
      snap_drawn_triangles(mesh, prepared.settings.exterior == Exterior::deform, canvas, width,
                           height, prepared.drawn_triangles);
  const auto band_triangles = bin_triangles_by_band(snapped, height, kBandRows);
  const std::size_t pixels = std::size_t(width) * height;
  if (want_st) out.st.assign(2 * pixels, 0.0f);
  if (want_motion) out.motion.assign(2 * pixels, 0.0f);
  const double inv_w = 1.0 / prepared.source.width(), inv_h = 1.0 / prepared.source.height();

  parallel_for(0, band_triangles.count(), [&](std::size_t band) {
    const int row0 = int(band) * kBandRows, row1 = std::min(height, row0 + kBandRows);
    std::vector<std::int32_t> owners(std::size_t(row1 - row0) * width, kNoOwner);
    for (std::uint32_t i : band_triangles.band(band)) {
      const SnappedTriangle& triangle = snapped[i];
      const std::int32_t key = triangle.key;
      const auto& tri = mesh.triangles[key & ~kBackFacingBit];
      const Vec2 y0 = canvas[tri[0]], y1 = canvas[tri[1]], y2 = canvas[tri[2]];
      const Affine source = source_from_canvas(y0, y1, y2, mesh.vertices[tri[0]],
                                               mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
      const Affine moved =
          want_motion ? source_from_canvas(y0, y1, y2, next[tri[0]], next[tri[1]], next[tri[2]])
                      : Affine{};
      for_each_claimed_pixel(triangle, row0, row1, [&](int col, int row) {
        std::int32_t& owner = owners[std::size_t(row - row0) * width + col];
        if (key >= owner) return;
        owner = key;
        const std::size_t at = 2 * (std::size_t(row) * width + col);
        const double cx = col + 0.5, cy = row + 0.5;
        if (want_st) {
          const Vec2 x = source.apply(cx, cy);
          out.st[at] = float(x.x * inv_w);
          out.st[at + 1] = float(1.0 - x.y * inv_h);
        }
        if (want_motion) {
          const Vec2 y = moved.apply(cx, cy);
          out.motion[at] = float(y.x - cx);
          out.motion[at + 1] = float(cy - y.y);  // Nuke: v points up
        }
      });
    }
  });
}

}  // namespace

std::vector<DataLayer> exr_layers(const FramePasses& passes) {
  std::vector<DataLayer> layers;
  // coverage.A: Nuke reads it as coverage.alpha, a mask; DWA compression keeps A lossless.
  if (!passes.st.empty()) layers.push_back({"st", {"s", "t"}, passes.st});
  if (!passes.coverage.empty()) layers.push_back({"coverage", {"A"}, passes.coverage});
  if (!passes.motion.empty()) layers.push_back({"forward", {"u", "v"}, passes.motion});
  return layers;
}

RenderedFrame render_frame_with_passes(const PreparedScene& prepared, double frame) {
  return render_frame_with_passes(prepared, frame, prepared.settings.passes);
}

RenderedFrame render_frame_with_passes(const PreparedScene& prepared, double frame,
                                       const std::vector<Pass>& passes) {
  const RenderSettings& settings = prepared.settings;
  RenderedFrame result;
  if (wants(passes, Pass::rgba)) {
    result.rgba = render_frame(prepared, frame);
  } else {
    result.rgba = Image::size_only(settings.canvas_width, settings.canvas_height);
  }
  if (!has_data_passes(passes)) return result;
  if (settings.mapping != Mapping::forward) {
    throw std::invalid_argument("data passes need coordinates.mapping: forward");
  }
  FramePasses& planes = result.passes;
  planes.width = settings.canvas_width;
  planes.height = settings.canvas_height;
  if (wants(passes, Pass::coverage)) {
    planes.coverage = render_coverage(prepared, prepared.timeline.pose_at(frame));
  }
  const bool want_st = wants(passes, Pass::st), want_motion = wants(passes, Pass::motion);
  if (want_st || want_motion) render_mesh_passes(prepared, frame, want_st, want_motion, planes);
  return result;
}

}  // namespace morphox

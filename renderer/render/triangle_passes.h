#pragma once
// Internal to renderer/render: the st and motion passes of one triangle, written by the pixel
// loop that claims its pixels (band_drawing.h with the RGBA, draw_mesh_passes without). With
// all passes they are a quarter of that loop's instructions, so they are computed in as few as
// the exact scalar expressions allow.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

#include "morphox/vec2.h"
#include "renderer/raster/double2.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/mesh_passes.h"

namespace morphox::render_detail {

using Float4 = float __attribute__((vector_size(16)));

// Calls body(std::bool_constant<st>, std::bool_constant<motion>) with which of the st and motion
// planes `targets` has, so that a pixel loop knows them at compile time.
template <typename Body>
void with_pass_set(const MeshPassTargets& targets, Body body) {
  if (targets.st && targets.motion) return body(std::true_type{}, std::true_type{});
  if (targets.st) return body(std::true_type{}, std::false_type{});
  if (targets.motion) return body(std::false_type{}, std::true_type{});
  body(std::false_type{}, std::false_type{});
}

// One triangle's passes, kSt and kMotion saying which (the planes `targets` has; with_pass_set):
// st from its canvas → source map (the RGBA's), motion from its canvas → next frame's canvas
// map, both evaluated at the pixel centres it owns.
//
// Each pass's two channels are computed as one Double2, and negations and additions of −0.0
// are exact in IEEE arithmetic, so the values are the same doubles as the scalar expressions in
// the comments with fewer instructions: −(p·q) = p·(−q), −((p + q) + r) = ((−p) + (−q)) + (−r),
// p + (−0.0) = p. A row of a triangle is a few pixels, so everything that does not change
// along a row is computed per triangle or per row.
template <bool kSt, bool kMotion>
struct TrianglePasses {
  // The passes along one canvas row, pixel by pixel from the span's first (step() moves on).
  struct Row {
    const TrianglePasses& passes;
    Double2 st_y;     // (source.b · y, source.e · y), y the row's pixel centre
    Double2 moved_y;  // (moved.b · y, −(moved.e · y))
    Double2 centre;   // (x, −y) of the current pixel centre

    // The st pass of the current pixel as doubles (s, t); ax, dx: source.a · x and source.d · x
    // at its centre's x, which the RGBA loop has.
    [[gnu::always_inline]] Double2 st_at(double ax, double dx) const {
      // source.apply(x, y) = (a·x + b·y) + c = (u, v) in source pixels, then the STMap
      // convention (u / W, 1 − v / H) as (u / W + (−0), (−v / H) + 1).
      const Double2 uv = (Double2{ax, dx} + st_y) + passes.st_c;
      return uv * passes.st_scale + Double2{-0.0, 1.0};
    }

    // The motion pass of the current pixel as doubles (u, v).
    [[gnu::always_inline]] Double2 motion_at() const {
      // moved.apply(x, y) − (x, y), v negated (Nuke: v points up): (to.x − x, y − to.y) as
      // (to.x − x, (−to.y) − (−y)).
      const Double2 to = (passes.moved_x * centre[0] + moved_y) + passes.moved_c;
      return to - centre;
    }

    // Writes the passes of the current pixel, canvas pixel `pixel` (row · width + col).
    [[gnu::always_inline]] void write(std::size_t pixel, double ax, double dx) const {
      const Double2 st = kSt ? st_at(ax, dx) : Double2{};
      const Double2 motion = kMotion ? motion_at() : Double2{};
      // Both rounded to float in one conversion (each lane as float(v) rounds it).
      const Float4 values =
          __builtin_convertvector(__builtin_shufflevector(st, motion, 0, 1, 2, 3), Float4);
      if constexpr (kSt) std::memcpy(passes.st + 2 * pixel, &values, 2 * sizeof(float));
      if constexpr (kMotion) {
        std::memcpy(passes.motion + 2 * pixel,
                    reinterpret_cast<const char*>(&values) + 2 * sizeof(float), 2 * sizeof(float));
      }
    }

    // To the next pixel of the row (x + 1 and −y + 0 are exact).
    [[gnu::always_inline]] void step() { centre += Double2{1.0, 0.0}; }
  };

  float* st;         // the st plane (2 floats per canvas pixel), when kSt
  float* motion;     // the motion plane, when kMotion
  int width;         // of the canvas
  Affine source;     // canvas → source (the map the RGBA samples through)
  Affine moved{};    // canvas → canvas at frame + 1, when kMotion
  Double2 st_b;      // (source.b, source.e)
  Double2 st_c;      // (source.c, source.f)
  Double2 st_scale;  // (1 / the source's width, −1 / its height)
  Double2 moved_x;   // (moved.a, −moved.d)
  Double2 moved_b;   // (moved.b, −moved.e)
  Double2 moved_c;   // (moved.c, −moved.f)

  // The passes of triangle `key` of `deformed`, whose source positions are `source_vertices`.
  TrianglePasses(const MeshPassTargets& targets, const DeformedMesh& deformed,
                 std::span<const Vec2> source_vertices, std::int32_t key)
      : st(targets.st),
        motion(targets.motion),
        width(deformed.width),
        source(deformed.map_to(source_vertices, key)),
        moved(kMotion ? deformed.map_to(targets.next, key) : Affine{}),
        st_b{source.b, source.e},
        st_c{source.c, source.f},
        st_scale{targets.inv_width, -targets.inv_height},
        moved_x{moved.a, -moved.d},
        moved_b{moved.b, -moved.e},
        moved_c{moved.c, -moved.f} {}

  // The passes along canvas row `row` from column `first`.
  [[gnu::always_inline]] Row row(int row, int first) const {
    const double y = row + 0.5;
    const Double2 yy{y, y};
    return {.passes = *this,
            .st_y = st_b * yy,
            .moved_y = moved_b * yy,
            .centre = Double2{first + 0.5, -y}};
  }

  // Writes the passes of pixel (col, row) outside the RGBA loop.
  [[gnu::always_inline]] void write(int col, int row) const {
    const double x = col + 0.5;
    this->row(row, col).write(std::size_t(row) * width + col, source.a * x, source.d * x);
  }
};

}  // namespace morphox::render_detail

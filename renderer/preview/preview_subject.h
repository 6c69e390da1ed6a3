#pragma once
/// What a preview shows (preview.h): a single-image scene's or a shot's frames, and the cages
/// and meshes drawn over them, in output window pixels.

#include <array>
#include <functional>
#include <span>
#include <vector>

#include "morphox/image.h"
#include "morphox/settings.h"
#include "morphox/vec2.h"
#include "renderer/render/layered_shot.h"
#include "renderer/render/prepare.h"

namespace morphox {

/// A closed outline: window pixel = point + offset.
struct PreviewOutline {
  std::vector<Vec2> points;
  Vec2 offset{0.0, 0.0};
};

/// A mesh as drawn: its vertices in window pixels and its triangles (which outlive it).
struct PreviewMesh {
  std::vector<Vec2> vertices;
  std::span<const std::array<int, 3>> triangles;
};

/// A scene or shot as previews see it. Its functions refer to what it was made from, which
/// must outlive it; they may be called from several threads at once.
struct PreviewSubject {
  int width = 0;  ///< the output window
  int height = 0;
  Rational fps;
  /// The frame's RGBA, as `render` writes it.
  std::function<Image(int frame)> render;
  /// The cages at `frame` (onion skins ask for neighbouring frames): a single image's one, a
  /// shot's visible layers' that have cages, back to front in the list order.
  std::function<std::vector<PreviewOutline>(int frame)> cages;
  /// The render meshes drawn at `frame` (none for `mapping: inverse`).
  std::function<std::vector<PreviewMesh>(int frame)> meshes;
};

/// A single-image scene's frames (render_frame), its deformed cage and mesh.
PreviewSubject preview_subject(const PreparedScene& prepared);

/// A shot's composited frames (render_shot_frame), every visible layer's cage and mesh where
/// the frame places it.
PreviewSubject preview_subject(const PreparedShot& shot);

}  // namespace morphox

#pragma once
/// Reconstruction filters on a linear, premultiplied RGBA source. Positions are in source
/// pixel space (pixel (i, j) covers [i, i+1) × [j, j+1), centre at +0.5). Outside the image
/// the source is transparent black.

#include "renderer/image/image.h"
#include "scene/scene.h"
#include "scene/vec2.h"

namespace morphox {

/// The texel containing `p`.
void sample_nearest(const Image& source, Vec2 p, float out[4]);

/// Bilinear interpolation between the four texel centres around `p`.
void sample_bilinear(const Image& source, Vec2 p, float out[4]);

/// Dispatches on `filter` (nearest or bilinear; others throw std::invalid_argument).
void sample(const Image& source, Filter filter, Vec2 p, float out[4]);

}  // namespace morphox

#pragma once
// Internal to renderer/mesh: the final renumbering of a RestMesh in Z-order (Morton order) of
// its positions. Per frame, neighbouring triangles are then read from neighbouring memory,
// which keeps rasterization and sampling in cache.

#include <cstdint>

#include "renderer/mesh/rest_mesh.h"

namespace morphox::mesh_detail {

/// Interleaves the bits of the low 16 bits of x and y (x in the even bits): the Morton key.
std::uint32_t morton_key(std::uint32_t x, std::uint32_t y);

/// Renumbers the vertices after the first `fixed` (which keep their indices) by the Morton key
/// of their position, then the triangles by that of their centroid, both over the vertices'
/// bounding box quantised to 16 bits; ties keep their order. Triangles (and their orientation),
/// cage_location and inside_cage follow their elements.
void reorder_spatially(RestMesh& mesh, int fixed);

}  // namespace morphox::mesh_detail

#pragma once
/// Automatic skinning weights by bone heat (Baran & Popović 2007; docs/math.md §5.5): on a
/// triangle mesh of the rest polygon's inside, each bone's weight w_b solves
/// (K + M·H) w_b = M·H·p_b, K the cotangent stiffness matrix, M the lumped mass, H_j = 1/d_j²
/// the heat at vertex j from its nearest visible bone (at distance d_j, seen along a segment
/// inside the polygon), p_b,j = 1 where b is that bone. Diffusion runs inside the shape only,
/// so weight does not leak across a gap between two parts of it.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "morphox/vec2.h"

namespace morphox {

/// A bone as a segment, in the polygon's coordinates.
struct BoneSegment {
  Vec2 head;
  Vec2 tail;
};

/// One bone's share of a vertex.
struct BoneWeight {
  std::size_t bone = 0;
  double weight = 0.0;
};

/// Per vertex, the bones with a positive weight (ascending bone index), the weights summing to 1.
using VertexBoneWeights = std::vector<std::vector<BoneWeight>>;

/// The mesh the heat is solved on: the polygon ear-clipped, then every triangle split 4-to-1
/// (at edge midpoints) while its longest edge exceeds 1/48 of the polygon's larger extent and
/// the mesh has fewer than 12,000 triangles. The polygon's vertices are the first vertices, in
/// order.
struct HeatMesh {
  std::vector<Vec2> vertices;
  std::vector<std::array<int, 3>> triangles;
};
HeatMesh heat_mesh(std::span<const Vec2> polygon);

/// The bone heat weights of every vertex of `mesh` (polygon the boundary of its first
/// vertices), non-negative and summing to 1. A vertex that sees no bone, or a solve that
/// fails, gets its nearest bone (by distance) with weight 1.
VertexBoneWeights bone_heat_weights(const HeatMesh& mesh, std::span<const Vec2> polygon,
                                    std::span<const BoneSegment> bones);

/// The bone heat weights of the polygon's own vertices (heat_mesh, then the above).
VertexBoneWeights bone_heat_weights(std::span<const Vec2> polygon,
                                    std::span<const BoneSegment> bones);

}  // namespace morphox

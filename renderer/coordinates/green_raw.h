#pragma once
/// Internal helper of green.cpp (not part of the public interface): the raw Green coordinates of
/// docs/math.md §3.3 for a cage already validated, with orientation σ (+1 for signed area > 0,
/// −1 otherwise), at a point `eta` that is not a vertex. phi and psi have n entries each.

#include <span>

#include "core/vec2.h"
#include "renderer/coordinates/vector_math.h"

namespace morphox::coordinates_detail {

/// The reference form, edge by edge, with ln, ln(1+x) and atan2 one value at a time; handles
/// every input, including distances whose square under- or overflows.
void green_raw_edge_by_edge(std::span<const Vec2> cage, double sigma, Vec2 eta,
                            std::span<double> phi, std::span<double> psi);

/// The same operations in blocks of edges laid out as arrays, with the transcendental functions
/// on whole arrays through `isa`: the same bits as green_raw_edge_by_edge for every isa. Returns
/// false (phi, psi unspecified) when a squared vertex distance leaves the normal range, where
/// the edge-by-edge form must decide.
bool green_raw_blocked(std::span<const Vec2> cage, double sigma, Vec2 eta, std::span<double> phi,
                       std::span<double> psi, VectorIsa isa);

}  // namespace morphox::coordinates_detail

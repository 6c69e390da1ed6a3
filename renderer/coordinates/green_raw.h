#pragma once
/// Internal helper of green.cpp (not part of the public interface): the raw Green coordinates of
/// docs/math.md §3.3 for a cage already validated, with orientation σ (+1 for signed area > 0,
/// −1 otherwise), at a point `eta` that is not a vertex. phi and psi have n entries each.

#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/coordinates/vector_math.h"

namespace morphox::coordinates_detail {

/// The reference form, edge by edge, with ln and atan2 one value at a time; handles
/// every input, including distances whose square under- or overflows.
void green_raw_edge_by_edge(std::span<const Vec2> cage, double sigma, Vec2 eta,
                            std::span<double> phi, std::span<double> psi);

/// What the blocked form needs of a validated cage besides the query point, computed once per
/// cage: every user edge j in its CCW-normalised direction p → q (p = v_j when σ > 0, else
/// v_{j+1}) as a = q − p, √|a|² and 1/|a|², with the operations of the edge-by-edge form.
struct GreenCageConstants {
  std::vector<Vec2> vertices;
  double sigma = 0.0;
  std::vector<double> ax, ay, root_q, inv_q;

  /// Recomputes everything for `cage` of orientation `cage_sigma` (reuses the storage).
  void assign(std::span<const Vec2> cage, double cage_sigma);
  /// True when built from vertices with exactly these bits.
  bool describes(std::span<const Vec2> cage) const;
};

/// The edge-by-edge operations in blocks of edges laid out as arrays, with the transcendental
/// functions on whole arrays through `isa`: the same bits as green_raw_edge_by_edge for every
/// isa. Returns false (phi, psi unspecified) when a squared vertex distance leaves the normal
/// range (so at a vertex too), where the edge-by-edge form must decide.
bool green_raw_blocked(const GreenCageConstants& cage, Vec2 eta, std::span<double> phi,
                       std::span<double> psi, VectorIsa isa);

}  // namespace morphox::coordinates_detail

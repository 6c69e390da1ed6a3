#include "renderer/mesh/interpolation_error.h"

#include <algorithm>
#include <cmath>

#include "core/cancel.h"
#include "core/memory_policy.h"
#include "core/parallel.h"

namespace morphox::mesh_detail {
namespace {

constexpr std::size_t kFacesPerPoll = 8192;

}  // namespace

InterpolationErrors::InterpolationErrors(const CoordinateFunction& coordinates, int n,
                                         bool positions, const std::atomic<bool>* cancel)
    : coordinates_function_(coordinates),
      n_(std::size_t(n)),
      positions_(positions),
      cancel_(cancel) {}

void InterpolationErrors::reserve_vertices(std::size_t count) {
  // Reserved once up front: growing the table by reallocation copied it each time.
  coordinates_.reserve(count * n_);
  advise_huge_pages(coordinates_.data(), coordinates_.capacity() * sizeof(double));
}

void InterpolationErrors::reserve_faces(std::size_t count) {
  // Each face of the first round adds about 1.5 edges and a centroid, and the later rounds
  // add several times that when refinement grows the mesh (the 4K zig-zag ring of
  // tools/bench/bench_scale.cpp: 10 edges and 2 centroids per first-round face). Reserved once:
  // each doubling rehashed the table into fresh pages, 1–2 s of serial time on that mesh.
  edge_errors_.reserve(count * 8);
  face_errors_.reserve(count * 2);
}

void InterpolationErrors::evaluate_vertices(std::span<const Vec2> positions) {
  const int count = int(positions.size());
  if (evaluated_ == count) return;
  const std::size_t n = n_;
  coordinates_.resize(std::size_t(count) * n);
  parallel_for_blocks(
      std::size_t(evaluated_), std::size_t(count), 512,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
          coordinates_function_(positions[v], std::span<double>(coordinates_.data() + v * n, n));
        }
      },
      cancel_);
  evaluated_ = count;
}

double InterpolationErrors::error_at(std::span<const Vec2> positions, const int* v, const double* l,
                                     int count, std::span<double> scratch) const {
  Vec2 p{0.0, 0.0};
  for (int k = 0; k < count; ++k) p += l[k] * positions[v[k]];
  coordinates_function_(p, scratch);
  double error = 0.0;  // the sum of |differences|, or the largest squared position error
  for (std::size_t i = 0; i < n_; ++i) {
    double interpolated = 0.0;
    for (int k = 0; k < count; ++k) interpolated += l[k] * coordinates_[v[k] * n_ + i];
    if (!positions_) {
      error += std::abs(scratch[i] - interpolated);
    } else {
      scratch[i] -= interpolated;  // (x, y) of pose i / 2
      // Squared lengths, one square root at the end: std::hypot was 7 % of a large mesh build,
      // and position errors (validated scene coordinates, in pixels) cannot overflow a square.
      if (i % 2 == 1) {
        error = std::max(error, scratch[i - 1] * scratch[i - 1] + scratch[i] * scratch[i]);
      }
    }
  }
  return positions_ ? std::sqrt(error) : error;
}

std::vector<std::optional<FaceErrors>> InterpolationErrors::evaluate(
    std::span<const Vec2> positions, std::span<const std::array<int, 3>> faces,
    std::span<const char> checked, std::span<const CageLocation> locations) {
  evaluate_vertices(positions);
  // Room for every edge and triangle of this call at once: the tables do not grow (rehash)
  // while the evaluations are queued, so the queued entries stay where they are found and the
  // results go straight to them (a second look-up of every edge cost a quarter of the serial
  // time of a round on a 1.2M-vertex mesh).
  edge_errors_.reserve(edge_errors_.size() + 3 * faces.size());
  face_errors_.reserve(face_errors_.size() + faces.size());

  // What is known, and the evaluations still to do (each edge and triangle once).
  std::vector<std::pair<int, int>> edge_jobs;
  std::vector<EdgeError*> edge_entries;    // per edge job, its entry
  std::vector<std::size_t> centroid_jobs;  // face indices
  struct Pending {
    std::array<PendingError, 3> edge_midpoint;
    PendingError centroid;
  };
  std::vector<Pending> pending(faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) {
    // Serial hash-table work, about a microsecond a face: polled every few milliseconds.
    if (k % kFacesPerPoll == 0) throw_if_cancelled(cancel_);
    if (!checked[k]) continue;
    const auto& t = faces[k];
    for (int i = 0; i < 3; ++i) {
      const int a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      auto [entry, inserted] = edge_errors_.try_emplace(edge_key(a, b));
      if (inserted) {
        entry->queued = std::uint32_t(edge_jobs.size());
        edge_jobs.push_back({a, b});
        edge_entries.push_back(entry);
      }
      pending[k].edge_midpoint[i] = {entry->error, entry->queued};
    }
    if (checked[k] != kEdgeMidpointsAndCentroid) continue;  // centroid stays 0
    const std::uint64_t key = face_key(t[0], t[1], t[2]);
    const double* centroid = key == 0 ? nullptr : face_errors_.find(key);
    if (centroid) {
      pending[k].centroid.known = *centroid;
    } else {
      pending[k].centroid.job = std::uint32_t(centroid_jobs.size());
      centroid_jobs.push_back(k);
    }
  }

  std::vector<double> edge_results(edge_jobs.size()), centroid_results(centroid_jobs.size());
  const std::size_t edges = edge_jobs.size();
  parallel_for_blocks(
      0, edges + centroid_jobs.size(), 256,
      [&](std::size_t begin, std::size_t end) {
        std::vector<double> scratch(n_);
        static constexpr double kHalf[2] = {0.5, 0.5};
        static constexpr double kQuarter[2] = {0.25, 0.75};
        static constexpr double kThreeQuarters[2] = {0.75, 0.25};
        static constexpr double kThird[3] = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
        for (std::size_t w = begin; w < end; ++w) {
          if (w < edges) {
            const int v[2] = {edge_jobs[w].first, edge_jobs[w].second};
            double e = error_at(positions, v, kHalf, 2, scratch);
            if (!locations.empty() && (locations[std::size_t(v[0])].edge >= 0 ||
                                       locations[std::size_t(v[1])].edge >= 0)) {
              e = std::max({e, error_at(positions, v, kQuarter, 2, scratch),
                            error_at(positions, v, kThreeQuarters, 2, scratch)});
            }
            edge_results[w] = e;
          } else {
            const auto& t = faces[centroid_jobs[w - edges]];
            centroid_results[w - edges] = error_at(positions, t.data(), kThird, 3, scratch);
          }
        }
      },
      cancel_);

  // Distinct entries, and the table does not move (reserved): in parallel blocks.
  parallel_for_blocks(0, edges, 8192, [&](std::size_t begin, std::size_t end) {
    for (std::size_t w = begin; w < end; ++w) *edge_entries[w] = {edge_results[w], std::nullopt};
  });
  for (std::size_t w = 0; w < centroid_jobs.size(); ++w) {
    const auto& t = faces[centroid_jobs[w]];
    const std::uint64_t key = face_key(t[0], t[1], t[2]);
    if (key != 0) *face_errors_.try_emplace(key).first = centroid_results[w];
  }

  std::vector<std::optional<FaceErrors>> errors(faces.size());
  parallel_for_blocks(0, faces.size(), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      if (!checked[k]) continue;
      FaceErrors& e = errors[k].emplace();
      for (int i = 0; i < 3; ++i)
        e.edge_midpoint[i] = pending[k].edge_midpoint[i].resolve(edge_results);
      e.centroid = pending[k].centroid.resolve(centroid_results);
    }
  });
  return errors;
}

}  // namespace morphox::mesh_detail

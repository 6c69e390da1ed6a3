// The blocked and edge-by-edge forms of the raw Green coordinates (docs/math.md §3.3) against
// each other bit for bit on every instruction set, and against the formulas evaluated with the
// standard library one edge at a time.

#include "renderer/coordinates/green_raw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "renderer/coordinates/green.h"
#include "renderer/coordinates/vector_math.h"
#include "tests/renderer/coordinates/test_cages.h"

namespace morphox {
namespace {

using namespace coordinate_test;
using coordinates_detail::VectorIsa;

double signed_area_sign(const Cage& cage) {
  double twice_area = 0.0;
  for (std::size_t j = 0; j < cage.size(); ++j) {
    twice_area += cross(cage[j] - cage[0], cage[(j + 1) % cage.size()] - cage[0]);
  }
  return twice_area > 0.0 ? 1.0 : -1.0;
}

// n-gon of radius ~864 around the centre of a 4K frame, alternating radii (a render cage).
Cage ring_cage(int n) {
  Cage cage;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n, r = 864.0 * (i % 2 ? 0.95 : 1.05);
    cage.push_back({1920.0 + r * std::cos(a), 1080.0 + r * std::sin(a)});
  }
  return cage;
}

std::vector<Cage> test_cages() {
  std::vector<Cage> cages = {kP7,
                             kUnitSquare,
                             render_cage(),
                             star(50, {500, 400}, 380, 300, 0.1),
                             ring_cage(1024),
                             ring_cage(301)};
  const std::size_t count = cages.size();
  for (std::size_t i = 0; i < count; ++i) cages.push_back(reversed(cages[i]));
  return cages;
}

// Random points in and around the cage, and points on, next to and along edges and vertices.
std::vector<Vec2> test_points(const Cage& cage) {
  std::vector<Vec2> points = random_points(cage, 300, 5);
  const double l = bbox_diameter(cage);
  for (std::size_t i = 0; i < cage.size(); i += std::max<std::size_t>(1, cage.size() / 24)) {
    const Vec2 a = cage[i], b = cage[(i + 1) % cage.size()];
    points.push_back(0.5 * (a + b));
    points.push_back(a + 1e-9 * l * Vec2{1.0, -2.0});
    points.push_back(a + Vec2{3e-160, 0.0});
    points.push_back(0.25 * a + 0.75 * b + 1e-13 * l * Vec2{1.0, 1.0});
    points.push_back(0.25 * a + 0.75 * b - 1e-6 * l * Vec2{-(b - a).y, (b - a).x});
    points.push_back(2.0 * b - a);  // on the edge's line, beyond b
  }
  points.push_back(cage[0] + Vec2{1e7, -3e6});
  points.push_back(cage[0] + 1e3 * l * Vec2{0.6, 0.8});
  return points;
}

// The blocked form's condition: every |v_i − η|² is a normal number below 1e290 (> 1e-290).
bool squares_are_normal(const Cage& cage, Vec2 eta) {
  return std::all_of(cage.begin(), cage.end(), [&](Vec2 v) {
    const double q = dot(v - eta, v - eta);
    return q > 1e-290 && q < 1e290;
  });
}

TEST(GreenCageConstants, DescribeExactlyTheVerticesTheyWereBuiltFrom) {
  Cage cage = render_cage();
  coordinates_detail::GreenCageConstants constants;
  constants.assign(cage, signed_area_sign(cage));
  EXPECT_TRUE(constants.describes(cage));
  cage[9].x = std::nextafter(cage[9].x, 0.0);
  EXPECT_FALSE(constants.describes(cage));
  cage.pop_back();
  EXPECT_FALSE(constants.describes(cage));
}

// Through green_coordinates' per-thread cache: a cage that changes between calls (one vertex
// moved by an ulp, the same list reversed) gives the results of a first call on it.
TEST(GreenCoordinates, FollowCagesThatChangeBetweenCalls) {
  const Cage first = render_cage();
  Cage moved = first;
  moved[3].y = std::nextafter(moved[3].y, 1e9);
  const Vec2 eta{960.0, 540.0};
  std::vector<double> phi(first.size()), psi(first.size());
  std::vector<double> phi_moved(first.size()), psi_moved(first.size());
  green_coordinates(moved, eta, phi_moved, psi_moved);
  std::vector<double> phi_reversed(first.size()), psi_reversed(first.size());
  green_coordinates(reversed(first), eta, phi_reversed, psi_reversed);
  green_coordinates(first, eta, phi, psi);
  std::vector<double> again_phi(first.size()), again_psi(first.size());
  green_coordinates(moved, eta, again_phi, again_psi);
  EXPECT_EQ(again_phi, phi_moved);
  EXPECT_EQ(again_psi, psi_moved);
  EXPECT_NE(phi, phi_moved);
  green_coordinates(reversed(first), eta, again_phi, again_psi);
  EXPECT_EQ(again_phi, phi_reversed);
  EXPECT_EQ(again_psi, psi_reversed);
  EXPECT_LE(max_abs_diff(reversed(phi), phi_reversed), 1e-14);
}

struct Raw {
  std::vector<double> phi, psi;
  explicit Raw(std::size_t n) : phi(n), psi(n) {}
};

TEST(GreenBlockedForm, GivesTheEdgeByEdgeBitsOnEveryInstructionSet) {
  std::vector<VectorIsa> isas = {VectorIsa::scalar, VectorIsa::sse2};
  if (coordinates_detail::fastest_vector_isa() == VectorIsa::avx) isas.push_back(VectorIsa::avx);
  int blocked_points = 0, declined_points = 0;
  for (const Cage& cage : test_cages()) {
    const double sigma = signed_area_sign(cage);
    coordinates_detail::GreenCageConstants constants;
    constants.assign(cage, sigma);
    ASSERT_TRUE(constants.describes(cage));
    for (const Vec2 eta : test_points(cage)) {
      Raw reference(cage.size());
      coordinates_detail::green_raw_edge_by_edge(cage, sigma, eta, reference.phi, reference.psi);
      for (const VectorIsa isa : isas) {
        Raw blocked(cage.size());
        const bool done =
            coordinates_detail::green_raw_blocked(constants, eta, blocked.phi, blocked.psi, isa);
        ASSERT_EQ(done, squares_are_normal(cage, eta)) << eta.x << ", " << eta.y;
        if (!done) {
          ++declined_points;
          continue;
        }
        ++blocked_points;
        ASSERT_EQ(blocked.phi, reference.phi)
            << "n = " << cage.size() << " isa " << int(isa) << " at " << eta.x << ", " << eta.y;
        ASSERT_EQ(blocked.psi, reference.psi)
            << "n = " << cage.size() << " isa " << int(isa) << " at " << eta.x << ", " << eta.y;
      }
    }
  }
  EXPECT_GT(blocked_points, 10 * declined_points);
}

TEST(GreenBlockedForm, DeclinesAtAVertexAndWhereSquaresLeaveTheNormalRange) {
  const Cage cage = render_cage();
  coordinates_detail::GreenCageConstants constants;
  constants.assign(cage, signed_area_sign(cage));
  Raw raw(cage.size());
  for (const Vec2 eta : {cage[5], cage[5] + Vec2{1e-150, 0.0}, Vec2{1e200, 0.0}}) {
    EXPECT_FALSE(coordinates_detail::green_raw_blocked(constants, eta, raw.phi, raw.psi,
                                                       coordinates_detail::fastest_vector_isa()));
  }
}

// The formulas of docs/math.md §3.3 as evaluated before the blocked form, with std::log,
// std::log1p and std::atan2 (ln|·| per vertex, L10 through log1p near ratio 1).
void std_green_raw(const Cage& cage, double sigma, Vec2 eta, std::vector<double>& phi,
                   std::vector<double>& psi) {
  const std::size_t n = cage.size();
  std::fill(phi.begin(), phi.end(), 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = (j + 1) % n;
    const std::size_t ip = sigma > 0.0 ? j : k, iq = sigma > 0.0 ? k : j;
    const Vec2 a = cage[iq] - cage[ip], b = cage[ip] - eta, c = cage[iq] - eta;
    const double log_b = std::log(std::hypot(b.x, b.y)), log_c = std::log(std::hypot(c.x, c.y));
    const double q = dot(a, a);
    const double r_over_q = 2.0 * dot(a, b) / q;
    const double ba = log_c < log_b ? cross(c, a) : cross(b, a);
    const double alpha = std::atan2(ba == 0.0 ? 0.0 : ba, dot(b, c));
    const double diff = dot(a, b + c), s = dot(b, b);
    const double l10 = std::abs(diff) < 0.5 * s ? std::log1p(diff / s) : 2.0 * (log_c - log_b);
    psi[j] = -0.25 * std::numbers::inv_pi * std::sqrt(q) *
             (2.0 * ba * alpha / q + 0.5 * r_over_q * l10 + 2.0 * log_c - 2.0);
    const double ba_l10 = 0.5 * ba * l10 / q, half_alpha_r = 0.5 * alpha * r_over_q;
    phi[ip] += 0.5 * std::numbers::inv_pi * (alpha + half_alpha_r - ba_l10);
    phi[iq] += 0.5 * std::numbers::inv_pi * (ba_l10 - half_alpha_r);
  }
}

double max_abs(const std::vector<double>& values) {
  double m = 0.0;
  for (const double v : values) m = std::max(m, std::abs(v));
  return m;
}

// Agreement to round-off: each φ_i within 1e-14 of max|φ| (≥ the interior's Σφ = 1 scale), each
// ψ_j within 2e-14 of max|ψ|, everywhere sampled (measured: 7e-16 and 5e-15). Vertices are
// excluded: there both move the point inward first (tested in green_test.cpp).
TEST(GreenCoordinates, AgreeWithTheStandardLibraryFormulasToRoundOff) {
  double worst_phi = 0.0, worst_psi = 0.0;
  for (const Cage& cage : test_cages()) {
    const double sigma = signed_area_sign(cage);
    for (const Vec2 eta : test_points(cage)) {
      if (std::find(cage.begin(), cage.end(), eta) != cage.end()) continue;
      Raw fast(cage.size()), reference(cage.size());
      green_coordinates(cage, eta, fast.phi, fast.psi);
      std_green_raw(cage, sigma, eta, reference.phi, reference.psi);
      const double phi_scale = std::max(1.0, max_abs(reference.phi));
      const double psi_scale = max_abs(reference.psi);
      const double phi_error = max_abs_diff(fast.phi, reference.phi) / phi_scale;
      const double psi_error = max_abs_diff(fast.psi, reference.psi) / psi_scale;
      worst_phi = std::max(worst_phi, phi_error);
      worst_psi = std::max(worst_psi, psi_error);
      ASSERT_LE(phi_error, 1e-14) << "n = " << cage.size() << " at " << eta.x << ", " << eta.y;
      ASSERT_LE(psi_error, 2e-14) << "n = " << cage.size() << " at " << eta.x << ", " << eta.y;
    }
  }
  RecordProperty("worst_phi_error", scientific(worst_phi));
  RecordProperty("worst_psi_error", scientific(worst_psi));
}

}  // namespace
}  // namespace morphox

// Property tests for Green / Cauchy–Green coordinates (docs/math.md §3, table §6.3).

#include "renderer/coordinates/green.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/renderer/coordinates/test_cages.h"

namespace morphox {
namespace {

using namespace coordinate_test;
using Complex = std::complex<double>;

struct Green {
  std::vector<double> phi;
  std::vector<double> psi;
};

Green green(const Cage& cage, Vec2 eta) {
  Green g{std::vector<double>(cage.size()), std::vector<double>(cage.size())};
  green_coordinates(cage, eta, g.phi, g.psi);
  return g;
}

// Raw coordinates, plus the §3.5 extension when eta is in the exit region of `open_edge`.
Green green_open(const Cage& cage, std::size_t open_edge, Vec2 eta) {
  Green g = green(cage, eta);
  if (green_in_open_edge_exit_region(cage, open_edge, eta)) {
    green_extend_through_open_edge(cage, open_edge, eta, g.phi, g.psi);
  }
  return g;
}

std::vector<Vec2> normals_of(const Cage& cage) {
  std::vector<Vec2> normals(cage.size());
  green_edge_normals(cage, normals);
  return normals;
}

// Σφ_i v_i + Σψ_j n_j: η inside, 0 outside.
Vec2 reproduce(const Cage& cage, const Green& g) {
  const std::vector<Vec2> normals = normals_of(cage);
  Vec2 p = combine(cage, g.phi);
  for (std::size_t j = 0; j < cage.size(); ++j) p += g.psi[j] * normals[j];
  return p;
}

Vec2 deform(const Cage& rest, const Cage& pose, Vec2 eta) {
  const Green g = green(rest, eta);
  return green_deform(rest, pose, g.phi, g.psi);
}

// ψ of reversed(cage) in the user order of `cage`: user edge j = v_j → v_{j+1} is the reversed
// list's edge n − 2 − j (mod n), the same segment run backwards.
std::vector<double> psi_in_user_order(const std::vector<double>& psi_of_reversed) {
  const std::size_t n = psi_of_reversed.size();
  std::vector<double> psi(n);
  for (std::size_t j = 0; j < n; ++j) psi[j] = psi_of_reversed[(2 * n - 2 - j) % n];
  return psi;
}

// A non-affine pose: every vertex moved by up to 10 % of L.
Cage random_pose(const Cage& rest, std::uint64_t seed) {
  const double l = bbox_diameter(rest);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> shift(-0.1 * l, 0.1 * l);
  Cage pose = rest;
  for (Vec2& v : pose) v += Vec2{shift(rng), shift(rng)};
  return pose;
}

// Finite-difference checks are relative to max(|f'|, kSlopeFloor). The poses are the rest cage
// moved by ≤ 10 %, so |f'| ≈ 1 inside; exterior slopes decay like (L/d)², and below ~0.05 the
// difference noise e_F/h (e_F ≈ 1e-13·L, the rounding of F itself) dominates any real error.
constexpr double kSlopeFloor = 0.05;

// ---------------------------------------------------------------------------------------------
// Properties over cage shape × orientation.

class GreenCage : public ::testing::TestWithParam<std::tuple<CageShape, bool>> {
 protected:
  void SetUp() override {
    const auto& [shape, reverse] = GetParam();
    cage_ = reverse ? reversed(shape.cage) : shape.cage;
    diameter_ = bbox_diameter(cage_);
    sigma_ = signed_area(cage_) > 0.0 ? 1.0 : -1.0;
  }

  std::vector<Vec2> random_points(int count, std::uint64_t seed) const {
    return coordinate_test::random_points(cage_, count, seed);
  }

  // Central-difference Jacobian columns ∂F/∂x, ∂F/∂y with step h.
  std::pair<Vec2, Vec2> fd_jacobian(const Cage& pose, Vec2 eta, double h) const {
    const Vec2 fx = (1.0 / (2.0 * h)) *
                    (deform(cage_, pose, eta + Vec2{h, 0}) - deform(cage_, pose, eta - Vec2{h, 0}));
    const Vec2 fy = (1.0 / (2.0 * h)) *
                    (deform(cage_, pose, eta + Vec2{0, h}) - deform(cage_, pose, eta - Vec2{0, h}));
    return {fx, fy};
  }

  // Fourth-order central differences (−F(+2h) + 8F(+h) − 8F(−h) + F(−2h)) / 12h: truncation
  // ~(h/d)⁴ lets h be large enough that the rounding noise of F (≈1e-13·L) over h stays small.
  std::pair<Vec2, Vec2> fd4_jacobian(const Cage& pose, Vec2 eta, double h) const {
    const auto column = [&](Vec2 step) {
      return (1.0 / (12.0 * h)) *
             (8.0 * (deform(cage_, pose, eta + step) - deform(cage_, pose, eta - step)) -
              (deform(cage_, pose, eta + 2.0 * step) - deform(cage_, pose, eta - 2.0 * step)));
    };
    return {column({h, 0}), column({0, h})};
  }

  Cage cage_;
  double diameter_ = 0.0;
  double sigma_ = 1.0;
};

TEST_P(GreenCage, PartitionOfUnityInsideZeroOutside) {
  double worst = 0.0;
  for (const Vec2 eta : random_points(2000, 1)) {
    const Green g = green(cage_, eta);
    ASSERT_TRUE(all_finite(g.phi) && all_finite(g.psi));
    const double error = std::abs(sum(g.phi) - (inside(cage_, eta) ? 1.0 : 0.0));
    EXPECT_LE(error, 1e-12) << eta.x << "," << eta.y;
    worst = std::max(worst, error);
  }
  RecordProperty("max_partition_error", scientific(worst));
}

TEST_P(GreenCage, ReproductionInsideZeroOutside) {
  double worst = 0.0;
  for (const Vec2 eta : random_points(2000, 2)) {
    const Vec2 expected = inside(cage_, eta) ? eta : Vec2{};
    const double error = length(reproduce(cage_, green(cage_, eta)) - expected);
    EXPECT_LE(error, 1e-12 * diameter_) << eta.x << "," << eta.y;
    worst = std::max(worst, error / diameter_);
  }
  RecordProperty("max_reproduction_error_over_L", scientific(worst));
}

TEST_P(GreenCage, BothOrientationsGiveTheSameResultsInUserOrder) {
  const Cage flipped = reversed(cage_);
  for (const Vec2 eta : random_points(300, 3)) {
    const Green g = green(cage_, eta);
    const Green h = green(flipped, eta);
    EXPECT_LE(max_abs_diff(g.phi, reversed(h.phi)), 1e-14);
    EXPECT_LE(max_abs_diff(g.psi, psi_in_user_order(h.psi)), 1e-14 * diameter_);
  }
}

TEST_P(GreenCage, DeformedMapReproducesSimilarities) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> log_scale(-1.0, 1.0);
  std::uniform_real_distribution<double> shift(-2.0 * diameter_, 2.0 * diameter_);
  for (int trial = 0; trial < 4; ++trial) {
    const double theta = angle(rng);
    const double c = std::cos(theta), s = std::sin(theta), k = std::exp(log_scale(rng));
    const Vec2 t = {shift(rng), shift(rng)};
    const auto transform = [&](Vec2 p) {
      return Vec2{k * (c * p.x - s * p.y) + t.x, k * (s * p.x + c * p.y) + t.y};
    };
    Cage pose;
    for (const Vec2 v : cage_) pose.push_back(transform(v));
    const double pose_diameter = bbox_diameter(pose);
    for (const Vec2 eta : random_points(200, 10 + trial)) {
      // Raw GC collapse the exterior: F = 0 there for any similarity pose.
      const Vec2 expected = inside(cage_, eta) ? transform(eta) : Vec2{};
      EXPECT_LE(length(deform(cage_, pose, eta) - expected), 1e-12 * pose_diameter);
    }
  }
}

TEST_P(GreenCage, CoordinatesAreSimilarityInvariant) {
  // φ(T(P), T(η)) = φ(P, η). ψ = −∫G dσ picks up −k·ℓ_j·ln(k)/2π under a scale k (G is a log),
  // which cancels in Σψ_j n_j; under a rigid motion ψ is invariant too.
  const double c = std::cos(0.7), s = std::sin(0.7);
  const Vec2 t = {0.3 * diameter_, -1.2 * diameter_};
  for (const double k : {1.0, 1.9}) {
    const auto transform = [&](Vec2 p) {
      return Vec2{k * (c * p.x - s * p.y) + t.x, k * (s * p.x + c * p.y) + t.y};
    };
    Cage moved;
    for (const Vec2 v : cage_) moved.push_back(transform(v));
    for (const Vec2 eta : random_points(300, 5)) {
      if (distance_to_boundary(cage_, eta) < 1e-3 * diameter_) continue;  // input rounding
      const Green g = green(cage_, eta);
      Green h = green(moved, transform(eta));
      for (std::size_t j = 0; j < cage_.size(); ++j) {
        const double l = length(cage_[(j + 1) % cage_.size()] - cage_[j]);
        h.psi[j] = (h.psi[j] + k * l * std::log(k) / (2.0 * std::numbers::pi)) / k;
      }
      EXPECT_LE(max_abs_diff(g.phi, h.phi), 1e-12);
      EXPECT_LE(max_abs_diff(g.psi, h.psi), 1e-12 * diameter_);
    }
  }
}

TEST_P(GreenCage, CauchyGreenFormAgreesWithRealForm) {
  const std::size_t n = cage_.size();
  const Cage pose = random_pose(cage_, 6);
  std::vector<Complex> cg(n);
  double worst = 0.0;
  for (const Vec2 eta : random_points(500, 7)) {
    const Green g = green(cage_, eta);
    cauchy_green_coordinates(cage_, eta, cg);
    Complex f;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t prev = (i + n - 1) % n;
      const double l_prev = length(cage_[i] - cage_[prev]);
      const double l_next = length(cage_[(i + 1) % n] - cage_[i]);
      const Complex expected{g.phi[i], -sigma_ * (g.psi[prev] / l_prev - g.psi[i] / l_next)};
      EXPECT_LE(std::abs(cg[i] - expected), 1e-13) << i << " at " << eta.x << "," << eta.y;
      worst = std::max(worst, std::abs(cg[i] - expected));
      f += cg[i] * Complex{pose[i].x, pose[i].y};
    }
    const Vec2 real_form = green_deform(cage_, pose, g.phi, g.psi);
    EXPECT_LE(std::abs(f - Complex{real_form.x, real_form.y}), 1e-12 * diameter_);
    Complex total;
    for (const Complex value : cg) total += value;
    EXPECT_LE(std::abs(total - (inside(cage_, eta) ? 1.0 : 0.0)), 1e-12);
  }
  RecordProperty("max_complex_vs_real_difference", scientific(worst));
}

TEST_P(GreenCage, DeformedMapSatisfiesCauchyRiemann) {
  const Cage pose = random_pose(cage_, 8);
  const double h = 1e-5 * diameter_;
  int tested = 0;
  for (const Vec2 eta : random_points(600, 9)) {
    if (distance_to_boundary(cage_, eta) < 0.05 * diameter_) continue;
    const auto [fx, fy] = fd_jacobian(pose, eta, h);
    // Holomorphic: ∂F_x/∂x = ∂F_y/∂y and ∂F_x/∂y = −∂F_y/∂x.
    const double scale = std::max({length(fx), length(fy), kSlopeFloor});
    EXPECT_LE(std::abs(fx.x - fy.y) + std::abs(fy.x + fx.y), 1e-7 * scale)
        << eta.x << "," << eta.y << (inside(cage_, eta) ? " inside" : " outside");
    ++tested;
  }
  EXPECT_GT(tested, 50);
}

TEST_P(GreenCage, AnalyticDerivativeMatchesFiniteDifferences) {
  const Cage pose = random_pose(cage_, 10);
  const double h = 1e-4 * diameter_;
  double worst = 0.0;
  for (const Vec2 eta : random_points(600, 11)) {
    if (distance_to_boundary(cage_, eta) < 0.05 * diameter_) continue;
    const Complex analytic = green_derivative(cage_, pose, eta);
    const auto [fx, fy] = fd4_jacobian(pose, eta, h);
    // Jacobian [[Re f', −Im f'], [Im f', Re f']]: the x-column is f' itself.
    const double error = std::abs(analytic - Complex{fx.x, fx.y});
    const double scale = std::max(std::abs(analytic), kSlopeFloor);
    EXPECT_LE(error, 1e-8 * scale)
        << eta.x << "," << eta.y << (inside(cage_, eta) ? " inside" : " outside");
    EXPECT_LE(std::abs(analytic - Complex{fy.y, -fy.x}), 1e-8 * scale);
    worst = std::max(worst, error / scale);
  }
  RecordProperty("max_derivative_relative_error", scientific(worst));
}

TEST_P(GreenCage, DerivativeOfSimilarityPoseIsItsFactorInside) {
  const Complex factor = std::polar(1.7, 0.4);
  Cage pose;
  for (const Vec2 v : cage_) {
    const Complex w = factor * Complex{v.x, v.y} + Complex{5.0, -3.0};
    pose.push_back({w.real(), w.imag()});
  }
  for (const Vec2 eta : random_points(300, 12)) {
    if (!inside(cage_, eta) || distance_to_boundary(cage_, eta) < 1e-3 * diameter_) continue;
    EXPECT_LE(std::abs(green_derivative(cage_, pose, eta) - factor), 1e-12);
  }
}

TEST_P(GreenCage, OpenEdgeExtensionIsContinuousClosedEdgesJump) {
  const std::size_t n = cage_.size();
  const Cage pose = random_pose(cage_, 13);
  const std::vector<Vec2> normals = normals_of(cage_);
  const double delta = 1e-6 * diameter_;
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 mid = 0.5 * (cage_[j] + cage_[(j + 1) % n]);
    const Vec2 in = mid - delta * normals[j];
    const Vec2 out = mid + delta * normals[j];
    ASSERT_TRUE(green_in_open_edge_exit_region(cage_, j, out)) << j;
    ASSERT_FALSE(green_in_open_edge_exit_region(cage_, j, in)) << j;

    const Vec2 f_in = deform(cage_, pose, in);
    const Green extended = green_open(cage_, j, out);
    const Vec2 f_out = green_deform(cage_, pose, extended.phi, extended.psi);
    // Continuous: the change is the step 2δ times |f'| (plus rounding).
    const double slope = std::abs(green_derivative(cage_, pose, in));
    EXPECT_LE(length(f_out - f_in), 4.0 * delta * slope + 1e-12 * diameter_) << "edge " << j;

    // Closed edge: the raw exterior value jumps by the edge similarity S_j(η) = O(L).
    const Vec2 f_raw_out = deform(cage_, pose, out);
    EXPECT_GT(length(f_raw_out - f_in), 1e-3 * diameter_) << "edge " << j;
  }
}

INSTANTIATE_TEST_SUITE_P(GreenShapes, GreenCage,
                         ::testing::Combine(::testing::ValuesIn(cage_shapes()), ::testing::Bool()),
                         [](const ::testing::TestParamInfo<GreenCage::ParamType>& info) {
                           return std::get<0>(info.param).name +
                                  (std::get<1>(info.param) ? "_Reversed" : "_AsGiven");
                         });

// ---------------------------------------------------------------------------------------------
// Reference values (signed area > 0 for the listed vertex orders), robustness, validation.

struct Reference {
  const char* name;
  const Cage* cage;
  Vec2 eta;
  std::vector<double> phi;
  std::vector<double> psi;
};

TEST(GreenReference, SixtyDigitValuesInBothOrientations) {
  ASSERT_GT(signed_area(kUnitSquare), 0.0);
  ASSERT_GT(signed_area(kP7), 0.0);
  const double centre_psi =
      (2.0 - std::numbers::pi / 2.0 + std::numbers::ln2) / (4.0 * std::numbers::pi);
  EXPECT_NEAR(centre_psi, 0.08931384313005825, 1e-16);
  const std::vector<Reference> references = {
      {"square centre",
       &kUnitSquare,
       {0.5, 0.5},
       {0.25, 0.25, 0.25, 0.25},
       {centre_psi, centre_psi, centre_psi, centre_psi}},
      {"square (1/4,1/4)",
       &kUnitSquare,
       {0.25, 0.25},
       {0.421650213396978, 0.210041913056813, 0.158265960489395, 0.210041913056813},
       {0.147627441238809, 0.029319567692601, 0.029319567692601, 0.147627441238809}},
      {"P7 (1.25,1.25)",
       &kP7,
       {1.25, 1.25},
       {0.064037499840847, 0.144479679115834, 0.274302296079753, 0.191558083720057,
        0.097311323521897, 0.049750665159180, 0.178560452562431},
       {0.006284968720978, 0.092902183405970, 0.098617333834989, -0.002069013003450,
        -0.076691851478875, -0.079892264174887, -0.031025820394517}},
  };
  for (const Reference& r : references) {
    const Green g = green(*r.cage, r.eta);
    EXPECT_LE(max_abs_diff(g.phi, r.phi), 1e-14) << r.name;
    EXPECT_LE(max_abs_diff(g.psi, r.psi), 1e-14) << r.name;
    const Green h = green(reversed(*r.cage), r.eta);
    EXPECT_LE(max_abs_diff(reversed(h.phi), r.phi), 1e-14) << r.name << " reversed";
    EXPECT_LE(max_abs_diff(psi_in_user_order(h.psi), r.psi), 1e-14) << r.name << " reversed";
  }
}

TEST(GreenReference, NotAffinePrecise) {
  // Unit square → [0,2]×[0,1] is affine, yet (¼,¼) does not go to (½,¼).
  const Cage rectangle = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  const Vec2 f = deform(kUnitSquare, rectangle, {0.25, 0.25});
  EXPECT_NEAR(f.x, 0.6183078735462088, 1e-14);
  EXPECT_NEAR(f.y, 0.1316921264537912, 1e-14);
  const Vec2 g = deform(reversed(kUnitSquare), reversed(rectangle), {0.25, 0.25});
  EXPECT_NEAR(g.x, 0.6183078735462088, 1e-14);
  EXPECT_NEAR(g.y, 0.1316921264537912, 1e-14);
}

TEST(GreenEdgeNormals, OutwardInEitherOrientation) {
  const std::vector<Vec2> n = normals_of(kUnitSquare);
  EXPECT_EQ(n[0], (Vec2{0, -1}));  // edge (0,0)→(1,0) of the square [0,1]²
  EXPECT_EQ(n[1], (Vec2{1, 0}));
  const std::vector<Vec2> m = normals_of(reversed(kUnitSquare));  // edge 0 = (0,1)→(1,1)
  EXPECT_EQ(m[0], (Vec2{0, 1}));
  EXPECT_EQ(m[2], (Vec2{0, -1}));  // (1,0)→(0,0)
  EXPECT_EQ(m[3], (Vec2{-1, 0}));  // (0,0)→(0,1)
}

TEST(GreenRobustness, FiniteNextToAndOnEdgesAndTheirLines) {
  Cage shifted = kP7;  // edge 2 = (7/4,1/2)→(7/4,5/2) moved onto x = 0, interior at x < 0
  for (Vec2& v : shifted) v.x -= 1.75;
  for (const Cage& cage : {shifted, reversed(shifted)}) {
    for (const double dx : {-1e-300, 1e-300, -1e-200, 1e-200, 0.0}) {
      const Vec2 eta = {dx, 1.5};
      const Green g = green(cage, eta);
      ASSERT_TRUE(all_finite(g.phi) && all_finite(g.psi)) << dx;
      // dx = 0 lies on the segment: the interior limit.
      const bool in = dx <= 0.0;
      EXPECT_NEAR(sum(g.phi), in ? 1.0 : 0.0, 1e-12) << dx << (&cage == &shifted ? "" : " rev");
      EXPECT_LE(length(reproduce(cage, g) - (in ? eta : Vec2{})), 1e-12) << dx;
    }
    // On the supporting line of edge 2 beyond either end (SRT = 0 in the textbook form).
    for (const Vec2 eta : {Vec2{0, 3}, Vec2{0, 0}, Vec2{0, -7}, Vec2{0, 40}}) {
      const Green g = green(cage, eta);
      ASSERT_TRUE(all_finite(g.phi) && all_finite(g.psi));
      EXPECT_NEAR(sum(g.phi), 0.0, 1e-12);
      EXPECT_LE(length(reproduce(cage, g)), 1e-12 * 10.0);
    }
  }
  // 1e-300 from the vertex (0,0) of P7, inside its wedge between y = x and y = 3x.
  for (const Cage& cage : {kP7, reversed(kP7)}) {
    const Vec2 eta = {1e-300, 2e-300};
    const Green g = green(cage, eta);
    ASSERT_TRUE(all_finite(g.phi) && all_finite(g.psi));
    EXPECT_NEAR(sum(g.phi), 1.0, 1e-12);
    EXPECT_LE(length(reproduce(cage, g) - eta), 1e-12);
  }
}

TEST(GreenRobustness, ExactlyAtVerticesMovesInward) {
  for (const Cage& base : {kP7, cage_shapes()[4].cage}) {
    for (const Cage& cage : {base, reversed(base)}) {
      const double l = bbox_diameter(cage);
      std::vector<Complex> cg(cage.size());
      for (const Vec2 v : cage) {
        const Green g = green(cage, v);
        ASSERT_TRUE(all_finite(g.phi) && all_finite(g.psi));
        EXPECT_NEAR(sum(g.phi), 1.0, 1e-12);  // evaluated just inside
        EXPECT_LE(length(reproduce(cage, g) - v), 1.01e-9 * l);
        EXPECT_GT(length(reproduce(cage, g) - v), 0.99e-9 * l);
        cauchy_green_coordinates(cage, v, cg);
        for (const Complex c : cg) ASSERT_TRUE(std::isfinite(c.real()) && std::isfinite(c.imag()));
        const Complex d = green_derivative(cage, random_pose(cage, 14), v);
        ASSERT_TRUE(std::isfinite(d.real()) && std::isfinite(d.imag()));
      }
    }
  }
}

TEST(GreenOpenEdge, ExtensionMismatchesAcrossOtherEdges) {
  // The extension through edge j is the continuation through j only; applied beyond another
  // edge k it differs from the interior map by S_j − S_k (docs/math.md §3.5).
  const Cage pose = random_pose(kP7, 15);
  const std::vector<Vec2> normals = normals_of(kP7);
  const std::size_t j = 2, k = 5;
  const Vec2 mid = 0.5 * (kP7[k] + kP7[k + 1]);
  const double delta = 1e-6;
  const Vec2 f_in = deform(kP7, pose, mid - delta * normals[k]);
  Green g = green(kP7, mid + delta * normals[k]);
  EXPECT_FALSE(green_in_open_edge_exit_region(kP7, j, mid + delta * normals[k]));
  green_extend_through_open_edge(kP7, j, mid + delta * normals[k], g.phi, g.psi);
  EXPECT_GT(length(green_deform(kP7, pose, g.phi, g.psi) - f_in), 1e-2);
}

TEST(GreenOpenEdge, ExitRegionPredicate) {
  // Edge 0 of the unit square: (0,0)→(1,0), outward normal (0,−1).
  EXPECT_TRUE(green_in_open_edge_exit_region(kUnitSquare, 0, {0.5, -3.0}));
  EXPECT_TRUE(green_in_open_edge_exit_region(kUnitSquare, 0, {0.0, -0.1}));
  EXPECT_TRUE(green_in_open_edge_exit_region(kUnitSquare, 0, {1.0, -0.1}));
  EXPECT_FALSE(green_in_open_edge_exit_region(kUnitSquare, 0, {0.5, 0.1}));
  EXPECT_FALSE(green_in_open_edge_exit_region(kUnitSquare, 0, {1.1, -0.1}));
  EXPECT_FALSE(green_in_open_edge_exit_region(kUnitSquare, 0, {-0.1, -0.1}));
  EXPECT_TRUE(green_in_open_edge_exit_region(reversed(kUnitSquare), 2, {0.5, -3.0}));
  // The extension represents η exactly by the open edge: φ_j = α₁, φ_{j+1} = α₂, ψ_j = β.
  std::vector<double> phi(4, 0.0), psi(4, 0.0);
  green_extend_through_open_edge(kUnitSquare, 0, {0.25, -2.0}, phi, psi);
  EXPECT_EQ(phi, (std::vector<double>{0.75, 0.25, 0, 0}));
  EXPECT_EQ(psi, (std::vector<double>{2.0, 0, 0, 0}));
}

TEST(GreenValidation, RejectsBadInputs) {
  std::vector<double> phi(7), psi(7), short_psi(6);
  std::vector<Complex> cg(6);
  EXPECT_THROW(green_coordinates(kP7, {1.25, 1.25}, phi, short_psi), std::invalid_argument);
  EXPECT_THROW(cauchy_green_coordinates(kP7, {1.25, 1.25}, cg), std::invalid_argument);
  const Cage two = {{0, 0}, {1, 0}};
  std::vector<double> two_phi(2), two_psi(2);
  EXPECT_THROW(green_coordinates(two, {0.5, 0.5}, two_phi, two_psi), std::invalid_argument);
  const Cage flat = {{0, 0}, {1, 0}, {2, 0}};
  std::vector<double> three_phi(3), three_psi(3);
  EXPECT_THROW(green_coordinates(flat, {0.5, 0.5}, three_phi, three_psi), std::invalid_argument);
  const Cage repeated = {{0, 0}, {1, 0}, {1, 0}, {0, 1}};
  std::vector<double> four_phi(4), four_psi(4);
  EXPECT_THROW(green_coordinates(repeated, {0.2, 0.2}, four_phi, four_psi), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(green_coordinates(kP7, {nan, 1.0}, phi, psi), std::invalid_argument);
  Cage bad = kP7;
  bad[3].x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(green_coordinates(bad, {1.25, 1.25}, phi, psi), std::invalid_argument);
  EXPECT_THROW(green_deform(kP7, kUnitSquare, phi, psi), std::invalid_argument);
  EXPECT_THROW(green_derivative(kP7, kUnitSquare, {1.25, 1.25}), std::invalid_argument);
  EXPECT_THROW(green_in_open_edge_exit_region(kP7, 7, {1.25, 1.25}), std::invalid_argument);
}

}  // namespace
}  // namespace morphox

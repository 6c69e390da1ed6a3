// The coordinate functions of include/morphox/coordinates.h: cage checks, the methods' spellings,
// the families at points and the Green map's Jacobian.
#include "morphox/coordinates.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace morphox {
namespace {

const std::vector<Vec2> kSquare{{0, 0}, {100, 0}, {100, 80}, {0, 80}};

TEST(ApiCoordinates, SimpleCages) {
  EXPECT_TRUE(is_simple_cage(kSquare));
  EXPECT_FALSE(is_simple_cage(std::vector<Vec2>{{0, 0}, {1, 0}}));
  // A bow tie crosses itself.
  EXPECT_FALSE(is_simple_cage(std::vector<Vec2>{{0, 0}, {10, 10}, {10, 0}, {0, 10}}));
  EXPECT_THROW(CoordinateField({.cage = {{0, 0}, {10, 10}, {10, 0}, {0, 10}}}),
               std::invalid_argument);
}

TEST(ApiCoordinates, MethodsAreSpelledAsInScenes) {
  EXPECT_EQ(coordinate_method_spellings(),
            (std::vector<std::string_view>{"mean-value", "harmonic", "green"}));
  EXPECT_EQ(coordinate_method_named("harmonic"), CoordinateMethod::harmonic);
  EXPECT_EQ(coordinate_method_named("mean-value"), CoordinateMethod::mean_value);
  EXPECT_FALSE(coordinate_method_named("mean_value"));
}

TEST(ApiCoordinates, EveryFamilyReproducesAnInteriorPoint) {
  for (const CoordinateMethod method :
       {CoordinateMethod::mean_value, CoordinateMethod::harmonic, CoordinateMethod::green}) {
    const CoordinateField field({.method = method, .cage = kSquare});
    const std::size_t n = kSquare.size();
    ASSERT_EQ(field.size(), method == CoordinateMethod::green ? 2 * n : n);
    std::vector<double> c(field.size());
    const Vec2 point{30.5, 50.25};
    ASSERT_TRUE(field.evaluate(point, c));
    Vec2 reproduced;
    for (std::size_t i = 0; i < n; ++i) reproduced += c[i] * kSquare[i];
    if (method == CoordinateMethod::green) {
      // φ alone does not reproduce the point: ψ times the edges' scaled normals does the rest.
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) sum += c[i];
      EXPECT_NEAR(sum, 1.0, 1e-12);
    } else {
      EXPECT_LT(length(reproduced - point), method == CoordinateMethod::harmonic ? 0.5 : 1e-9);
    }
    if (method == CoordinateMethod::mean_value) {
      EXPECT_EQ(c, mean_value_coordinates(kSquare, point));
    }
  }
}

TEST(ApiCoordinates, TheGreenJacobianIsTheMapsSimilarity) {
  const CoordinateField green({.method = CoordinateMethod::green, .cage = kSquare});
  // The rest pose maps every point to itself: the identity.
  const std::array<double, 4> identity = green.jacobian({40, 30}, kSquare);
  EXPECT_NEAR(identity[0], 1.0, 1e-12);
  EXPECT_NEAR(identity[1], 0.0, 1e-12);
  EXPECT_NEAR(identity[2], 0.0, 1e-12);
  EXPECT_NEAR(identity[3], 1.0, 1e-12);
  // Twice the size, turned by 90°: [[0, −2], [2, 0]] everywhere (a similarity of the cage).
  std::vector<Vec2> turned;
  for (const Vec2 v : kSquare) turned.push_back({-2 * v.y, 2 * v.x});
  const std::array<double, 4> j = green.jacobian({70, 20}, turned);
  EXPECT_NEAR(j[0], 0.0, 1e-9);
  EXPECT_NEAR(j[1], -2.0, 1e-9);
  EXPECT_NEAR(j[2], 2.0, 1e-9);
  EXPECT_NEAR(j[3], 0.0, 1e-9);
  EXPECT_THROW(green.jacobian({40, 30}, std::vector<Vec2>(3)), std::invalid_argument);
  const CoordinateField mean_value({.cage = kSquare});
  EXPECT_THROW(mean_value.jacobian({40, 30}, kSquare), std::logic_error);
}

}  // namespace
}  // namespace morphox

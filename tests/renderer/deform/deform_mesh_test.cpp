// Deforming a prepared mesh with either table form: the pose-basis table renders the timeline's
// poses as the coordinate table does (within their float rounding), the rest exactly, and a
// pose outside its span through the direct evaluation (mean value and Green: the coordinate
// table's bits).

#include "renderer/deform/deform_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/polygon.h"
#include "renderer/render/prepare.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

const std::vector<Vec2> kCage = {{10, 12}, {44, 8},  {84, 16}, {72, 38},
                                 {86, 62}, {48, 54}, {30, 64}, {14, 44}};

Pose bent() {
  Pose pose = kCage;
  pose[2] += Vec2{6.0, -4.0};
  pose[5] += Vec2{-3.0, 7.0};
  return pose;
}

Pose stretched() {
  Pose pose = kCage;
  for (Vec2& v : pose) v = Vec2{10 + 1.3 * (v.x - 10), v.y + 0.2 * v.x};
  pose[6] += Vec2{2.0, 5.0};
  return pose;
}

// Rest at frame 1, the bend at 9, the stretch at 17, with catmull-rom in-betweens.
Scene keyed(CoordinateMethod method, std::vector<int> open_edges = {}) {
  Scene scene = testing::make_scene(kCage, Exterior::clear);
  scene.coordinates.method = method;
  scene.coordinates.green.open_edges = std::move(open_edges);
  scene.timeline.interpolation = Interpolation::catmull_rom;
  for (const auto& [frame, pose] :
       std::vector<std::pair<int, Pose>>{{9, bent()}, {17, stretched()}}) {
    Key key;
    key.frame = frame;
    key.pose.base = PoseSpec::Base::vertices;
    key.pose.vertices = pose;
    scene.timeline.keys.push_back(key);
  }
  Key rest;
  scene.timeline.keys.insert(scene.timeline.keys.begin(), rest);
  return scene;
}

std::vector<Vec2> deformed(const PreparedScene& prepared, const CoordinateTable& table,
                           const Pose& pose) {
  std::vector<Vec2> out(prepared.mesh.vertices.size());
  deform_mesh_vertices(table, prepared.mesh, prepared.settings.rest_cage, pose, out);
  return out;
}

double largest_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b,
                          const PreparedScene& prepared) {
  double worst = 0.0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    // Harmonic values exist inside the cage only (and on it): compare what is drawn.
    if (prepared.settings.method == CoordinateMethod::harmonic &&
        prepared.mesh.cage_location[p].edge < 0 &&
        !point_in_polygon(prepared.settings.rest_cage, prepared.mesh.vertices[p])) {
      continue;
    }
    worst = std::max(worst, length(a[p] - b[p]));
  }
  return worst;
}

class DeformMesh : public ::testing::TestWithParam<CoordinateMethod> {};

TEST_P(DeformMesh, ThePoseBasisTableRendersTheTimelineAsTheCoordinatesDo) {
  const PreparedScene prepared = prepare_scene(keyed(GetParam()), Image(96, 72));
  ASSERT_TRUE(prepared.table.basis.has_value());
  EXPECT_EQ(prepared.table.basis->dimension(), 2u);
  EXPECT_TRUE(prepared.table.phi.empty());
  const CoordinateTable coordinates =
      coordinate_form(prepared.table, prepared.mesh, prepared.settings.rest_cage);
  EXPECT_FALSE(coordinates.basis.has_value());
  EXPECT_LE(2 * prepared.table.bytes(), coordinates.bytes());
  for (double frame = 1.0; frame <= 17.0; frame += 0.75) {
    const Pose pose = prepared.timeline.pose_at(frame);
    ASSERT_TRUE(table_renders_pose(prepared.table, prepared.settings.rest_cage, pose)) << frame;
    // Both are float tables of the same map: 2⁻²⁴ of motions of ~10 px apart, and the solver's
    // round-off for harmonic.
    EXPECT_LT(largest_difference(deformed(prepared, prepared.table, pose),
                                 deformed(prepared, coordinates, pose), prepared),
              1e-5)
        << frame;
  }
  // The rest pose comes back exactly.
  EXPECT_EQ(deformed(prepared, prepared.table, kCage), prepared.mesh.vertices);
}

TEST_P(DeformMesh, APoseOutsideTheBasisIsEvaluatedDirectly) {
  const PreparedScene prepared = prepare_scene(keyed(GetParam()), Image(96, 72));
  Pose other = kCage;
  other[0] += Vec2{5.0, 5.0};
  ASSERT_FALSE(table_renders_pose(prepared.table, prepared.settings.rest_cage, other));
  std::vector<Vec2> out(prepared.mesh.vertices.size());
  EXPECT_THROW(deform_points(prepared.table, prepared.settings.rest_cage, other, out),
               std::invalid_argument);
  const CoordinateTable coordinates =
      coordinate_form(prepared.table, prepared.mesh, prepared.settings.rest_cage);
  const std::vector<Vec2> direct = deformed(prepared, prepared.table, other);
  const std::vector<Vec2> expected = deformed(prepared, coordinates, other);
  if (GetParam() == CoordinateMethod::harmonic) {
    // A solve of the pose's two components against the table's n columns: round-off apart.
    EXPECT_LT(largest_difference(direct, expected, prepared), 1e-5);
  } else {
    EXPECT_EQ(direct, expected);  // the coordinate table's bits
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, DeformMesh,
                         ::testing::Values(CoordinateMethod::mean_value, CoordinateMethod::harmonic,
                                           CoordinateMethod::green));

TEST(DeformMeshGreen, PartialCagesKeepTheirBranchesInBothForms) {
  // Open edges 1 and 3: vertices beyond them take the continuation, in either form.
  const PreparedScene prepared =
      prepare_scene(keyed(CoordinateMethod::green, {1, 3}), Image(96, 72));
  ASSERT_TRUE(prepared.table.basis.has_value());
  const CoordinateTable coordinates =
      coordinate_form(prepared.table, prepared.mesh, prepared.settings.rest_cage);
  for (double frame : {5.0, 9.0, 12.5, 17.0}) {
    const Pose pose = prepared.timeline.pose_at(frame);
    EXPECT_LT(largest_difference(deformed(prepared, prepared.table, pose),
                                 deformed(prepared, coordinates, pose), prepared),
              1e-5)
        << frame;
  }
  Pose other = kCage;
  other[4] += Vec2{-3.0, 2.0};
  EXPECT_EQ(deformed(prepared, prepared.table, other), deformed(prepared, coordinates, other));
}

}  // namespace
}  // namespace morphox

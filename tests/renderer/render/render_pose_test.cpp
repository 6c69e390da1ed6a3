// render_pose: one pose of the cage, forward (the prepared mesh deformed and drawn) or inverse
// (render_inverse); a pose with the wrong vertex count is refused.

#include "renderer/render/render_pose.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <stdexcept>
#include <string>

#include "renderer/render/coverage.h"
#include "renderer/render/render_internal.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::arrow_cage;
using testing::make_scene;
using testing::pattern_image;

TEST(RenderPose, ForwardATranslatedPoseShowsTheSourceTranslated) {
  // The exterior deforms with the cage: a translation moves the whole mesh.
  const Scene scene = make_scene(arrow_cage(), Exterior::clear, Filter::nearest);
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  Pose pose = arrow_cage();
  for (Vec2& v : pose) v += Vec2{4.0, -3.0};
  const Image out = render_pose(prepared, pose);
  const std::vector<float> coverage = render_coverage(prepared, pose);
  int compared = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (coverage[std::size_t(y) * 64 + x] != 1.0f) continue;  // the antialiased edge aside
      for (int c = 0; c < 4; ++c) {
        ASSERT_EQ(out.at(x, y)[c], prepared.source.at(x - 4, y + 3)[c]) << x << "," << y;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 800);
}

TEST(RenderPose, ForwardDrawsThePreparedMeshDeformedToThePose) {
  const Scene scene = make_scene(arrow_cage(), Exterior::deform, Filter::bilinear);
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  Pose pose = arrow_cage();
  pose[2] += Vec2{3.0, 5.0};
  DeformedMesh deformed = deformed_mesh(prepared, pose);
  EXPECT_TRUE(std::ranges::equal(
      render_pose(prepared, pose).pixels(),
      render_detail::draw_mesh(prepared, deformed, prepared.mesh.vertices).pixels()));
}

TEST(RenderPose, InverseMappingIsRenderInverse) {
  Scene scene = make_scene(arrow_cage(), Exterior::clear, Filter::bilinear);
  scene.coordinates.mapping = Mapping::inverse;
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  Pose pose = arrow_cage();
  pose[5] += Vec2{-2.0, 3.0};
  EXPECT_TRUE(std::ranges::equal(render_pose(prepared, pose).pixels(),
                                 render_detail::render_inverse(prepared, pose).pixels()));
}

TEST(RenderPose, RefusesAPoseWithAnotherVertexCount) {
  const Scene scene = make_scene(arrow_cage());
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  Pose pose = arrow_cage();
  pose.pop_back();
  try {
    render_pose(prepared, pose);
    ADD_FAILURE() << "accepted a pose of 7 vertices for an 8-vertex cage";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("one vertex per cage vertex"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace morphox

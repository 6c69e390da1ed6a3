#include "renderer/render/render_settings.h"

#include <gtest/gtest.h>

#include "core/output_format.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

const std::vector<Vec2> kCage = {{10, 8}, {54, 10}, {50, 40}, {12, 38}};

// Every field of RenderSettings, each set in the scene to a value other than its default.
TEST(RenderSettings, ResolveTakesEverySettingFromTheScene) {
  Scene scene = testing::make_scene(kCage, Exterior::clear, Filter::bicubic);
  scene.canvas.offset = {3, -2};
  scene.canvas.background = {0.0f, 0.0f, 0.5f, 1.0f};
  scene.coordinates.method = CoordinateMethod::green;
  scene.coordinates.mapping = Mapping::inverse;
  scene.coordinates.mesh = {9.0, 2e-3, 0.05};
  scene.coordinates.green.open_edges = {1};
  scene.sampling.feather = 2.5;
  scene.output.path = "/out/f.####.exr";
  scene.output.motion_blur = {0.25, 3};
  scene.output.passes = {Pass::rgba, Pass::st};
  scene.output.depth = OutputDepth::float32;
  scene.output.compression = Compression{Compression::Format::exr, ExrCompression::dwaa, 60};
  scene.timeline.fps = {24000, 1001};
  const RenderSettings s = resolve_render_settings(scene, {64, 48}, scene.output.path);
  const RenderSettings defaults;
  EXPECT_EQ(s.source.width, 64);
  EXPECT_EQ(s.source.height, 48);
  EXPECT_EQ(s.canvas_width, 64);
  EXPECT_EQ(s.canvas_height, 48);
  EXPECT_EQ(s.canvas_offset, scene.canvas.offset);
  EXPECT_EQ(s.background, scene.canvas.background);
  EXPECT_EQ(s.rest_cage, kCage);
  EXPECT_EQ(s.method, CoordinateMethod::green);
  EXPECT_EQ(s.mapping, Mapping::inverse);
  EXPECT_EQ(s.exterior, Exterior::clear);
  EXPECT_EQ(s.mesh.spacing, 9.0);
  EXPECT_EQ(s.mesh.tolerance, 2e-3);
  EXPECT_EQ(s.mesh.map_tolerance, 0.05);
  EXPECT_EQ(s.green_open_edges, std::vector<int>{1});
  EXPECT_TRUE(s.green_partial());
  EXPECT_EQ(s.filter, Filter::bicubic);
  EXPECT_EQ(s.feather, 2.5);
  EXPECT_EQ(s.motion_blur.shutter, 0.25);
  EXPECT_EQ(s.motion_blur.samples, 3);
  EXPECT_EQ(s.passes, (std::vector<Pass>{Pass::rgba, Pass::st}));
  EXPECT_TRUE(has_data_passes(s.passes));
  EXPECT_FALSE(has_data_passes({Pass::rgba}));
  EXPECT_EQ(s.output_pattern, "/out/f.####.exr");
  EXPECT_EQ(s.depth, OutputDepth::float32);
  EXPECT_EQ(s.compression, scene.output.compression);
  EXPECT_EQ(s.fps.numerator, 24000);
  EXPECT_EQ(s.fps.denominator, 1001);
  // None of these is the default, so a field left unset would have been seen above.
  EXPECT_NE(s.exterior, defaults.exterior);
  EXPECT_NE(s.filter, defaults.filter);
  EXPECT_NE(s.depth, defaults.depth);
  EXPECT_NE(s.compression, defaults.compression);

  // The coordinate family and the write settings are the same fields.
  const CoordinateSpec spec = s.coordinate_spec();
  EXPECT_EQ(spec.method, s.method);
  EXPECT_EQ(spec.cage, kCage);
  EXPECT_EQ(spec.green_open_edges, s.green_open_edges);
  EXPECT_EQ(spec.mesh.spacing, 9.0);
  EXPECT_EQ(spec.mesh.map_tolerance, 0.05);
  const CoordinateSpec from_scene = coordinate_spec_for(scene);
  EXPECT_EQ(from_scene.cage, spec.cage);
  EXPECT_EQ(from_scene.mesh.tolerance, 2e-3);
  const FrameWriteSettings write = s.write_settings();
  EXPECT_EQ(write.depth, OutputDepth::float32);
  EXPECT_EQ(write.compression, scene.output.compression);
  EXPECT_EQ(write.fps.denominator, 1001);

  scene.canvas.size = std::array<int, 2>{80, 60};
  const RenderSettings sized = resolve_render_settings(scene, {64, 48}, scene.output.path);
  EXPECT_EQ(sized.canvas_width, 80);
  EXPECT_EQ(sized.canvas_height, 60);
  EXPECT_EQ(sized.source.width, 64);
}

// Depth and compression are the scene's when they are for the pattern's format, else that
// format's defaults (a scene rendered to another format than its own output.path).
TEST(RenderSettings, DepthAndCompressionAreResolvedForThePattern) {
  Scene scene = testing::make_scene(kCage);
  scene.output.path = "/out/f.####.png";
  scene.output.depth = OutputDepth::uint16;
  scene.output.compression = Compression{Compression::Format::png, ExrCompression::zips, 9};
  const RenderSettings own = resolve_render_settings(scene, {64, 48}, scene.output.path);
  EXPECT_EQ(own.depth, OutputDepth::uint16);
  EXPECT_EQ(own.compression, scene.output.compression);
  const RenderSettings exr = resolve_render_settings(scene, {64, 48}, "/out/f.####.exr");
  EXPECT_EQ(exr.output_pattern, "/out/f.####.exr");
  EXPECT_EQ(exr.depth, OutputDepth::half);
  EXPECT_EQ(exr.compression, default_compression(".exr"));
  const FrameWriteSettings tif = frame_write_settings(scene, "/out/f.####.tif");
  EXPECT_EQ(tif.depth, OutputDepth::uint16);
  EXPECT_FALSE(tif.compression);
  // Without a pattern the depth stays and nothing names a compression.
  const FrameWriteSettings none = frame_write_settings(scene, "");
  EXPECT_EQ(none.depth, OutputDepth::uint16);
  EXPECT_FALSE(none.compression);
}

// The prepared data carry their settings, and the timeline the resolved key poses.
TEST(RenderSettings, PreparedSceneCarriesItsSettingsAndTimeline) {
  Scene scene = testing::make_scene(kCage, Exterior::clear, Filter::ewa);
  Key first, last;
  last.frame = 5;
  last.pose.base = PoseSpec::Base::vertices;
  last.pose.vertices = {{12, 6}, {56, 12}, {48, 42}, {10, 36}};
  scene.timeline.keys = {first, last};
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(64, 48));
  EXPECT_EQ(prepared.settings.rest_cage, kCage);
  EXPECT_EQ(prepared.settings.canvas_width, 64);
  EXPECT_GT(prepared.pyramid.level_count(), 1);  // ewa: built once, up front
  ASSERT_EQ(prepared.timeline.key_poses().size(), 2u);
  EXPECT_EQ(prepared.timeline.key_poses()[1], last.pose.vertices);
  EXPECT_EQ(prepared.timeline.pose_at(5.0), last.pose.vertices);
}

// Each exterior setting gets its own silhouette: deform draws the whole mesh (its boundary is
// the domain rectangle's), clear only the cage interior.
TEST(RenderSettings, BoundaryIsBuiltForThePreparedExterior) {
  const Scene clear = testing::make_scene(kCage, Exterior::clear, Filter::nearest);
  const Scene deform = testing::make_scene(kCage, Exterior::deform, Filter::nearest);
  const PreparedScene pc = prepare_scene(clear, testing::pattern_image(64, 48));
  const PreparedScene pd = prepare_scene(deform, testing::pattern_image(64, 48));
  EXPECT_FALSE(pc.boundary_edges.empty());
  EXPECT_FALSE(pd.boundary_edges.empty());
  EXPECT_NE(pc.boundary_edges.size(), pd.boundary_edges.size());
  // Outside the cage: transparent with clear, the source with deform.
  EXPECT_EQ(render_pose(pc, kCage).at(2, 2)[3], 0.0f);
  EXPECT_GT(render_pose(pd, kCage).at(2, 2)[3], 0.0f);
}

}  // namespace
}  // namespace morphox

// What a render decides before it reads pixels: the source's size and the image's problems
// (preflight_scene), and the plan for that size (plan_render) that prepare_scene builds from.

#include "renderer/render/preflight.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "renderer/image/image_io.h"
#include "renderer/render/prepare.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

std::string be32(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

// The first bytes of a PNG claiming width × height: all a header reader looks at.
void write_png_header(const std::string& path, std::uint32_t width, std::uint32_t height) {
  std::ofstream(path, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << be32(13) << "IHDR"
                                        << be32(width) << be32(height) << std::string(5, '\0');
}

// The arrow cage over a 64 × 48 PNG in `dir`, moving to a second key pose by frame 5.
Scene scene_in(const TempDir& dir) {
  Scene scene = testing::make_scene(testing::arrow_cage(), Exterior::clear);
  scene.file = "s.yaml";
  scene.image = dir.file("plate.png");
  scene.image_location = {2, 8};
  Key last;
  last.frame = 5;
  last.pose.base = PoseSpec::Base::vertices;
  last.pose.vertices = scene.cage;
  for (Vec2& v : last.pose.vertices) v += Vec2{2.0, 1.0 + 0.05 * v.x};
  scene.timeline.keys = {Key{}, last};
  return scene;
}

void write_plate(const Scene& scene) {
  ASSERT_TRUE(write_frame(scene.image, testing::pattern_image(64, 48), FrameWriteSettings{}));
}

TEST(Preflight, SizesTheSourceFromItsHeaderAndPlansTheRender) {
  TempDir dir;
  const Scene scene = scene_in(dir);
  write_plate(scene);
  for (const SourceSize size_from : {SourceSize::header, SourceSize::any}) {
    const Preflight preflight = preflight_scene(scene, size_from, 0);
    EXPECT_FALSE(preflight.problem);
    ASSERT_TRUE(preflight.source);
    EXPECT_EQ(preflight.source->width, 64);
    EXPECT_EQ(preflight.source->height, 48);
    ASSERT_TRUE(preflight.plan);
    const RenderPlan& plan = *preflight.plan;
    EXPECT_EQ(plan.settings.source.width, 64);
    EXPECT_EQ(plan.settings.canvas_height, 48);
    EXPECT_EQ(plan.timeline.key_poses().size(), 2u);
    EXPECT_FALSE(plan.mesh.poses.empty());  // refined for the moving key
    EXPECT_EQ(plan.memory_limit, default_memory_limit());
    EXPECT_FALSE(plan.memory_problem);
  }
}

TEST(Preflight, AnUnreadableImageIsAProblemOnlyWhenItsSizeIsAsked) {
  TempDir dir;
  const Scene scene = scene_in(dir);  // no plate written
  // Left to the read of the pixels, which says why.
  const Preflight header = preflight_scene(scene, SourceSize::header, 0);
  EXPECT_FALSE(header.problem);
  EXPECT_FALSE(header.source);
  EXPECT_FALSE(header.plan);
  const Preflight any = preflight_scene(scene, SourceSize::any, 0);
  ASSERT_TRUE(any.problem);
  EXPECT_EQ(any.problem->file, "s.yaml");
  EXPECT_EQ(any.problem->location.line, 2);
  EXPECT_EQ(any.problem->field, "image");
  EXPECT_EQ(any.problem->message.rfind("cannot read image '" + scene.image + "': ", 0), 0u)
      << any.problem->message;
  EXPECT_FALSE(any.plan);
}

TEST(Preflight, AnImageBeyondTheLimitsIsRefusedAsSuch) {
  TempDir dir;
  const Scene scene = scene_in(dir);
  write_png_header(scene.image, 2000000, 10);
  for (const SourceSize size_from : {SourceSize::header, SourceSize::any}) {
    const Preflight preflight = preflight_scene(scene, size_from, 0);
    ASSERT_TRUE(preflight.problem);
    EXPECT_NE(preflight.problem->message.find("cannot read image"), std::string::npos);
    EXPECT_NE(preflight.problem->message.find("1000000"), std::string::npos)
        << preflight.problem->message;
    EXPECT_FALSE(preflight.plan);
  }
  // prepare_scene refuses it the same way, before reading a pixel.
  try {
    prepare_scene(scene);
    FAIL() << "an oversized image was prepared";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.diagnostics().front().message,
              preflight_scene(scene, SourceSize::header, 0).problem->message);
  }
}

TEST(Preflight, AnUnknownColourSpaceIsAProblemAtItsField) {
  TempDir dir;
  Scene scene = scene_in(dir);
  write_plate(scene);
  scene.image_colorspace = "Lineer";
  scene.locations["image_colorspace"] = {3, 19};
  const Preflight preflight = preflight_scene(scene, SourceSize::header, 0);
  ASSERT_TRUE(preflight.problem);
  EXPECT_EQ(preflight.problem->field, "image_colorspace");
  EXPECT_EQ(preflight.problem->location.line, 3);
  EXPECT_EQ(preflight.problem->message.rfind("image_colorspace: unknown colour space 'Lineer'", 0),
            0u)
      << preflight.problem->message;
}

// A plan over the limit carries the refusal prepare_scene throws, on the responsible field.
TEST(RenderPlan, OverTheLimitCarriesPreparesRefusal) {
  TempDir dir;
  const Scene scene = scene_in(dir);
  write_plate(scene);
  const RenderPlan plan = plan_render(scene, {64, 48}, 1000);
  EXPECT_EQ(plan.memory_limit, 1000u);
  ASSERT_TRUE(plan.memory_problem);
  EXPECT_NE(plan.memory_problem->message.find("more than the memory limit"), std::string::npos);
  try {
    prepare_scene(scene, nullptr, nullptr, 1000);
    FAIL() << "a scene over the limit was prepared";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.diagnostics().front().message, plan.memory_problem->message);
  }
  EXPECT_FALSE(plan_render(scene, {64, 48}, 0).memory_problem);
}

// prepare_scene builds exactly what the plan says: its settings, estimate, mesh options and
// table options (the cache key is the plan's).
TEST(RenderPlan, IsWhatPrepareBuilds) {
  TempDir dir;
  const Scene scene = scene_in(dir);
  const Image source = testing::pattern_image(64, 48);
  const RenderPlan plan = plan_render(scene, {64, 48}, 0);
  const PreparedScene prepared = prepare_scene(scene, source);
  EXPECT_EQ(prepared.settings.rest_cage, plan.settings.rest_cage);
  EXPECT_EQ(prepared.settings.source.width, plan.settings.source.width);
  EXPECT_EQ(prepared.estimate.total(), plan.estimate.total());
  EXPECT_EQ(prepared.estimate.mesh_vertices, plan.estimate.mesh_vertices);
  EXPECT_EQ(prepared.memory_limit, plan.memory_limit);
  EXPECT_EQ(prepared.table.basis.has_value(), plan.coordinates.basis.has_value());
  MeshOptions options = plan.mesh;
  add_pose_maps(options, plan.settings.rest_cage);
  EXPECT_EQ(build_rest_mesh(plan.settings.rest_cage, options).triangles, prepared.mesh.triangles);
  EXPECT_EQ(cache_file_name_for(scene, 64, 48), coordinate_cache_file_name(plan.cache_key()));
  // Inverse mapping builds no rest mesh: its plan has no poses to refine for.
  Scene inverse = scene;
  inverse.coordinates.mapping = Mapping::inverse;
  EXPECT_TRUE(plan_render(inverse, {64, 48}, 0).mesh.poses.empty());
}

// A layered scene is not one image: the single-image pipeline refuses it at `layers`, before
// anything is read (prepare_layered_shot prepares it). A fitted canvas is prepared with the
// source's size and fitted afterwards (canvas_fit.h).
TEST(Preflight, LayersAreRefusedAtTheirFieldAndFitIsPlanned) {
  TempDir dir;
  write_png_header(dir.file("plate.png"), 64, 48);
  Scene fit = scene_in(dir);
  fit.canvas.fit = true;
  EXPECT_FALSE(not_yet_renderable(fit));
  const Preflight preflight = preflight_scene(fit, SourceSize::header, 0);
  EXPECT_FALSE(preflight.problem);
  ASSERT_TRUE(preflight.plan);
  EXPECT_EQ(preflight.plan->settings.canvas_width, 64);

  Scene layered = scene_in(dir);
  layered.layers.resize(1);
  layered.locations["layers"] = {4, 3};
  try {
    prepare_scene(layered, Image(4, 4));
    FAIL() << "a layered scene was prepared";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.diagnostics()[0].field, "layers");
    EXPECT_EQ(e.diagnostics()[0].location.line, 4);
    EXPECT_EQ(e.diagnostics()[0].location.column, 3);
    EXPECT_NE(e.diagnostics()[0].message.find("prepared as a shot"), std::string::npos);
  }
  EXPECT_THROW(prepare_scene(layered), SceneError);
  EXPECT_FALSE(not_yet_renderable(scene_in(dir)));
}

}  // namespace
}  // namespace morphox

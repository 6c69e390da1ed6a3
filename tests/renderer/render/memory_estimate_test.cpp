// The memory estimate and budget of prepare_scene: the estimate is within a stated factor of
// what the built mesh and table take, and a scene over the budget is refused before its mesh
// is built, pointing at the field responsible.

#include "renderer/render/memory_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "renderer/render/prepare.h"
#include "scene/scene_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

// A zig-zag ring of n vertices on a w × h image, morphing to a circle by frame 4.
std::string ring_scene(int w, int h, int n, const std::string& extra = "") {
  std::ostringstream s;
  s << "morphox: 1\nimage: none.png\n" << extra << "cage: [";
  const double r = 0.4 * std::min(w, h);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double radius = r * (i % 2 == 0 ? 1.05 : 0.95);
    s << (i ? ", " : "") << "[" << w / 2.0 + radius * std::cos(a) << ", "
      << h / 2.0 + radius * std::sin(a) << "]";
  }
  s << "]\ncoordinates: {method: mean-value, exterior: clear}\n"
    << "sampling: {filter: bilinear}\n"
    << "timeline:\n  keys:\n    - {frame: 1, pose: rest}\n"
    << "    - frame: 4\n      pose: {from: rest, circle: {center: [" << w / 2.0 << ", " << h / 2.0
    << "], radius: " << r << "}}\n"
    << "output: {path: out.####.png}\n";
  return s.str();
}

Scene load(const std::string& text) {
  SceneLoadResult loaded = load_scene_string(text, "scale.yaml", ".");
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : format_diagnostic(loaded.errors.front()));
  return loaded.scene;
}

std::string refusal(const Scene& scene, int w, int h, std::uint64_t limit) {
  try {
    prepare_scene(scene, testing::pattern_image(w, h), nullptr, nullptr, limit);
  } catch (const SceneError& e) {
    return format_diagnostic(e.diagnostics().front());
  }
  return "";
}

// The stated factor (docs/math.md §6.4): the estimate is within kFactor of the
// vertices and table bytes of the mesh actually built.
constexpr double kFactor = 5.0;

TEST(MemoryEstimate, WithinAStatedFactorOfTheBuiltMeshAndTable) {
  for (int n : {24, 96}) {
    const Scene scene = load(ring_scene(320, 240, n));
    const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(320, 240));
    const double built = double(prepared.mesh.vertices.size());
    const double estimated = double(prepared.estimate.mesh_vertices);
    EXPECT_GT(estimated, built / kFactor) << n;
    EXPECT_LT(estimated, built * kFactor) << n;
    EXPECT_GT(double(prepared.estimate.table), double(prepared.table.bytes()) / kFactor) << n;
    EXPECT_LT(double(prepared.estimate.table), double(prepared.table.bytes()) * kFactor) << n;
  }
}

TEST(MemoryBudget, AHugeCanvasIsRefusedOnCanvasSize) {
  const Scene scene = load(ring_scene(64, 48, 8, "canvas: {size: [200000, 100000]}\n"));
  const std::string error = refusal(scene, 64, 48, 8000000000ull);
  EXPECT_EQ(error.rfind("scale.yaml:3:16: error: canvas.size: the render would need about", 0), 0u)
      << error;
  EXPECT_NE(error.find("for the frames in flight"), std::string::npos) << error;
  EXPECT_NE(error.find("more than the memory limit of 8.00 GB"), std::string::npos) << error;
}

TEST(MemoryBudget, AnAbsurdSpacingIsRefusedOnTheSpacing) {
  const std::string text = ring_scene(64, 48, 8) + "";
  std::string scene_text = text;
  scene_text.replace(scene_text.find("exterior: clear}"), 16,
                     "exterior: deform, mesh: {spacing: 0.001}}");
  const std::string error = refusal(load(scene_text), 64, 48, 8000000000ull);
  EXPECT_NE(error.find("error: coordinates.mesh.spacing: the render would need about"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("for a mesh of about"), std::string::npos) << error;
}

TEST(MemoryBudget, AHugeCageIsRefusedOnTheCage) {
  const std::string error = refusal(load(ring_scene(800, 800, 6000)), 800, 800, 150000000ull);
  EXPECT_EQ(error.rfind("scale.yaml:3:7: error: cage: the render would need about", 0), 0u)
      << error;
  EXPECT_NE(error.find("for a cage of 6000 vertices"), std::string::npos) << error;
}

// A mesh that outgrows its share of the budget while refining (the estimate fit) is refused
// on the field responsible, with the vertices it had when it stopped.
TEST(MemoryBudget, AMeshOutgrowingTheBudgetWhileRefiningIsRefused) {
  const Scene scene = load(ring_scene(96, 80, 64));
  const PreparedScene unlimited = prepare_scene(scene, testing::pattern_image(96, 80));
  // The estimate is below what this mesh needs, so a limit of exactly the estimate lets the
  // build start and stops it.
  ASSERT_GT(unlimited.mesh.vertices.size(), unlimited.estimate.mesh_vertices);
  const std::string error = refusal(scene, 96, 80, unlimited.estimate.total());
  EXPECT_EQ(error.rfind("scale.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("the render would need about"), std::string::npos) << error;
  EXPECT_NE(error.find("for a mesh of about"), std::string::npos) << error;
  EXPECT_NE(error.find("more than the memory limit of"), std::string::npos) << error;
}

TEST(MemoryBudget, DefaultIsAFractionOfPhysicalMemory) {
  EXPECT_GT(default_memory_limit(), 100000000ull);
  EXPECT_EQ(format_bytes(2500000000ull), "2.50 GB");
  EXPECT_EQ(format_bytes(1200000), "2 MB");
}

}  // namespace
}  // namespace morphox

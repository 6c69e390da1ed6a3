// End-to-end: `morphox coords --method green` (φ then ψ per point) and `--jacobian`.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "renderer/coordinates/green.h"
#include "renderer/deform/green_map.h"
#include "scene/scene_io.h"
#include "scene/timeline.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

using testing::CommandResult;
using testing::TempDir;

CommandResult run(const std::string& args, const TempDir& dir, const std::string& stdin_text) {
  return testing::run_cli(args, dir, stdin_text);
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

const std::string kPartial =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/03_green_partial/scene.yaml";

TEST(CliGreen, CoordsPrintsPhiThenPsiPerPoint) {
  TempDir dir;
  std::ofstream(dir.file("cage.txt")) << "0 0\n1 0\n1 1\n0 1\n";
  const CommandResult r =
      run("coords --method green --cage " + dir.file("cage.txt"), dir, "0.25 0.25\n0.5 0.5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> v = numbers(r.out);
  ASSERT_EQ(v.size(), 16u);
  // docs/math.md §6.3 reference values at (¼, ¼).
  const double phi[4] = {0.421650213396978, 0.210041913056813, 0.158265960489395,
                         0.210041913056813};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(v[i], phi[i], 1e-12);
  // Reproduction Σφ_i v_i + Σψ_j n_j = η for both points.
  const std::vector<Vec2> cage = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<Vec2> normals(4);
  green_edge_normals(cage, normals);
  const Vec2 points[2] = {{0.25, 0.25}, {0.5, 0.5}};
  for (int p = 0; p < 2; ++p) {
    Vec2 sum;
    for (int i = 0; i < 4; ++i) sum += v[8 * p + i] * cage[i] + v[8 * p + 4 + i] * normals[i];
    EXPECT_LT(length(sum - points[p]), 1e-12) << p;
  }
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2);
}

TEST(CliGreen, CoordsUsesTheScenesOpenEdges) {
  // Beyond the open edge the printed coordinates are the continuation: Σφ = 1, not 0.
  TempDir dir;
  const CommandResult r = run("coords --method green --scene " + kPartial, dir, "200 120\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> v = numbers(r.out);
  ASSERT_EQ(v.size(), 12u);
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) sum += v[i];
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(CliGreen, JacobianIsTheExactOneAtAFrameAndTheIdentityAtRest) {
  TempDir dir;
  const CommandResult rest =
      run("coords --method green --scene " + kPartial + " --jacobian", dir, "100 120\n200 120\n");
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  const std::vector<double> identity = numbers(rest.out);
  ASSERT_EQ(identity.size(), 8u);
  const double expected_identity[4] = {1, 0, 0, 1};
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(identity[k], expected_identity[k % 4], 1e-12) << k;

  const CommandResult posed =
      run("coords --method green --scene " + kPartial + " --jacobian --frame 24", dir, "200 120\n");
  ASSERT_EQ(posed.exit_code, 0) << posed.err;
  const std::vector<double> j = numbers(posed.out);
  ASSERT_EQ(j.size(), 4u);
  SceneLoadResult scene = load_scene_file(kPartial);
  ASSERT_TRUE(scene.ok());
  const Pose pose = TimelineEvaluator(scene.scene).pose_at(24);
  const Jacobian2 exact = green_jacobian(scene.scene.cage, pose, 2, {200, 120});
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(j[k], exact[k]);
  EXPECT_GT(std::abs(j[1]), 0.1);  // the arm is turned: not the identity
}

TEST(CliGreen, JacobianNeedsGreenAndFrameNeedsAScene) {
  TempDir dir;
  std::ofstream(dir.file("cage.txt")) << "0 0\n1 0\n1 1\n0 1\n";
  EXPECT_EQ(
      run("coords --method mean-value --jacobian --cage " + dir.file("cage.txt"), dir, "0.5 0.5\n")
          .exit_code,
      2);
  EXPECT_EQ(run("coords --method green --jacobian --frame 3 --cage " + dir.file("cage.txt"), dir,
                "0.5 0.5\n")
                .exit_code,
            2);
}

}  // namespace
}  // namespace morphox

// End-to-end: `morphox fields` (mean value, harmonic, green; single images and --sheet) and
// `morphox coords --method harmonic`.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "renderer/image/colour_map.h"
#include "renderer/image/image_io.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

using testing::CommandResult;
using testing::lines_of;
using testing::TempDir;

const std::string kExamples = std::string(MORPHOX_SOURCE_DIR) + "/examples";
const std::string kGreen = kExamples + "/03_green_partial/scene.yaml";

// A 256 × 256 source with a square cage; `method` and extra `coordinates:` lines vary.
std::string square_scene(const std::string& method, const std::string& extra = "") {
  return "morphox: 1\n"
         "image: " +
         kExamples +
         "/02_l_to_rectangle/l.png\n"
         "cage: [[40, 40], [216, 40], [216, 216], [40, 216]]\n"
         "coordinates:\n"
         "  method: " +
         method + "\n" + extra;
}

// square_scene written to dir/scene.yaml (replacing it); returns its path.
std::string write_square_scene(const TempDir& dir, const std::string& method,
                               const std::string& extra = "") {
  const std::string path = dir.file("scene.yaml");
  std::ofstream(path, std::ios::trunc) << square_scene(method, extra);
  return path;
}

std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  for (const std::string& line : lines_of(text)) {
    std::istringstream in(line);
    std::vector<double> row;
    for (double v; in >> v;) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

// The coordinates `coords` prints for `points` (source pixel space) of `scene`.
std::vector<std::vector<double>> coords_at(const std::string& method, const std::string& scene,
                                           const std::vector<Vec2>& points, const TempDir& dir) {
  std::ostringstream text;
  text.precision(17);
  for (const Vec2& p : points) text << p.x << " " << p.y << "\n";
  const CommandResult r =
      testing::run_cli("coords --method " + method + " --scene " + scene, dir, text.str());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return rows_of(r.out);
}

// Grid pixel (x, y) of a --scale s image samples source point ((x + ½) / s, (y + ½) / s).
Vec2 source_of(int x, int y, double scale) {
  return {(x + 0.5) / scale, (y + 0.5) / scale};
}

std::array<float, 4> pixel(const Image& image, int x, int y) {
  const float* p = image.at(x, y);
  return {p[0], p[1], p[2], p[3]};
}

// A written 8-bit sRGB pixel against the expected linear colour (quantisation ≤ 1/255 in
// sRGB, ≤ ~0.01 in linear light).
void expect_colour(const std::array<float, 4>& got, const std::array<float, 3>& want,
                   const std::string& what) {
  EXPECT_NEAR(got[3], 1.0f, 1e-6f) << what;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 0.012f) << what << " channel " << c;
}

// Pixels 8 px (grid) inside the square cage from each vertex, at --scale 0.5: clear of the
// vertex dot (5.5 px) and of the cage lines.
const std::array<std::array<int, 2>, 4> kNearVertex = {{{28, 28}, {99, 28}, {99, 99}, {28, 99}}};

// Checks a mean-value or harmonic field image set: field i matches viridis(c_i) and is the
// brightest of the fields near vertex i.
void expect_vertex_fields(const std::vector<Image>& fields, const std::vector<int>& tile_origin_x,
                          const std::vector<int>& tile_origin_y, const std::string& method,
                          const std::string& scene, const TempDir& dir) {
  std::vector<Vec2> points;
  for (const auto& p : kNearVertex) points.push_back(source_of(p[0], p[1], 0.5));
  const std::vector<std::vector<double>> c = coords_at(method, scene, points, dir);
  ASSERT_EQ(c.size(), 4u);
  for (std::size_t v = 0; v < 4; ++v) {
    ASSERT_EQ(c[v].size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      const int x = tile_origin_x[i] + kNearVertex[v][0], y = tile_origin_y[i] + kNearVertex[v][1];
      expect_colour(pixel(fields[i], x, y), viridis(c[v][i]),
                    method + " field " + std::to_string(i) + " near vertex " + std::to_string(v));
      if (i != v) {
        EXPECT_GT(c[v][v], c[v][i]);
        // Brighter: viridis is monotone in luminance, so compare green (its largest change).
        const int xv = tile_origin_x[v] + kNearVertex[v][0];
        const int yv = tile_origin_y[v] + kNearVertex[v][1];
        EXPECT_GT(fields[v].at(xv, yv)[1], fields[i].at(x, y)[1] + 0.1f) << v << " vs " << i;
      }
    }
    EXPECT_GT(c[v][v], 0.6) << v;
  }
}

TEST(CliFields, MeanValueWritesOneImagePerVertexBrightAtItsVertex) {
  TempDir dir;
  const std::string scene = write_square_scene(dir, "mean-value");
  const CommandResult r =
      testing::run_cli("fields " + scene + " --scale 0.5 -o " + dir.file("f/mv.##.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> expected_out;
  std::vector<Image> fields;
  for (int i = 0; i < 4; ++i) {
    const std::string path = dir.file("f/mv.0" + std::to_string(i) + ".png");
    expected_out.push_back(path);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    fields.push_back(read_source_image(path));
    EXPECT_EQ(fields.back().width(), 128);
    EXPECT_EQ(fields.back().height(), 128);
  }
  EXPECT_EQ(lines_of(r.out), expected_out);
  EXPECT_FALSE(std::filesystem::exists(dir.file("f/mv.04.png")));
  expect_vertex_fields(fields, {0, 0, 0, 0}, {0, 0, 0, 0}, "mean-value", scene, dir);
  // exterior: deform (the mean-value default) draws the field outside the cage too.
  EXPECT_EQ(fields[0].at(3, 3)[3], 1.0f);
}

TEST(CliFields, HarmonicSheetHasOneTilePerVertexAndIsClearOutsideTheCage) {
  TempDir dir;
  const std::string scene = write_square_scene(dir, "harmonic", "  mesh: {spacing: 8}\n");
  const CommandResult r =
      testing::run_cli("fields " + scene + " --scale 0.5 --sheet -o " + dir.file("sheet.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines_of(r.out), std::vector<std::string>{dir.file("sheet.png")});
  const Image sheet = read_source_image(dir.file("sheet.png"));
  // 2 × 2 tiles of 128 px with 2 px gaps.
  ASSERT_EQ(sheet.width(), 258);
  ASSERT_EQ(sheet.height(), 258);
  const std::vector<Image> tiles(4, sheet);
  expect_vertex_fields(tiles, {0, 130, 0, 130}, {0, 0, 130, 130}, "harmonic", scene, dir);
  for (int i = 0; i < 4; ++i) {
    const int x0 = (i % 2) * 130, y0 = (i / 2) * 130;
    EXPECT_EQ(sheet.at(x0 + 3, y0 + 3)[3], 0.0f) << i;    // outside the cage: transparent
    EXPECT_EQ(sheet.at(x0 + 64, y0 + 64)[3], 1.0f) << i;  // inside: opaque
  }
  EXPECT_EQ(sheet.at(128, 64)[3], 0.0f);  // the gap between tiles
}

// The ψ colour range `fields` reports on stderr for green.
double reported_psi_range(const std::string& err) {
  const std::string tag = "psi colour map: -";
  const std::size_t at = err.find(tag);
  EXPECT_NE(at, std::string::npos) << err;
  return at == std::string::npos ? 0.0 : std::stod(err.substr(at + tag.size()));
}

TEST(CliFields, GreenWritesPhiPerVertexThenPsiPerEdgeInADivergingMap) {
  TempDir dir;
  const CommandResult r =
      testing::run_cli("fields " + kGreen + " --scale 0.5 -o " + dir.file("g.##.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 6 vertices: φ_0…φ_5 at 00…05, ψ_0…ψ_5 at 06…11.
  ASSERT_EQ(lines_of(r.out).size(), 12u) << r.out;
  std::vector<Image> fields;
  for (int k = 0; k < 12; ++k) {
    const std::string path =
        dir.file("g." + std::string(k < 10 ? "0" : "") + std::to_string(k) + ".png");
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    fields.push_back(read_source_image(path));
    EXPECT_EQ(fields.back().width(), 128);
    EXPECT_EQ(fields.back().height(), 128);
  }
  const double range = reported_psi_range(r.err);
  ASSERT_GT(range, 1.0);
  // Inside the cage, and beyond the open edge 2 (x > 160, 100 ≤ y ≤ 140), away from lines.
  const std::vector<std::array<int, 2>> probes = {{55, 65}, {40, 30}, {70, 100}, {100, 60}};
  std::vector<Vec2> points;
  for (const auto& p : probes) points.push_back(source_of(p[0], p[1], 0.5));
  const std::vector<std::vector<double>> c = coords_at("green", kGreen, points, dir);
  ASSERT_EQ(c.size(), probes.size());
  double largest_psi = 0.0;
  for (std::size_t p = 0; p < probes.size(); ++p) {
    ASSERT_EQ(c[p].size(), 12u);
    for (int k = 0; k < 12; ++k) {
      const std::array<float, 3> want = k < 6 ? viridis(c[p][k]) : blue_white_red(c[p][k] / range);
      expect_colour(pixel(fields[k], probes[p][0], probes[p][1]), want,
                    "field " + std::to_string(k) + " probe " + std::to_string(p));
      if (k >= 6) largest_psi = std::max(largest_psi, std::abs(c[p][k]));
    }
  }
  EXPECT_LE(largest_psi, range * (1 + 1e-5));
  // Beyond the open edge the map is drawn; outside elsewhere it is transparent, as in renders.
  EXPECT_EQ(fields[0].at(100, 60)[3], 1.0f);
  EXPECT_EQ(fields[0].at(10, 65)[3], 0.0f);
  EXPECT_EQ(fields[8].at(100, 20)[3], 0.0f);
}

TEST(CliFields, GreenPsiRangeAndSheetLayout) {
  TempDir dir;
  const CommandResult r = testing::run_cli(
      "fields " + kGreen + " --scale 0.5 --psi-range 50 --sheet -o " + dir.file("s.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_DOUBLE_EQ(reported_psi_range(r.err), 50.0);
  const Image sheet = read_source_image(dir.file("s.png"));
  // ⌈√6⌉ = 3 columns; φ in rows 0–1, ψ in rows 2–3: 3 × 128 + 2 × 2 by 4 × 128 + 3 × 2.
  ASSERT_EQ(sheet.width(), 388);
  ASSERT_EQ(sheet.height(), 518);
  const Vec2 probe = source_of(55, 65, 0.5);
  const std::vector<std::vector<double>> c = coords_at("green", kGreen, {probe}, dir);
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(c[0].size(), 12u);
  for (int k = 0; k < 12; ++k) {
    const int i = k % 6, row = (k / 6) * 2 + i / 3;
    const std::array<float, 3> want = k < 6 ? viridis(c[0][k]) : blue_white_red(c[0][k] / 50.0);
    expect_colour(pixel(sheet, (i % 3) * 130 + 55, row * 130 + 65), want,
                  "tile " + std::to_string(k));
  }
}

TEST(CliFields, BadInputExitsWith2) {
  TempDir dir;
  const std::string scene = write_square_scene(dir, "mean-value", "  colour: red\n");
  const CommandResult broken =
      testing::run_cli("fields " + scene + " -o " + dir.file("f.#.png"), dir);
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("scene.yaml:6:3: error:"), std::string::npos) << broken.err;

  write_square_scene(dir, "mean-value");
  const CommandResult no_placeholder =
      testing::run_cli("fields " + scene + " -o " + dir.file("f.png"), dir);
  EXPECT_EQ(no_placeholder.exit_code, 2);
  EXPECT_NE(no_placeholder.err.find("placeholder"), std::string::npos) << no_placeholder.err;
  const CommandResult extension =
      testing::run_cli("fields " + scene + " --sheet -o " + dir.file("f.gif"), dir);
  EXPECT_EQ(extension.exit_code, 2);
  EXPECT_NE(extension.err.find("unsupported image extension"), std::string::npos) << extension.err;
  EXPECT_EQ(
      testing::run_cli("fields " + scene + " --sheet --psi-range -1 -o " + dir.file("f.png"), dir)
          .exit_code,
      2);
  // Nothing was written by any of them.
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "scene.yaml" || name == "stdout.txt" || name == "stderr.txt") << name;
  }
}

// --- coords --method harmonic -------------------------------------------------------------

TEST(CliHarmonicCoords, PartitionOfUnityReproductionAndZerosOutside) {
  TempDir dir;
  // An L-shaped cage (concave, so harmonic ≠ any closed form).
  std::ofstream(dir.file("cage.txt")) << "# L\n0 0\n60 0\n60 30\n30 30\n30 60\n0 60\n";
  const std::vector<Vec2> cage = {{0, 0}, {60, 0}, {60, 30}, {30, 30}, {30, 60}, {0, 60}};
  const std::vector<Vec2> inside = {{10, 10}, {45, 15}, {15, 45}, {29, 29}, {5, 55}};
  std::ostringstream points;
  for (const Vec2& p : inside) points << p.x << " " << p.y << "\n";
  points << "45 45\n-5 10\n";  // outside: in the L's notch, and left of the cage
  std::ofstream(dir.file("points.txt")) << points.str();
  const CommandResult r =
      testing::run_cli("coords --method harmonic --spacing 3 --cage " + dir.file("cage.txt") +
                           " --points " + dir.file("points.txt"),
                       dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::vector<double>> rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), inside.size() + 2);
  for (std::size_t p = 0; p < inside.size(); ++p) {
    ASSERT_EQ(rows[p].size(), 6u);
    double sum = 0.0;
    Vec2 reproduced;
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_GE(rows[p][i], -1e-12) << p;  // maximum principle
      EXPECT_LE(rows[p][i], 1.0 + 1e-12) << p;
      sum += rows[p][i];
      reproduced += rows[p][i] * cage[i];
    }
    // Barycentric interpolation of nodal values that reproduce linear functions exactly.
    EXPECT_NEAR(sum, 1.0, 1e-10) << p;
    EXPECT_LT(length(reproduced - inside[p]), 1e-9) << p;
  }
  for (std::size_t p = inside.size(); p < rows.size(); ++p) {
    ASSERT_EQ(rows[p].size(), 6u);
    for (double v : rows[p]) EXPECT_EQ(v, 0.0) << "outside point " << p;
  }
  // Near vertex 0 its coordinate dominates; a different spacing changes the values.
  EXPECT_GT(rows[0][0], 0.5);
  const CommandResult coarse =
      testing::run_cli("coords --method harmonic --spacing 12 --cage " + dir.file("cage.txt") +
                           " --points " + dir.file("points.txt"),
                       dir);
  ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
  EXPECT_NE(coarse.out, r.out);
}

TEST(CliHarmonicCoords, UsesTheScenesMeshAndReportsBadInput) {
  TempDir dir;
  const std::string scene = kExamples + "/05_harmonic_l/scene.yaml";
  const CommandResult r =
      testing::run_cli("coords --method harmonic --scene " + scene, dir, "100 100\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::vector<double>> rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows[0].size(), 6u);
  double sum = 0.0;
  for (double v : rows[0]) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-10);

  std::ofstream(dir.file("cage.txt")) << "0 0\n10 0\n10 10\n0 10\n";
  const std::string args = "coords --method harmonic --cage " + dir.file("cage.txt");
  const CommandResult bad_point = testing::run_cli(args, dir, "1 2\n3 y\n");
  EXPECT_EQ(bad_point.exit_code, 2);
  EXPECT_NE(bad_point.err.find("<stdin>:2:"), std::string::npos) << bad_point.err;
  std::ofstream(dir.file("bowtie.txt")) << "0 0\n10 10\n10 0\n0 10\n";
  const CommandResult bowtie =
      testing::run_cli("coords --method harmonic --cage " + dir.file("bowtie.txt"), dir, "1 2\n");
  EXPECT_EQ(bowtie.exit_code, 2);
  EXPECT_NE(bowtie.err.find("simple polygon"), std::string::npos) << bowtie.err;
  EXPECT_EQ(testing::run_cli(args + " --spacing 0", dir, "1 2\n").exit_code, 2);
  EXPECT_EQ(testing::run_cli(args + " --points " + dir.file("missing.txt"), dir).exit_code, 2);
}

}  // namespace
}  // namespace morphox

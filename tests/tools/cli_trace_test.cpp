// End-to-end: `morphox cage`, `cage: {trace: …}` in check and poses, `morphox init`.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <regex>
#include <sstream>

#include "morphox/load.h"
#include "morphox/shot.h"
#include "renderer/image/image_io.h"
#include "renderer/overlay/overlay.h"
#include "renderer/trace/cell_grid.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/tools/cli_support.h"

namespace morphox::testing {
namespace {

void write_blob(const TempDir& dir, const std::string& name = "shape.png") {
  write_frame(dir.file(name), alpha_image(72, 64, blob(36, 32, 18)), {});
}

TEST(CliCage, WritesAPointListThatCoordsReads) {
  TempDir dir;
  write_blob(dir);
  const CommandResult r =
      run_cli("cage " + dir.file("shape.png") + " --vertices 12 -o " + dir.file("cage.txt"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("traced 12 vertices"), std::string::npos) << r.err;
  const std::vector<std::string> lines = lines_of(slurp(dir.file("cage.txt")));
  ASSERT_EQ(lines.size(), 13u);
  EXPECT_EQ(lines[0].substr(0, 17), "# cage traced fro");
  EXPECT_NE(lines[0].find("shortest edge"), std::string::npos);
  const CommandResult coords =
      run_cli("coords --method mean-value --cage " + dir.file("cage.txt"), dir, "36 32\n");
  ASSERT_EQ(coords.exit_code, 0) << coords.err;
  EXPECT_EQ(lines_of(coords.out).size(), 1u);
}

TEST(CliCage, YamlLineAndPreview) {
  TempDir dir;
  write_blob(dir);
  const CommandResult r = run_cli(
      "cage " + dir.file("shape.png") + " --yaml --margin 2 --preview " + dir.file("p.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 8), "cage: [[");
  EXPECT_EQ(lines_of(r.out).size(), 1u);
  const ImageSize size = read_image_size(dir.file("p.png"));
  EXPECT_EQ(size.width, 72 * 10);  // enlarged ×⌊768 / 72⌋ so the labels read
  EXPECT_EQ(size.height, 64 * 10);
}

// The points of a `morphox cage -o` file.
std::vector<Vec2> read_points(const std::string& path) {
  std::vector<Vec2> points;
  for (const std::string& line : lines_of(slurp(path))) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    Vec2 p;
    in >> p.x >> p.y;
    points.push_back(p);
  }
  return points;
}

// `--preview` numbers every vertex: against the same drawing without labels (the enlarged
// image over a checkerboard, the cage and its vertex dots), the pixels that differ are the
// label boxes beside the vertices, one region per vertex, and each box is mostly changed.
TEST(CliCage, PreviewLabelsEveryVertexBesideIt) {
  TempDir dir;
  write_blob(dir);
  const CommandResult r = run_cli("cage " + dir.file("shape.png") + " --vertices 12 -o " +
                                      dir.file("cage.txt") + " --preview " + dir.file("p.png"),
                                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Vec2> cage = read_points(dir.file("cage.txt"));
  ASSERT_EQ(cage.size(), 12u);
  for (std::size_t i = 0; i < cage.size(); ++i) {  // the minimum edge, end to end
    EXPECT_GE(length(cage[(i + 1) % cage.size()] - cage[i]), 1.0) << i;
  }
  EXPECT_NE(r.err.find("none can be under "), std::string::npos) << r.err;

  const double scale = 10;  // ⌊768 / 72⌋
  Image unlabelled = resized(read_source_image(dir.file("shape.png")), scale);
  put_over_checkerboard(unlabelled, 8);
  for (std::size_t i = 0; i < cage.size(); ++i) {
    draw_line(unlabelled, cage[i] * scale, cage[(i + 1) % cage.size()] * scale, 1.5,
              {0.9f, 0.75f, 0.05f, 1.0f});
  }
  for (const Vec2& v : cage) draw_dot(unlabelled, v * scale, 3.0, {0.8f, 0.05f, 0.05f, 1.0f});
  const Image preview = read_source_image(dir.file("p.png"));
  ASSERT_EQ(preview.width(), unlabelled.width());
  ASSERT_EQ(preview.height(), unlabelled.height());

  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < cage.size(); ++k) {
    const Vec2 p = cage[k] * scale;
    const std::array<int, 2> size = label_size(std::to_string(k), 2);
    const int x0 = int(p.x) + 4, y0 = int(p.y) + 4;  // where cage_command draws it, clipped
    boxes.push_back({std::max(0, x0), std::max(0, y0), std::min(preview.width(), x0 + size[0]),
                     std::min(preview.height(), y0 + size[1])});
    ASSERT_LT(boxes.back().x0, boxes.back().x1);
    ASSERT_LT(boxes.back().y0, boxes.back().y1);
  }
  auto differs = [&](int x, int y) {
    double d = 0.0;
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, double(std::abs(preview.at(x, y)[c] - unlabelled.at(x, y)[c])));
    }
    return d > 0.05;  // well above 8-bit rounding
  };
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const Box& b = boxes[k];
    int changed = 0;
    for (int y = b.y0; y < b.y1; ++y) {
      for (int x = b.x0; x < b.x1; ++x) changed += differs(x, y);
    }
    EXPECT_GT(changed, (b.x1 - b.x0) * (b.y1 - b.y0) / 2) << "label " << k;
  }
  // Nothing else changed, and the changes form one region per vertex.
  trace::CellGrid changed(preview.width(), preview.height());
  for (int y = 0; y < preview.height(); ++y) {
    for (int x = 0; x < preview.width(); ++x) {
      if (!differs(x, y)) continue;
      changed.set(x, y, true);
      const bool in_a_box = std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) {
        return x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
      });
      ASSERT_TRUE(in_a_box) << x << "," << y;
    }
  }
  int regions = 0;
  trace::label_components(changed, regions);
  EXPECT_EQ(regions, int(cage.size()));
}

TEST(CliCage, TransparentImageAndBadOptionsExitTwo) {
  TempDir dir;
  write_frame(dir.file("clear.png"), Image(16, 16), {});
  CommandResult r = run_cli("cage " + dir.file("clear.png"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fully transparent"), std::string::npos) << r.err;
  write_blob(dir);
  r = run_cli("cage " + dir.file("shape.png") + " --margin -3", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("margin:"), std::string::npos) << r.err;
  r = run_cli("cage " + dir.file("shape.png") + " --vertices 8 --tolerance 2", dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("cage " + dir.file("missing.png"), dir);
  EXPECT_EQ(r.exit_code, 2);
}

const char* kTracedScene =
    "morphox: 1\nimage: shape.png\ncage: {trace: {vertices: 10, margin: 3}}\n"
    "coordinates: {exterior: clear}\n"
    "timeline: {keys: [{frame: 1, pose: rest}, {frame: 4, pose: {rotate: {degrees: 20}}}]}\n"
    "output: {path: out/f.#.png}\n";

TEST(CliCage, CheckAndPosesPrintTheTracedCage) {
  TempDir dir;
  write_blob(dir);
  std::ofstream(dir.file("scene.yaml")) << kTracedScene;
  const CommandResult check = run_cli("check " + dir.file("scene.yaml"), dir);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("cage:        10 vertices, traced: [["), std::string::npos) << check.out;
  const CommandResult json = run_cli("check --json " + dir.file("scene.yaml"), dir);
  EXPECT_NE(json.out.find("\"vertices\": 10"), std::string::npos) << json.out;
  const CommandResult poses = run_cli("poses " + dir.file("scene.yaml"), dir);
  ASSERT_EQ(poses.exit_code, 0) << poses.err;
  const std::vector<std::string> lines = lines_of(poses.out);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].substr(0, 20), "# traced rest cage: ");
  // The scene's cage is the one `morphox cage` prints for the same options.
  const CommandResult cage =
      run_cli("cage " + dir.file("shape.png") + " --vertices 10 --margin 3 --yaml", dir);
  EXPECT_EQ("# traced rest cage: " + cage.out.substr(6), lines[0] + "\n");
}

// The names in `dir` starting with `prefix`.
std::vector<std::string> entries_in(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::string> names = files_in(dir);
  std::erase_if(names, [&](const std::string& n) { return n.rfind(prefix, 0) != 0; });
  return names;
}

TEST(CliCage, CommandsCacheTheTracedCageAndRenderItsCacheFolderHoldsIt) {
  TempDir dir;
  write_blob(dir);
  const std::string scene = dir.file("scene.yaml");
  std::ofstream(scene) << kTracedScene;
  // check, poses and preview use the user's cache ($XDG_CACHE_HOME/morphox).
  const std::string xdg = "XDG_CACHE_HOME=" + dir.file("xdg");
  const CommandResult cold = run_cli("check " + scene, dir, "", xdg);
  ASSERT_EQ(cold.exit_code, 0) << cold.err;
  const std::vector<std::string> entries = entries_in(dir.path() / "xdg/morphox", "trace-");
  ASSERT_EQ(entries.size(), 1u);
  // The next commands hit: the entry is not rewritten (same inode), its use time is refreshed.
  const std::filesystem::path entry = dir.path() / "xdg/morphox" / entries[0];
  const auto aged = std::filesystem::file_time_type::clock::now() - std::chrono::hours(1);
  std::filesystem::last_write_time(entry, aged);
  struct stat before {};
  ASSERT_EQ(::stat(entry.c_str(), &before), 0);
  EXPECT_EQ(run_cli("check " + scene, dir, "", xdg).out, cold.out);
  EXPECT_EQ(run_cli("poses " + scene, dir, "", xdg).exit_code, 0);
  struct stat after {};
  ASSERT_EQ(::stat(entry.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_GT(std::filesystem::last_write_time(entry), aged);
  EXPECT_EQ(files_in(dir.path() / "xdg/morphox"), entries);

  // render --cache DIR keeps the traced cage there, beside the coordinate cache's entry; the
  // frames are the same bytes as without any cache (no XDG_CACHE_HOME, no HOME).
  const std::string render = "render " + scene + " -q --frames 1,4 --cache " + dir.file("cache");
  const std::string other_xdg = "XDG_CACHE_HOME=" + dir.file("xdg2");
  ASSERT_EQ(run_cli(render + " -o " + dir.file("cold/f.#.png"), dir, "", other_xdg).exit_code, 0);
  ASSERT_EQ(run_cli(render + " -o " + dir.file("warm/f.#.png"), dir, "", other_xdg).exit_code, 0);
  EXPECT_EQ(entries_in(dir.path() / "cache", "trace-"), entries);
  EXPECT_EQ(entries_in(dir.path() / "cache", "coords-").size(), 1u);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "xdg2"));
  const CommandResult none =
      run_cli("render " + scene + " -q --frames 1,4 -o " + dir.file("none/f.#.png"), dir, "",
              "XDG_CACHE_HOME= HOME=");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  for (const char* frame : {"f.1.png", "f.4.png"}) {
    const std::string bytes = slurp(dir.file(std::string("none/") + frame));
    EXPECT_FALSE(bytes.empty());
    EXPECT_EQ(slurp(dir.file(std::string("cold/") + frame)), bytes) << frame;
    EXPECT_EQ(slurp(dir.file(std::string("warm/") + frame)), bytes) << frame;
  }
}

// The render summary's prepare split names the trace, which load_scene did before prepare
// began: "prepare P s = trace T s + image …", T counted in P.
TEST(CliCage, TheRenderSummaryShowsTheTraceTime) {
  TempDir dir;
  write_blob(dir);
  const std::string scene = dir.file("scene.yaml");
  std::ofstream(scene) << kTracedScene;
  const CommandResult r =
      run_cli("render " + scene + " --frames 1 --progress none -o " + dir.file("f.#.png"), dir, "",
              "XDG_CACHE_HOME= HOME=");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex split(
      "prepare ([0-9.]+) s = trace ([0-9.]+) s \\+ image ([0-9.]+) s \\+ mesh "
      "([0-9.]+) s \\+ coordinates ([0-9.]+) s \\+ other ([0-9.]+) s");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, split)) << r.err;
  double parts = 0.0;
  for (int i = 2; i <= 6; ++i) parts += std::stod(m[i].str());
  EXPECT_GT(std::stod(m[2].str()), 0.0) << r.err;
  EXPECT_NEAR(parts, std::stod(m[1].str()), 3e-3) << r.err;
}

TEST(CliCage, ATracedSceneOfATransparentImageIsASceneError) {
  TempDir dir;
  write_frame(dir.file("shape.png"), Image(16, 16), {});
  std::ofstream(dir.file("scene.yaml")) << kTracedScene;
  const CommandResult r = run_cli("check " + dir.file("scene.yaml"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scene.yaml:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": error: cage.trace: cannot trace"), std::string::npos) << r.err;
}

TEST(CliInit, WritesAStarterSceneThatRendersAsWritten) {
  TempDir dir;
  write_blob(dir, "art.png");
  std::filesystem::create_directories(dir.path() / "anim");
  const std::string scene = dir.file("anim/scene.yaml");
  CommandResult r = run_cli("init " + dir.file("art.png") + " -o " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(scene);
  EXPECT_NE(text.find("image: ../art.png"), std::string::npos) << text;
  EXPECT_NE(text.find("cage: {trace: {margin: 4, vertices: 16}}"), std::string::npos);
  EXPECT_NE(text.find("\n# "), std::string::npos);  // commented
  r = run_cli("init " + dir.file("art.png") + " -o " + scene, dir);
  EXPECT_EQ(r.exit_code, 2);  // refuses to replace it without --force

  r = run_cli("check " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("48 frame(s) 1..48 at 24 fps"), std::string::npos) << r.out;
  r = run_cli("render " + scene + " --frames 1,10,36 -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"0001", "0010", "0036"}) {
    EXPECT_TRUE(
        std::filesystem::exists(dir.path() / "anim/out" / ("art." + std::string(f) + ".png")));
  }
  // Frame 1 is the rest pose: the image itself, where the canvas places it.
  const Image rest = read_source_image(dir.file("anim/out/art.0001.png"));
  const Image source = read_source_image(dir.file("art.png"));
  // Where source pixel (0, 0) lands on the output (a fitted canvas has moved it).
  const Canvas canvas = prepare(load_scene(scene)).canvas();
  const int ox = int(canvas.offset.x), oy = int(canvas.offset.y);
  double worst = 0;
  for (int y = 0; y < rest.height(); ++y) {
    for (int x = 0; x < rest.width(); ++x) {
      const bool inside = x >= ox && y >= oy && x < ox + source.width() && y < oy + source.height();
      for (int c = 0; c < 4; ++c) {
        const float expected = inside ? source.at(x - ox, y - oy)[c] : 0.0f;
        worst = std::max(worst, double(std::abs(rest.at(x, y)[c] - expected)));
      }
    }
  }
  EXPECT_LE(worst, 1e-6);
}

// A shape that fills its image: the squash, the stretch and the turn leave the image, so init
// grows the canvas and no frame draws on its outermost pixels (nothing is cut off).
TEST(CliInit, TheStarterAnimationStaysOnItsCanvas) {
  TempDir dir;
  write_frame(dir.file("wide.png"), alpha_image(96, 48, blob(48, 24, 23)), {});
  const std::string scene = dir.file("scene.yaml");
  CommandResult r = run_cli("init " + dir.file("wide.png") + " -o " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(scene);
  EXPECT_NE(text.find("\ncanvas: {size: fit, margin: 2}\n"), std::string::npos) << text;
  r = run_cli("render " + scene + " -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Scene loaded = load_scene(scene);
  ASSERT_TRUE(loaded.canvas.fit);
  int frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "out")) {
    const Image frame = read_source_image(entry.path().string());
    ++frames;
    EXPECT_GT(frame.height(), 48) << entry.path();  // the stretch rises above the image
    float edge = 0;
    for (int x = 0; x < frame.width(); ++x) {
      edge = std::max({edge, frame.at(x, 0)[3], frame.at(x, frame.height() - 1)[3]});
    }
    for (int y = 0; y < frame.height(); ++y) {
      edge = std::max({edge, frame.at(0, y)[3], frame.at(frame.width() - 1, y)[3]});
    }
    EXPECT_EQ(edge, 0.0f) << entry.path();
  }
  EXPECT_EQ(frames, 48);
}

}  // namespace
}  // namespace morphox::testing

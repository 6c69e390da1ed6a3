// Every example scene loads field by field as it did before the scene gained layers: each
// Scene is written out whole (every field of morphox/scene.h as of then, with every recorded
// location) and compared with tests/data/scene_dumps/, which was written by the loader of that
// time. MORPHOX_WRITE_SCENE_DUMPS=1 rewrites the files (only when a change of meaning is
// intended). The fields added since are checked for single-image scenes in read_layers_test.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/scene_io.h"

namespace morphox {
namespace {

std::string num(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}
std::string at(SourceLocation l) {
  return "@" + std::to_string(l.line) + ":" + std::to_string(l.column);
}
std::string point(Vec2 p) {
  return "(" + num(p.x) + "," + num(p.y) + ")";
}
std::string points(const std::vector<Vec2>& ps) {
  std::string out;
  for (const Vec2& p : ps) out += point(p) + " ";
  return out;
}
std::string ease(const Easing& e) {
  return num(e.bezier[0]) + "," + num(e.bezier[1]) + "," + num(e.bezier[2]) + "," +
         num(e.bezier[3]);
}

// Every field a single-image scene had before layers, in declaration order.
std::string dump(const Scene& s) {
  std::ostringstream o;
  o << "file " << s.file << "\nbase_dir " << s.base_dir << "\nversion " << s.version << "\n";
  o << "image " << s.image << " " << at(s.image_location) << "\ncolorspace " << s.image_colorspace
    << "\n";
  o << "canvas.size "
    << (s.canvas.size
            ? std::to_string((*s.canvas.size)[0]) + "x" + std::to_string((*s.canvas.size)[1])
            : "unset")
    << "\ncanvas.offset " << point(s.canvas.offset) << "\ncanvas.background";
  for (float c : s.canvas.background) o << " " << num(c);
  o << "\ncage " << points(s.cage) << at(s.cage_location) << "\n";
  if (s.cage_trace) {
    const CageTrace& t = *s.cage_trace;
    o << "trace alpha " << (t.alpha ? num(*t.alpha) : "unset") << " margin " << num(t.margin)
      << " tolerance " << num(t.tolerance) << " vertices "
      << (t.vertices ? std::to_string(*t.vertices) : "unset") << " largest " << t.largest << "\n";
  }
  for (const auto& [name, members] : s.groups) {
    o << "group " << name << ":";
    for (int m : members) o << " " << m;
    o << "\n";
  }
  const CoordinateSettings& c = s.coordinates;
  o << "coordinates " << int(c.method) << " " << int(c.mapping) << " " << int(c.exterior)
    << " mesh " << num(c.mesh.spacing) << " " << num(c.mesh.tolerance) << " "
    << num(c.mesh.map_tolerance) << " open_edges";
  for (int e : c.green.open_edges) o << " " << e;
  o << "\nsampling " << int(s.sampling.filter) << " " << num(s.sampling.feather) << "\n";
  const Timeline& t = s.timeline;
  o << "fps " << t.fps.numerator << "/" << t.fps.denominator << "\nframes";
  for (int f : t.frames) o << " " << f;
  o << "\nframes_spec " << t.frames_spec << "\ninterpolation " << int(t.interpolation) << "\n";
  for (const Key& k : t.keys) {
    const PoseSpec& p = k.pose;
    o << "key " << k.frame << " " << at(k.location) << " interpolation "
      << (k.interpolation ? std::to_string(int(*k.interpolation)) : "unset") << " ease "
      << ease(k.ease) << " tcb " << num(k.tcb.tension) << " " << num(k.tcb.continuity) << " "
      << num(k.tcb.bias) << "\n  pose " << int(p.base) << " " << p.base_key_frame << " "
      << points(p.vertices) << at(p.location) << "\n";
    for (const PoseOperation& op : p.operations) {
      o << "  op " << int(op.kind) << " offset " << point(op.offset) << " degrees "
        << num(op.degrees) << " pivot " << (op.pivot ? point(*op.pivot) : "unset") << " factor "
        << point(op.factor) << " moves";
      for (const auto& [i, d] : op.moves) o << " " << i << ":" << point(d);
      o << " center " << point(op.center) << " radius " << num(op.radius) << " group " << op.group
        << " " << at(op.location) << "\n";
    }
  }
  const OutputSettings& out = s.output;
  o << "output " << out.path << " depth " << int(out.depth) << " compression ";
  if (out.compression) {
    o << int(out.compression->format) << " " << int(out.compression->exr) << " "
      << out.compression->level << " " << int(out.compression->filter) << " "
      << int(out.compression->strategy);
  } else {
    o << "unset";
  }
  o << " passes";
  for (Pass p : out.passes) o << " " << int(p);
  o << " blur " << num(out.motion_blur.shutter) << " " << out.motion_blur.samples << " "
    << at(s.output_location) << "\n";
  for (const auto& [path, l] : s.locations) o << "location " << path << " " << at(l) << "\n";
  return o.str();
}

TEST(ExampleScenes, LoadFieldByFieldAsBeforeLayers) {
  namespace fs = std::filesystem;
  const fs::path examples = fs::path(MORPHOX_SOURCE_DIR) / "examples";
  const fs::path dumps = fs::path(MORPHOX_SOURCE_DIR) / "tests/data/scene_dumps";
  const bool write = std::getenv("MORPHOX_WRITE_SCENE_DUMPS") != nullptr;
  int compared = 0;
  for (const auto& dir : fs::directory_iterator(examples)) {
    for (const auto& file : fs::directory_iterator(dir.path())) {
      if (file.path().extension() != ".yaml") continue;
      // Relative to the source folder, so the dump does not depend on where it is checked out.
      const std::string relative = fs::relative(file.path(), MORPHOX_SOURCE_DIR).string();
      const fs::path cwd = fs::current_path();
      fs::current_path(MORPHOX_SOURCE_DIR);
      SceneLoadResult r = load_scene_file(relative);
      fs::current_path(cwd);
      ASSERT_TRUE(r.ok()) << relative;  // NOLINT
      if (!r.scene.layers.empty()) continue;  // shots came after layers; their tests are theirs
      const fs::path expected_file =
          dumps / (dir.path().filename().string() + "_" + file.path().stem().string() + ".txt");
      const std::string text = dump(r.scene);
      if (write) {
        std::ofstream(expected_file, std::ios::binary) << text;
        continue;
      }
      std::ifstream in(expected_file, std::ios::binary);
      ASSERT_TRUE(in.good()) << expected_file;
      std::stringstream expected;
      expected << in.rdbuf();
      EXPECT_EQ(text, expected.str()) << relative;
      ++compared;
    }
  }
  if (!write) {
    EXPECT_EQ(compared, 8);
  }
}

}  // namespace
}  // namespace morphox

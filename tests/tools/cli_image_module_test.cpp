// The lazily loaded image module (renderer/image/image_module.h): commands that touch no pixels
// run without it, the ones that do find it beside libmorphox (which the executable finds beside
// itself or in the installed layout's lib/) and its absence is a clear error (exit 1) naming
// every path searched. The `install` CTest entry (install_test.cmake) runs a real
// `cmake --install`.

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "renderer/image/image_module.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;
using testing::CommandResult;
using testing::slurp;
using testing::TempDir;

const std::string kExample = std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle";
const std::string kStar = kExample + "/scene.yaml";
const std::string kNoModule = "MORPHOX_IMAGE_MODULE=/nonexistent/libmorphox_image_oiio.so";

// Runs `binary ARGS` with `env` and without any MORPHOX_IMAGE_MODULE of the caller's.
CommandResult run_binary(const std::string& binary, const std::string& args, const TempDir& dir,
                         const std::string& env = "") {
  return testing::run_cli(args, dir, "", "env -u MORPHOX_IMAGE_MODULE " + env, binary);
}

CommandResult run_morphox(const std::string& args, const TempDir& dir, const std::string& env) {
  return run_binary(MORPHOX_BINARY, args, dir, env);
}

// The star scene with its image replaced by `image` (an absolute path).
std::string star_scene_with_image(const TempDir& dir, const std::string& image) {
  std::string text = slurp(kStar);
  const std::string key = "image: star.png";
  text.replace(text.find(key), key.size(), "image: " + image);
  const std::string path = dir.file("scene.yaml");
  std::ofstream(path) << text;
  return path;
}

std::string exe_dir() {
  return fs::path(MORPHOX_BINARY).parent_path().string();
}

// The program and the library it runs on (libmorphox.so.0), copied into `dir`.
void copy_program(const std::string& dir) {
  fs::copy_file(MORPHOX_BINARY, dir + "/morphox");
  fs::copy_file(MORPHOX_LIBRARY, dir + "/" + fs::path(MORPHOX_LIBRARY).filename().string());
}

// `readelf -d FILE`: its dynamic section, NEEDED libraries and RUNPATH included.
std::string dynamic_section(const std::string& file) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(("readelf -d " + file).c_str(), "r"), pclose);
  std::string dynamic;
  char buffer[4096];
  while (pipe) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get());
    if (n == 0) break;
    dynamic.append(buffer, n);
  }
  return dynamic;
}

TEST(ImageModule, NeitherTheExecutableNorItsLibraryLinkOpenImageIO) {
  const std::string program = dynamic_section(MORPHOX_BINARY);
  ASSERT_NE(program.find("NEEDED"), std::string::npos) << program;
  EXPECT_EQ(program.find("OpenImageIO"), std::string::npos) << program;
  // It runs on libmorphox, found beside it (build/tools) or in the installed lib/.
  EXPECT_NE(program.find("[libmorphox.so.0]"), std::string::npos) << program;
  EXPECT_NE(program.find("$ORIGIN:$ORIGIN/../lib"), std::string::npos) << program;
  const std::string library = dynamic_section(MORPHOX_LIBRARY);
  ASSERT_NE(library.find("NEEDED"), std::string::npos) << library;
  EXPECT_EQ(library.find("OpenImageIO"), std::string::npos) << library;
  // OpenEXR and libpng are linked: PNG and EXR are read and written without the module.
  EXPECT_NE(library.find("libpng"), std::string::npos) << library;
  EXPECT_TRUE(fs::exists(exe_dir() + "/" + image_module::kFileName));
}

TEST(ImageModule, CommandsThatTouchNoPixelsRunWithoutIt) {
  TempDir dir;
  EXPECT_EQ(run_morphox("--help", dir, kNoModule).exit_code, 0);
  const CommandResult poses = run_morphox("poses " + kStar + " --frames 1,48", dir, kNoModule);
  EXPECT_EQ(poses.exit_code, 0) << poses.err;
  std::ofstream(dir.file("cage.txt")) << "0 0\n1 0\n1 1\n0 1\n";
  std::ofstream(dir.file("points.txt")) << "0.5 0.5\n";
  const CommandResult coords =
      run_morphox("coords --method harmonic --cage " + dir.file("cage.txt") + " --points " +
                      dir.file("points.txt"),
                  dir, kNoModule);
  EXPECT_EQ(coords.exit_code, 0) << coords.err;
  EXPECT_EQ(testing::lines_of(coords.out).size(), 1u) << coords.out;
  // check reads a PNG's or an EXR's size from its header.
  const CommandResult png = run_morphox("check " + kStar, dir, kNoModule);
  EXPECT_EQ(png.exit_code, 0) << png.err;
  EXPECT_NE(png.out.find("(512x512)"), std::string::npos) << png.out;
  const std::string exr = dir.file("plate.exr");
  {
    auto out = OIIO::ImageOutput::create(exr);
    OIIO::ImageSpec spec(300, 200, 4, OIIO::TypeDesc::HALF);
    std::vector<float> zeros(300 * 200 * 4, 0.0f);
    ASSERT_TRUE(out && out->open(exr, spec) &&
                out->write_image(OIIO::TypeDesc::FLOAT, zeros.data()));
    ASSERT_TRUE(out->close());
  }
  const CommandResult exr_check =
      run_morphox("check " + star_scene_with_image(dir, exr), dir, kNoModule);
  EXPECT_EQ(exr_check.exit_code, 0) << exr_check.err;
  EXPECT_NE(exr_check.out.find("(300x200)"), std::string::npos) << exr_check.out;
}

TEST(ImageModule, PngAndExrNeedNoModule) {
  TempDir dir;
  for (const char* out : {"f.#.png", "f.#.exr"}) {
    const CommandResult r = run_morphox(
        "render " + kStar + " --frames 1 --set output.passes=[rgba] -o " + dir.file(out), dir,
        kNoModule);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_TRUE(fs::exists(dir.file("f.1.png")));
  EXPECT_TRUE(fs::exists(dir.file("f.1.exr")));
}

TEST(ImageModule, ItsAbsenceIsAClearErrorNamingThePathsSearched) {
  TempDir dir;
  // A TIFF frame needs the module (PNG and EXR do not).
  const std::string render = "render " + kStar + " --frames 1 -o " + dir.file("f.#.tif");
  const CommandResult r = run_morphox(render, dir, kNoModule);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/libmorphox_image_oiio.so: no such file"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("MORPHOX_IMAGE_MODULE"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("f.1.tif")));

  // A copy of the executable and its library alone: both places it looks are named.
  const std::string bin = dir.file("bin");
  fs::create_directories(bin);
  copy_program(bin);
  const CommandResult alone = run_binary(bin + "/morphox", render, dir);
  EXPECT_EQ(alone.exit_code, 1) << alone.err;
  EXPECT_NE(alone.err.find(bin + "/libmorphox_image_oiio.so: no such file"), std::string::npos)
      << alone.err;
  EXPECT_NE(alone.err.find(bin + "/../lib/morphox/libmorphox_image_oiio.so: no such file"),
            std::string::npos)
      << alone.err;

  // check of a format without a header reader needs the module: exit 1, not a crash.
  std::ofstream(dir.file("plate.jpg")) << "not really a jpeg";
  const CommandResult jpg =
      run_morphox("check " + star_scene_with_image(dir, dir.file("plate.jpg")), dir, kNoModule);
  EXPECT_EQ(jpg.exit_code, 1) << jpg.err;
  EXPECT_NE(jpg.err.find("cannot read the size of image"), std::string::npos) << jpg.err;

  // A file that is not a module is refused with the loader's reason.
  std::ofstream(dir.file("fake.so")) << "not a shared object";
  const CommandResult fake =
      run_morphox(render, dir, "MORPHOX_IMAGE_MODULE=" + dir.file("fake.so"));
  EXPECT_EQ(fake.exit_code, 1) << fake.err;
  EXPECT_NE(fake.err.find(dir.file("fake.so") + ": "), std::string::npos) << fake.err;
}

TEST(ImageModule, FoundInTheInstalledLayoutAndThroughTheVariable) {
  TempDir dir;
  // prefix/bin/morphox, prefix/lib/libmorphox.so.0 and prefix/lib/morphox/<module>, as
  // `cmake --install` lays them out.
  const std::string prefix = dir.file("prefix");
  fs::create_directories(prefix + "/bin");
  fs::create_directories(prefix + "/lib/morphox");
  fs::copy_file(MORPHOX_BINARY, prefix + "/bin/morphox");
  fs::copy_file(MORPHOX_LIBRARY, prefix + "/lib/" + fs::path(MORPHOX_LIBRARY).filename().string());
  const std::string module = exe_dir() + "/" + image_module::kFileName;
  fs::copy_file(module, prefix + "/lib/morphox/" + image_module::kFileName);
  const std::string args = " --frames 24 --progress none -o ";
  ASSERT_EQ(run_morphox("render " + kStar + args + dir.file("build.#.png"), dir, "").exit_code, 0);
  const CommandResult installed =
      run_binary(prefix + "/bin/morphox", "render " + kStar + args + dir.file("inst.#.png"), dir);
  ASSERT_EQ(installed.exit_code, 0) << installed.err;
  EXPECT_EQ(slurp(dir.file("inst.24.png")), slurp(dir.file("build.24.png")));
  // The variable wins over the executable's folder.
  fs::copy_file(module, dir.file("elsewhere.so"));
  copy_program(dir.path().string());
  const CommandResult variable =
      run_binary(dir.file("morphox"), "render " + kStar + args + dir.file("var.#.png"), dir,
                 "MORPHOX_IMAGE_MODULE=" + dir.file("elsewhere.so"));
  ASSERT_EQ(variable.exit_code, 0) << variable.err;
  EXPECT_EQ(slurp(dir.file("var.24.png")), slurp(dir.file("build.24.png")));
}

TEST(ImageModule, SearchPathsFollowTheEnvironment) {
  ::unsetenv("MORPHOX_IMAGE_MODULE");
  const std::vector<std::string> paths = image_module::search_paths();
  // Linked statically, the library's folder is the executable's.
  ASSERT_EQ(paths.size(), 3u);
  const std::string here = fs::read_symlink("/proc/self/exe").parent_path().string();
  EXPECT_EQ(paths[0], here + "/libmorphox_image_oiio.so");
  EXPECT_EQ(paths[1], here + "/morphox/libmorphox_image_oiio.so");
  EXPECT_EQ(paths[2], here + "/../lib/morphox/libmorphox_image_oiio.so");
  ::setenv("MORPHOX_IMAGE_MODULE", "/x/y.so", 1);
  EXPECT_EQ(image_module::search_paths(), std::vector<std::string>{"/x/y.so"});
  ::unsetenv("MORPHOX_IMAGE_MODULE");
  // The test process itself loads it from beside its executable (a copy the build makes).
  EXPECT_NO_THROW(image_module::table("test"));
  EXPECT_TRUE(image_module::loaded());
}

}  // namespace
}  // namespace morphox

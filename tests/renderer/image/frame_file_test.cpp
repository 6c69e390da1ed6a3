// Frames written to what is not a regular file (core/output_target.h): every writer, the
// direct PNG/EXR encoders and the OIIO module's, through frame_file.h.

#include "renderer/image/frame_file.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "renderer/image/direct_io.h"
#include "renderer/image/image_io.h"
#include "renderer/image/image_module.h"
#include "tests/special_files.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using testing::file_type;
using testing::slurp;
using testing::temp_files_under;
using testing::TempDir;

Image test_frame() {
  Image image(37, 23);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      float* p = image.at(x, y);
      p[3] = float((x + y) % 9) / 8.0f;
      p[0] = p[3] * float(x) / 36.0f;
      p[1] = p[3] * float(y) / 22.0f;
      p[2] = p[3] * 0.5f;
    }
  }
  return image;
}

struct Writer {
  std::string name;
  std::string ext;
  std::function<void(const std::string&)> write;
};

// Every way a frame or a preview is encoded, each writing test_frame() to the path it is given.
std::vector<Writer> writers() {
  const Image image = test_frame();
  const image_module::Table* oiio = &image_module::table("test the OIIO writers");
  auto direct = [image](const std::string& p) {
    ASSERT_TRUE(direct_io::write_frame(p, image, {}, nullptr, {}));
  };
  auto by_oiio = [image, oiio](const std::string& p) {
    ASSERT_TRUE(oiio->write_frame(p, image, {}, nullptr, {}));
  };
  auto gif = [image](const std::string& p) {
    write_animated_gif(p, image.width(), image.height(), 3, {24, 1}, [&](int) { return image; });
  };
  return {{"direct PNG", ".png", direct}, {"direct EXR", ".exr", direct},
          {"OIIO PNG", ".png", by_oiio},  {"OIIO EXR", ".exr", by_oiio},
          {"OIIO TIFF", ".tif", by_oiio}, {"OIIO GIF", ".gif", gif}};
}

void expect_no_temp_files(const TempDir& dir) {
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
  EXPECT_EQ(testing::staged_temp_files(), std::vector<std::string>{});
}

// What each writer puts into a FIFO is exactly the file it writes (whether it encodes in
// place, front to back, or is staged because it seeks), and the FIFO stays a FIFO.
TEST(FrameOutputs, EveryWriterDeliversItsFileIntoAFifo) {
  for (const Writer& w : writers()) {
    SCOPED_TRACE(w.name);
    TempDir dir;
    w.write(dir.file("file" + w.ext));
    const std::string expected = slurp(dir.file("file" + w.ext));
    ASSERT_FALSE(expected.empty());
    const std::string fifo = dir.file("pipe" + w.ext);
    testing::FifoReader reader(fifo);
    ASSERT_TRUE(reader.ok());
    w.write(fifo);
    EXPECT_EQ(reader.bytes() == expected, true)
        << reader.bytes().size() << " bytes arrived, " << expected.size() << " expected";
    EXPECT_EQ(file_type(fifo), S_IFIFO);
    expect_no_temp_files(dir);
  }
}

TEST(FrameOutputs, EveryWriterLeavesACharacterDeviceADevice) {
  for (const Writer& w : writers()) {
    SCOPED_TRACE(w.name);
    TempDir dir;
    const std::string node = dir.file("null" + w.ext);
    if (const int e = testing::make_null_device(node); e != 0) {
      GTEST_SKIP() << "mknod needs root: " << std::strerror(e);
    }
    w.write(node);
    EXPECT_EQ(file_type(node), S_IFCHR);
    expect_no_temp_files(dir);
  }
}

TEST(FrameOutputs, EveryWriterRefusesADirectoryBeforeEncoding) {
  for (const Writer& w : writers()) {
    SCOPED_TRACE(w.name);
    TempDir dir;
    const std::string path = dir.file("f" + w.ext);
    fs::create_directories(path + "/inside");
    try {
      w.write(path);
      ADD_FAILURE() << "written";
    } catch (const ImageIoError& e) {
      EXPECT_EQ(std::string(e.what()),
                "cannot write '" + path +
                    "': it is a directory (outputs are regular files, character devices such "
                    "as /dev/null, or FIFOs)");
    }
    EXPECT_TRUE(fs::is_directory(path + "/inside"));
    expect_no_temp_files(dir);
  }
}

// latest.png -> frames/f.0042.png: the frame is replaced, the link kept.
TEST(FrameOutputs, EveryWriterReplacesALinksTargetAndKeepsTheLink) {
  for (const Writer& w : writers()) {
    SCOPED_TRACE(w.name);
    TempDir dir;
    fs::create_directories(dir.file("frames"));
    const std::string frame = dir.file("frames/f.0042" + w.ext);
    std::ofstream(frame) << "an older frame";
    fs::create_symlink("frames/f.0042" + w.ext, dir.file("latest" + w.ext));
    w.write(dir.file("latest" + w.ext));
    w.write(dir.file("plain" + w.ext));
    EXPECT_EQ(file_type(dir.file("latest" + w.ext)), S_IFLNK);
    EXPECT_EQ(fs::read_symlink(dir.file("latest" + w.ext)), fs::path("frames/f.0042" + w.ext));
    EXPECT_EQ(slurp(frame) == slurp(dir.file("plain" + w.ext)), true);
    expect_no_temp_files(dir);
  }
}

TEST(FrameOutputs, ACancelledFrameLeavesNoTempFile) {
  TempDir dir;
  const std::atomic<bool> cancelled{true};
  fs::create_symlink("target.exr", dir.file("link.exr"));
  EXPECT_FALSE(direct_io::write_frame(dir.file("link.exr"), test_frame(), {}, &cancelled, {}));
  EXPECT_FALSE(fs::exists(dir.file("target.exr")));
  expect_no_temp_files(dir);
}

}  // namespace
}  // namespace morphox

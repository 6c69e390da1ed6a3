// image_colorspace: from the scene file to the linearised source, and its errors.

#include <gtest/gtest.h>

#include <OpenImageIO/color.h>
#include <OpenImageIO/imageio.h>

#include <fstream>

#include "renderer/render/prepare.h"
#include "scene/scene_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

// A scene over a 4×4 grey (128) untagged PNG in `dir`, with `extra` lines appended.
SceneLoadResult grey_scene(const TempDir& dir, const std::string& extra) {
  OIIO::ImageSpec spec(4, 4, 3, OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> grey(4 * 4 * 3, 128);
  auto out = OIIO::ImageOutput::create(dir.file("grey.png"));
  EXPECT_TRUE(out && out->open(dir.file("grey.png"), spec) &&
              out->write_image(OIIO::TypeDesc::UINT8, grey.data()) && out->close());
  const std::string text =
      "morphox: 1\nimage: grey.png\ncage: [[0, 0], [4, 0], [4, 4], [0, 4]]\n" + extra;
  return load_scene_string(text, "s.yaml", dir.path().string());
}

TEST(PrepareColour, SceneDeclarationReachesTheSource) {
  TempDir dir;
  SceneLoadResult declared = grey_scene(dir, "image_colorspace: Linear\n");
  ASSERT_TRUE(declared.ok());
  EXPECT_EQ(declared.scene.image_colorspace, "Linear");
  EXPECT_NEAR(prepare_scene(declared.scene).source.pixels()[0], 128.0f / 255.0f, 2e-4);
  SceneLoadResult untagged = grey_scene(dir, "");
  ASSERT_TRUE(untagged.ok());
  EXPECT_NEAR(prepare_scene(untagged.scene).source.pixels()[0], OIIO::sRGB_to_linear(128.0f / 255.0f),
              2e-4);
}

TEST(PrepareColour, UnknownNameIsASceneErrorAtTheKey) {
  TempDir dir;
  SceneLoadResult r = grey_scene(dir, "image_colorspace: Lineer\n");
  ASSERT_TRUE(r.ok());
  try {
    prepare_scene(r.scene);
    FAIL() << "an unknown colour space was accepted";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.location.line, 4);
    EXPECT_EQ(d.location.column, 19);
    EXPECT_NE(d.message.find("unknown colour space 'Lineer'"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("sRGB"), std::string::npos) << d.message;
  }
}

TEST(PrepareColour, EmptyOrNonTextNameIsRefusedAtLoad) {
  TempDir dir;
  SceneLoadResult empty = grey_scene(dir, "image_colorspace: ''\n");
  ASSERT_EQ(empty.errors.size(), 1u);
  EXPECT_EQ(empty.errors[0].location.line, 4);
  SceneLoadResult list = grey_scene(dir, "image_colorspace: [sRGB]\n");
  ASSERT_EQ(list.errors.size(), 1u);
  EXPECT_NE(list.errors[0].message.find("expected text"), std::string::npos);
}

}  // namespace
}  // namespace morphox

// The built-in transfer functions against OpenImageIO 2.4's colorconvert, which the direct
// PNG/EXR path must reproduce bit for bit: every 16-bit code value, both directions.

#include "renderer/image/transfer_function.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <vector>

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::vector<float> ramp() {
  std::vector<float> r(65536);
  for (int i = 0; i < 65536; ++i) r[std::size_t(i)] = float(i) / 65535.0f;
  return r;
}

std::vector<float> oiio_convert(const std::string& from, const std::string& to) {
  std::vector<float> values = ramp();
  OIIO::ImageBuf buf(OIIO::ImageSpec(65536, 1, 1, OIIO::TypeDesc::FLOAT), values.data());
  EXPECT_TRUE(OIIO::ImageBufAlgo::colorconvert(buf, buf, from, to, false, "", "", nullptr, {}, 1))
      << buf.geterror();
  return values;
}

void expect_identical_decode(const std::string& name) {
  const std::optional<TransferFunction> f = builtin_transfer_function(name);
  ASSERT_TRUE(f) << name;
  const std::vector<float> in = ramp(), expected = oiio_convert(name, "linear");
  int differ = 0;
  for (std::size_t i = 0; i < in.size(); ++i) differ += to_linear(*f, in[i]) != expected[i];
  EXPECT_EQ(differ, 0) << name << ": values differing from OIIO's colorconvert";
}

TEST(TransferFunction, DecodesExactlyAsOiio) {
  for (const char* name :
       {"sRGB", "srgb", "Rec709", "rec709", "Gamma2.2", "Gamma1.8", "gamma2.4"}) {
    expect_identical_decode(name);
  }
}

TEST(TransferFunction, EncodesSrgbExactlyAsOiio) {
  const std::vector<float> in = ramp(), expected = oiio_convert("linear", "sRGB");
  int differ = 0;
  for (std::size_t i = 0; i < in.size(); ++i) differ += linear_to_srgb(in[i]) != expected[i];
  EXPECT_EQ(differ, 0);
  // Outside [0, 1] too (filters ring; alpha-divided values exceed 1).
  for (float v : {-0.5f, 1.5f, 7.0f}) {
    std::vector<float> one(4, v);
    OIIO::ImageBuf buf(OIIO::ImageSpec(4, 1, 1, OIIO::TypeDesc::FLOAT), one.data());
    ASSERT_TRUE(OIIO::ImageBufAlgo::colorconvert(buf, buf, "linear", "sRGB", false, "", "", nullptr,
                                                 {}, 1));
    EXPECT_EQ(linear_to_srgb(v), one[0]) << v;
  }
}

TEST(TransferFunction, NamesAreOiiosBuiltIns) {
  using Kind = TransferFunction::Kind;
  for (const char* name : {"linear", "Linear", "scene_linear", "lin_srgb", "raw", "Gamma1.0"}) {
    ASSERT_TRUE(builtin_transfer_function(name)) << name;
    EXPECT_EQ(builtin_transfer_function(name)->kind, Kind::linear) << name;
  }
  EXPECT_EQ(builtin_transfer_function("Gamma2.2")->gamma, 2.2f);
  // Left to OIIO (OpenColorIO names, malformed gammas).
  for (const char* name : {"ACEScg", "Gamma", "Gamma2.2x", "Gamma-1", "", "sRGB2"}) {
    EXPECT_FALSE(builtin_transfer_function(name)) << name;
  }
}

}  // namespace
}  // namespace morphox

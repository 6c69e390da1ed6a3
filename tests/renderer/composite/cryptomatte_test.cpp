#include "renderer/composite/cryptomatte.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace morphox {
namespace {

// The published MurmurHash3_x86_32 test vectors (SMHasher's verification strings).
TEST(Cryptomatte, MurmurHashMatchesTheReferenceVectors) {
  EXPECT_EQ(murmur_hash3_32("", 0), 0u);
  EXPECT_EQ(murmur_hash3_32("", 1), 0x514e28b7u);
  EXPECT_EQ(murmur_hash3_32("", 0xffffffffu), 0x81f16f39u);
  EXPECT_EQ(murmur_hash3_32(std::string(4, '\0'), 0), 0x2362f9deu);
  // Every tail length, then several blocks.
  EXPECT_EQ(murmur_hash3_32("a", 0x9747b28cu), 0x7fa09ea6u);
  EXPECT_EQ(murmur_hash3_32("aa", 0x9747b28cu), 0x5d211726u);
  EXPECT_EQ(murmur_hash3_32("aaa", 0x9747b28cu), 0x283e0130u);
  EXPECT_EQ(murmur_hash3_32("aaaa", 0x9747b28cu), 0x5a97808au);
  EXPECT_EQ(murmur_hash3_32("abc", 0x9747b28cu), 0xc84a62ddu);
  EXPECT_EQ(murmur_hash3_32("abcd", 0x9747b28cu), 0xf0478627u);
  EXPECT_EQ(murmur_hash3_32("Hello, world!", 0x9747b28cu), 0x24884cbau);
  EXPECT_EQ(murmur_hash3_32("The quick brown fox jumps over the lazy dog", 0x9747b28cu),
            0x2fa826cdu);
}

// The float ids of the specification's reference implementation's tests (Nuke's
// cryptomatte_utilities_tests.py), UTF-8 names included.
TEST(Cryptomatte, IdsAreTheSpecificationsFloats) {
  EXPECT_EQ(cryptomatte_id("hello").value(), float(6.0705627102400005616e-17));
  EXPECT_EQ(cryptomatte_id("cube").value(), float(-4.08461912519e+15));
  EXPECT_EQ(cryptomatte_id("sphere").value(), float(2.79018604383e+15));
  EXPECT_EQ(cryptomatte_id("plane").value(), float(3.66557617593e-11));
  EXPECT_EQ(cryptomatte_id("\xd1\x80\xd0\xb0\xd0\xb2\xd0\xbd\xd0\xb8\xd0\xbd\xd0\xb0").value(),
            float(-1.3192631212399999468e-25));
  EXPECT_EQ(cryptomatte_id("m\xc3\xa4"
                           "dchen")
                .value(),
            float(6.2361298211599995797e+25));
}

// Entries of the manifests of the specification's sample images (cornellBox_CryptoWildcard,
// bunny_CryptoObject) and the key of the first one's layer.
TEST(Cryptomatte, ManifestEntriesAndKeyMatchTheSampleImages) {
  EXPECT_EQ(cryptomatte_id("rect_[_top").hex(), "c1fa3f1f");
  EXPECT_EQ(cryptomatte_id("has_*_asterisk").hex(), "5def0d04");
  EXPECT_EQ(cryptomatte_id("Rect_[]_right").hex(), "5dd125b2");
  EXPECT_EQ(cryptomatte_id("sphere_?_2").hex(), "86de553a");
  EXPECT_EQ(cryptomatte_id("Rect_]_left").hex(), "5d230490");
  EXPECT_EQ(cryptomatte_id("bunny").hex(), "13851a76");
  EXPECT_EQ(cryptomatte_id("bush").hex(), "f763d090");
  EXPECT_EQ(cryptomatte_key("uCryptoWildcard"), "2ae4678");
}

TEST(Cryptomatte, IdsAreNormalFiniteFloats) {
  // Names whose raw hash has exponent bits 0 or 255 get bit 23 flipped.
  int flipped = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string name = "layer" + std::to_string(i);
    const std::uint32_t raw = murmur_hash3_32(name);
    const CryptomatteId id = cryptomatte_id(name);
    const std::uint32_t exponent = (raw >> 23) & 0xffu;
    if (exponent == 0 || exponent == 0xffu) {
      ++flipped;
      EXPECT_EQ(id.bits, raw ^ (1u << 23)) << name;
    } else {
      EXPECT_EQ(id.bits, raw) << name;
    }
    const std::uint32_t kept = (id.bits >> 23) & 0xffu;
    EXPECT_NE(kept, 0u) << name;
    EXPECT_NE(kept, 0xffu) << name;
  }
  EXPECT_GT(flipped, 0);  // about 2 in 256 names
}

TEST(Cryptomatte, ManifestIsJsonOfTheIds) {
  const std::vector<std::string> names = {"plate", "body", "we\"ird\\"};
  EXPECT_EQ(cryptomatte_manifest(names), "{\"plate\":\"" + cryptomatte_id("plate").hex() +
                                             "\",\"body\":\"" + cryptomatte_id("body").hex() +
                                             "\",\"we\\\"ird\\\\\":\"" +
                                             cryptomatte_id("we\"ird\\").hex() + "\"}");
  EXPECT_EQ(cryptomatte_manifest({}), "{}");
  const auto metadata = cryptomatte_metadata("CryptoObject", names);
  const std::string prefix = "cryptomatte/" + cryptomatte_key("CryptoObject") + "/";
  ASSERT_EQ(metadata.size(), 4u);
  EXPECT_EQ(metadata[0], std::make_pair(prefix + "name", std::string("CryptoObject")));
  EXPECT_EQ(metadata[1], std::make_pair(prefix + "hash", std::string("MurmurHash3_32")));
  EXPECT_EQ(metadata[2], std::make_pair(prefix + "conversion", std::string("uint32_to_float32")));
  EXPECT_EQ(metadata[3], std::make_pair(prefix + "manifest", cryptomatte_manifest(names)));
}

// Three pixels, four ids, two ranks kept: largest first, ties to the first added, the smallest
// dropped, zeros after the last.
TEST(Cryptomatte, RanksAreSortedByCoverage) {
  const CryptomatteId a = cryptomatte_id("a"), b = cryptomatte_id("b"), c = cryptomatte_id("c"),
                      d = cryptomatte_id("d");
  CryptomatteRanks ranks(3, 1, 2);
  ranks.add(a, std::vector<float>{0.2f, 0.5f, 0.0f});
  ranks.add(b, std::vector<float>{0.6f, 0.5f, 0.0f});
  ranks.add(c, std::vector<float>{0.1f, 0.0f, 0.7f});
  ranks.add(d, std::vector<float>{0.1f, 0.6f, 0.0f});
  ASSERT_EQ(ranks.groups(), 1);
  const std::vector<float> g = ranks.group(0);
  ASSERT_EQ(g.size(), 12u);
  // Pixel 0: b 0.6, a 0.2 (c and d dropped).
  EXPECT_EQ(g[0], b.value());
  EXPECT_EQ(g[1], 0.6f);
  EXPECT_EQ(g[2], a.value());
  EXPECT_EQ(g[3], 0.2f);
  // Pixel 1: d 0.6, then a and b tie at 0.5: a was added first.
  EXPECT_EQ(g[4], d.value());
  EXPECT_EQ(g[5], 0.6f);
  EXPECT_EQ(g[6], a.value());
  EXPECT_EQ(g[7], 0.5f);
  // Pixel 2: c alone, then (0, 0).
  EXPECT_EQ(g[8], c.value());
  EXPECT_EQ(g[9], 0.7f);
  EXPECT_EQ(g[10], 0.0f);
  EXPECT_EQ(g[11], 0.0f);
}

TEST(Cryptomatte, GroupsBeyondTheIdsAreZero) {
  CryptomatteRanks ranks(2, 2);  // 6 ranks, 3 groups
  ranks.add(cryptomatte_id("only"), std::vector<float>{1.0f, 0.5f, 0.0f, 0.25f});
  ASSERT_EQ(ranks.groups(), 3);
  const std::vector<float> first = ranks.group(0);
  EXPECT_EQ(first[0], cryptomatte_id("only").value());
  EXPECT_EQ(first[1], 1.0f);
  EXPECT_EQ(first[8], 0.0f);  // pixel 2: no coverage, no id
  EXPECT_EQ(first[9], 0.0f);
  EXPECT_EQ(first[13], 0.25f);
  for (int group = 1; group < 3; ++group) {
    for (const float v : ranks.group(group)) EXPECT_EQ(v, 0.0f);
  }
}

TEST(Cryptomatte, RefusesBadShapes) {
  EXPECT_THROW(CryptomatteRanks(2, 2, 3), std::invalid_argument);
  EXPECT_THROW(CryptomatteRanks(2, 2, 0), std::invalid_argument);
  EXPECT_THROW(CryptomatteRanks(-1, 2), std::invalid_argument);
  CryptomatteRanks ranks(2, 2);
  EXPECT_THROW(ranks.add(cryptomatte_id("x"), std::vector<float>(3, 1.0f)), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(ranks.group(3)), std::invalid_argument);
}

}  // namespace
}  // namespace morphox

// KTX2 and DDS: pixel codecs, round trips through our reader, and the independent readers in
// ../shared/tools/texcheck (a strict KTX2/DDS validator cross-checked with ktx-parse / parse-dds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "probebake/core/error.h"
#include "probebake/formats/dds.h"
#include "probebake/formats/ktx2.h"
#include "probebake/formats/texture.h"
#include "probebake/sphere/env_map.h"
#include "test_support.h"

namespace probebake {
namespace {

using testing::RunTexcheck;
using testing::TempDir;

// Relative precision of each format's largest channel (mantissa bits): half 11, B10G11R11 6 / 5,
// E5B9G9R9 9 shared, float exact; sRGB8 quantises the encoded value to 1/255.
double Tolerance(PixelFormat f, float value, float largest) {
  switch (f) {
    case PixelFormat::Rgba32f: return 0.0;
    case PixelFormat::Rgba16f: return std::abs(value) * std::ldexp(1.0, -11) + 1e-7;
    case PixelFormat::B10g11r11: return std::abs(value) * std::ldexp(1.0, -5) + 1e-5;
    case PixelFormat::E5b9g9r9: return largest * std::ldexp(1.0, -9) + 1e-7;
    case PixelFormat::Rgba8Srgb: return 0.5 / 255.0 * 2.4 * std::max(value, 0.04f) + 1e-3;
    case PixelFormat::Rg16f: return std::abs(value) * std::ldexp(1.0, -11) + 1e-7;
    case PixelFormat::Rg32f: return 0.0;
  }
  return 0.0;
}

TEST(PixelCodec, RoundTripsWithinEachFormatsPrecision) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> exponent(-6.0f, 10.0f);
  for (PixelFormat f : {PixelFormat::Rgba16f, PixelFormat::Rgba32f, PixelFormat::B10g11r11, PixelFormat::E5b9g9r9, PixelFormat::Rgba8Srgb,
                        PixelFormat::Rg16f, PixelFormat::Rg32f}) {
    const bool twoChannels = f == PixelFormat::Rg16f || f == PixelFormat::Rg32f;
    for (int k = 0; k < 5000; ++k) {
      float in[4];
      for (int c = 0; c < 3; ++c) in[c] = f == PixelFormat::Rgba8Srgb ? std::uniform_real_distribution<float>(0, 1)(rng) : std::exp2(exponent(rng));
      in[3] = f == PixelFormat::Rgba8Srgb || f == PixelFormat::Rgba16f || f == PixelFormat::Rgba32f ? 0.5f : 1.0f;
      uint8_t bytes[16];
      float out[4];
      EncodeTexels(f, in, 1, bytes);
      DecodeTexels(f, bytes, 1, out);
      const float largest = std::max({in[0], in[1], in[2]});
      for (int c = 0; c < (twoChannels ? 2 : 3); ++c) ASSERT_NEAR(out[c], in[c], Tolerance(f, in[c], largest)) << Info(f).name << " value " << in[c];
      if (twoChannels) {
        ASSERT_EQ(out[2], 0.0f);
        ASSERT_EQ(out[3], 1.0f);
      } else {
        ASSERT_NEAR(out[3], in[3], 1.0 / 255) << Info(f).name;
      }
    }
  }
}

TEST(PixelCodec, PackedFloatsClampWhatTheyCannotHold) {
  // Negative and NaN become 0 in the unsigned formats; too large becomes the largest finite value.
  const float in[4] = {-1.0f, NAN, 1e30f, 1.0f};
  float out[4];
  uint8_t bytes[4];
  EncodeTexels(PixelFormat::B10g11r11, in, 1, bytes);
  DecodeTexels(PixelFormat::B10g11r11, bytes, 1, out);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[1], 0.0f);
  EXPECT_EQ(out[2], 64512.0f);  // (2 − 2^-5) · 2^15, B10's largest
  EncodeTexels(PixelFormat::E5b9g9r9, in, 1, bytes);
  DecodeTexels(PixelFormat::E5b9g9r9, bytes, 1, out);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[1], 0.0f);
  EXPECT_EQ(out[2], 65408.0f);  // (511/512) · 2^16
}

// A cube whose every texel holds its own direction (signed), with a mip chain.
Texture DirectionCube(PixelFormat format, int size, int levels) {
  Texture tex;
  tex.format = format;
  tex.width = tex.height = size;
  tex.faceCount = 6;
  for (int l = 0; l < levels; ++l) {
    const int n = std::max(1, size >> l);
    std::vector<Image> faces;
    for (int f = 0; f < 6; ++f) {
      Image im(n, n);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Vec3 d = TexelPointToDirection(Layout::Cube, n, n, {f, i + 0.5, j + 0.5});
          float* t = im.Texel(i, j);
          const bool unsignedFormat = format == PixelFormat::Rgba8Srgb || format == PixelFormat::B10g11r11 || format == PixelFormat::E5b9g9r9;
          for (int c = 0; c < 3; ++c) t[c] = float(unsignedFormat ? 0.5 * d[c] + 0.5 : d[c]);
        }
      faces.push_back(std::move(im));
    }
    tex.levels.push_back(std::move(faces));
  }
  return tex;
}

void ExpectSameTexture(const Texture& a, const Texture& b) {
  ASSERT_EQ(a.format, b.format);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.faceCount, b.faceCount);
  ASSERT_EQ(a.LevelCount(), b.LevelCount());
  for (int l = 0; l < a.LevelCount(); ++l)
    for (int f = 0; f < a.faceCount; ++f) {
      const Image& x = a.levels[l][f];
      const Image& y = b.levels[l][f];
      ASSERT_EQ(x.Width(), y.Width());
      for (size_t t = 0; t < x.TexelCount() * 4; ++t) {
        // The writer quantises; re-encoding the decoded value must give the same bytes.
        uint8_t e1[16], e2[16];
        float q[4];
        EncodeTexels(a.format, x.Data() + (t / 4) * 4, 1, e1);
        DecodeTexels(a.format, e1, 1, q);
        EncodeTexels(a.format, y.Data() + (t / 4) * 4, 1, e2);
        ASSERT_EQ(std::memcmp(e1, e2, Info(a.format).texelBytes), 0) << "level " << l << " face " << f << " texel " << t / 4;
      }
    }
}

class TextureFormatTest : public ::testing::TestWithParam<PixelFormat> {};

TEST_P(TextureFormatTest, Ktx2CubeRoundTripAndIndependentReader) {
  TempDir dir;
  const std::string path = dir / "cube.ktx2";
  Texture tex = DirectionCube(GetParam(), 16, 5);
  tex.metadata["probebake.layout"] = "cube";
  WriteKtx2(path, tex);
  const Texture back = ReadKtx2(path);
  ExpectSameTexture(tex, back);
  EXPECT_EQ(back.metadata.at("probebake.layout"), "cube");
  EXPECT_EQ(back.metadata.at("KTXorientation"), "rd");
  const bool unsignedFormat = GetParam() != PixelFormat::Rgba16f && GetParam() != PixelFormat::Rgba32f;
  const auto r =
      RunTexcheck("ktx2_check.mjs", path, std::string("--expect-dirs=3 --dir-levels=all") + (unsignedFormat ? " --dir-encoding=unorm" : ""));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("VALID"), std::string::npos) << r.out;
}

TEST_P(TextureFormatTest, DdsCubeRoundTripAndIndependentReader) {
  TempDir dir;
  const std::string path = dir / "cube.dds";
  const Texture tex = DirectionCube(GetParam(), 16, 5);
  WriteDds(path, tex);
  ExpectSameTexture(tex, ReadDds(path));
  const bool unsignedFormat = GetParam() != PixelFormat::Rgba16f && GetParam() != PixelFormat::Rgba32f;
  const auto r =
      RunTexcheck("dds_check.mjs", path, std::string("--expect-dirs=3 --dir-levels=all") + (unsignedFormat ? " --dir-encoding=unorm" : ""));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;  // DirectXTex-clean header
}

INSTANTIATE_TEST_SUITE_P(Formats, TextureFormatTest,
                         ::testing::Values(PixelFormat::Rgba16f, PixelFormat::Rgba32f, PixelFormat::B10g11r11, PixelFormat::E5b9g9r9,
                                           PixelFormat::Rgba8Srgb),
                         [](const auto& test) { return std::string(Info(test.param).name); });

TEST(Ktx2, CrossCheckWithKtxParseRuns) {
  // The install step (.ci/deps) puts ktx-parse and parse-dds under the build tree, and the
  // checkers must report agreement with them, not "skipped": a broken install cannot pass unseen.
  ASSERT_TRUE(std::filesystem::exists(std::string(PROBEBAKE_TEXCHECK_NODE_MODULES) + "/ktx-parse"))
      << "ktx-parse is not installed under " << PROBEBAKE_TEXCHECK_NODE_MODULES << ": run .ci/deps";
  TempDir dir;
  WriteKtx2(dir / "c.ktx2", DirectionCube(PixelFormat::Rgba16f, 8, 1));
  const auto r = RunTexcheck("ktx2_check.mjs", dir / "c.ktx2");
  EXPECT_NE(r.out.find("ktx-parse: agrees"), std::string::npos) << r.out;
  // parse-dds reads RGBA32F cubes with full mip chains.
  Texture full = DirectionCube(PixelFormat::Rgba32f, 8, 4);
  WriteDds(dir / "c.dds", full);
  const auto d = RunTexcheck("dds_check.mjs", dir / "c.dds", "--json");
  EXPECT_NE(d.out.find("agrees"), std::string::npos) << d.out;
}

TEST(Ktx2, TwoDimensionalTexture) {
  TempDir dir;
  Texture tex;
  tex.format = PixelFormat::Rgba32f;
  tex.width = 8;
  tex.height = 4;
  Image im(8, 4);
  im.Texel(3, 2)[0] = 7.0f;
  tex.levels = {{im}};
  WriteKtx2(dir / "flat.ktx2", tex);
  const Texture back = ReadKtx2(dir / "flat.ktx2");
  EXPECT_EQ(back.faceCount, 1);
  EXPECT_EQ(back.levels[0][0].Texel(3, 2)[0], 7.0f);
  EXPECT_EQ(RunTexcheck("ktx2_check.mjs", dir / "flat.ktx2").exitCode, 0);
}

void Truncate(const std::string& path, size_t keep) { std::filesystem::resize_file(path, keep); }

TEST(Ktx2, TruncatedAndHostileFilesFailWithTheFileName) {
  TempDir dir;
  const std::string path = dir / "t.ktx2";
  WriteKtx2(path, DirectionCube(PixelFormat::Rgba16f, 16, 1));
  Truncate(path, std::filesystem::file_size(path) - 100);
  try {
    ReadKtx2(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  // A header claiming 1,000,000² texels is refused before anything is allocated.
  WriteKtx2(path, DirectionCube(PixelFormat::Rgba16f, 16, 1));
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    const uint32_t huge = 1000000;
    f.seekp(20);
    f.write(reinterpret_cast<const char*>(&huge), 4);
    f.write(reinterpret_cast<const char*>(&huge), 4);
  }
  try {
    ReadKtx2(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("more than the limit of 134,217,728 (raise it with --max-pixels"), std::string::npos) << e.what();
  }
}

TEST(Dds, TruncatedFileFailsWithTheFileName) {
  TempDir dir;
  const std::string path = dir / "t.dds";
  WriteDds(path, DirectionCube(PixelFormat::Rgba16f, 16, 2));
  Truncate(path, 300);
  try {
    ReadDds(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace probebake

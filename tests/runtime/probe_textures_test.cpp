// The runtime's reader of the --ktx2 3-D probe textures against its probe-file reader: the example
// room baked with --ktx2 in two presets (3 of its 120 probes inside geometry, so A marks them) must
// give the probe file's coefficients texel for texel to half-float rounding and the probe file's
// irradiance and radiance at points inside and outside the box; broken textures fail with one
// line naming the file.
#include <gtest/gtest.h>
#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_textures.h>

#include <cstring>
#include <fstream>
#include <random>

#include "test_support.h"

namespace probebake {
namespace {

namespace rt = probebake::runtime;
using testing::Quote;
using testing::TempDir;

// Half floats keep 11 significant bits: 2^-11 relative, and an absolute floor for values near 0
// (the smallest normal half is 6e-5).
constexpr double kHalfRelative = 1.0 / 2048;

std::string BakeRoom(const TempDir& dir, const std::string& preset) {
  std::string json = dir / (preset + ".json");  // not const: the return moves it
  const auto r = testing::RunProbebake("probes " + Quote(testing::SourcePath("examples/room.gltf")) +
                                       " --grid -1.7,0.3,-2.2:1.7,2.7,2.2:5,4,6 --sky " + Quote(testing::SourcePath("examples/courtyard.exr")) +
                                       " --rays 32 --ktx2 -q --convention " + preset + " -o " + Quote(json));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return json;
}

TEST(RuntimeProbeTextures, AgreeWithTheProbeFile) {
  TempDir dir;
  for (const char* preset : {"raw", "ext-ibl"}) {
    const std::string json = BakeRoom(dir, preset);
    const rt::ProbeFile file = rt::ProbeFile::Read(json);
    const rt::ProbeTextures tex = rt::ProbeTextures::Read(json);
    ASSERT_TRUE(tex.HasSet(0));
    size_t invalid = 0;
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) {
          const size_t p = file.ProbeIndex(0, i, j, k);
          EXPECT_EQ(tex.Valid(0, i, j, k), file.Probes()[p].valid);
          invalid += !file.Probes()[p].valid;
          const rt::ShCoeffs a = tex.Stored(0, i, j, k), b = file.Stored(p);
          for (int c = 0; c < 9; ++c)
            for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(a.c[c][ch], b.c[c][ch], kHalfRelative * std::abs(b.c[c][ch]) + 1e-7) << preset << " " << p;
        }
    EXPECT_EQ(invalid, 3u) << preset;
    // Rounding each coefficient to half moves any convex blend of probes by at most 2^-11 of the
    // largest size that coefficient has over the grid: the bound of the test, per direction.
    rt::ShCoeffs largest;
    for (size_t p = 0; p < file.ProbeCount(); ++p)
      for (int c = 0; c < 9; ++c)
        for (int ch = 0; ch < 3; ++ch) largest.c[c][ch] = std::max(largest.c[c][ch], std::abs(file.Raw(p).c[c][ch]));
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> x(-2.2, 2.2), y(0.0, 3.0), z(-2.7, 2.7), u(-1, 1);
    for (int n = 0; n < 200; ++n) {
      const rt::Vec3 q{x(rng), y(rng), z(rng)};  // some outside the grid's box: clamped by both
      rt::Vec3 d{u(rng), u(rng), u(rng)};
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (double& v : d) v /= len;
      double basis[9];
      rt::ShBasis(d, 9, basis);
      const rt::Rgb e = file.Irradiance(0, q, d), eTex = tex.Irradiance(0, q, d);
      const rt::Rgb l = file.Radiance(0, q, d), lTex = tex.Radiance(0, q, d);
      for (int ch = 0; ch < 3; ++ch) {
        double eBound = 1e-6, lBound = 1e-6;
        for (int c = 0; c < 9; ++c) {
          eBound += kHalfRelative * rt::CosineLobeBand(rt::ShBandOf(c)) * largest.c[c][ch] * std::abs(basis[c]);
          lBound += kHalfRelative * largest.c[c][ch] * std::abs(basis[c]);
        }
        ASSERT_NEAR(eTex[ch], e[ch], eBound) << preset << " irradiance, point " << n;
        ASSERT_NEAR(lTex[ch], l[ch], lBound) << preset << " radiance, point " << n;
      }
    }
  }
}

TEST(RuntimeProbeTextures, BrokenTexturesFailWithOneLineNamingTheFile) {
  TempDir dir;
  const std::string json = BakeRoom(dir, "raw");
  const std::string tex0 = dir / "raw_0_sh0.ktx2", good = testing::FileText(tex0), goodJson = testing::FileText(json);
  uint64_t offset;
  std::memcpy(&offset, good.data() + 80, 8);
  auto halfAt = [&](uint64_t at, uint16_t h) {
    std::string b = good;
    std::memcpy(&b[at], &h, 2);
    return b;
  };
  auto u32At = [&](uint64_t at, uint32_t v) {
    std::string b = good;
    std::memcpy(&b[at], &v, 4);
    return b;
  };
  struct Case {
    const char* name;
    std::string texture, json;
    const char* message;
    bool namesTexture;
  };
  const std::string renamed = goodJson.substr(0, goodJson.find("raw_0_sh0.ktx2")) + "../raw_0_sh0.ktx2" +
                              goodJson.substr(goodJson.find("raw_0_sh0.ktx2") + std::string("raw_0_sh0.ktx2").size());
  const std::vector<Case> cases = {
      {"alpha", halfAt(offset + 6, 0x3800), goodJson, "not 1 (valid) or 0 (invalid)", true},      // A = 0.5
      {"validity", halfAt(offset + 6, 0x0000), goodJson, "mark probe (0, 0, 0) invalid", false},  // probe 0 is valid
      {"nan", halfAt(offset, 0x7E00), goodJson, "texel (0, 0, 0) is not a finite number", true},
      {"depth", u32At(28, 5), goodJson, "the grid has 5x4x6", true},
      {"truncated", good.substr(0, good.size() - 8), goodJson, "truncated", true},
      {"path", good, renamed, "not a file name beside it", false},
  };
  for (const Case& c : cases) {
    std::ofstream(tex0, std::ios::binary) << c.texture;
    std::ofstream(json, std::ios::binary) << c.json;
    try {
      (void)rt::ProbeTextures::Read(json);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const rt::Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.namesTexture ? tex0 : json), std::string::npos) << c.name << ": " << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace probebake

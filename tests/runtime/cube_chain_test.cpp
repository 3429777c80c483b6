// The runtime's roughness-chain reader against the baker: chains written by the built CLI in
// RGBA16F and RGBA32F are read by the runtime and by formats/ktx2.cpp; every texel must agree
// exactly, the roughness of each level must be the one the key/value data states, and sampling
// must pick the texel lib/sphere's DirectionToCube points at, blended linearly between levels.
#include <gtest/gtest.h>

#include <probebake/runtime/cube_chain.h>
#include <probebake/runtime/error.h>

#include <cstring>
#include <fstream>
#include <random>

#include "probebake/formats/ktx2.h"
#include "probebake/sphere/cube.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace rt = probebake::runtime;
using testing::Quote;
using testing::TempDir;

std::string Chain(const TempDir& dir, const std::string& name, const std::string& args) {
  std::string out = dir / name;  // not const: the return moves it
  const auto r = testing::RunProbebake("prefilter " + Quote(testing::SourcePath("examples/courtyard.exr")) + " -q -o " + Quote(out) + " " + args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return out;
}

TEST(RuntimeCubeChain, ReadsTheBakersChainTexelForTexel) {
  TempDir dir;
  for (const char* format : {"rgba16f", "rgba32f"}) {
    const std::string path = Chain(dir, std::string("c_") + format + ".ktx2", std::string("--size 16 --format ") + format);
    const rt::CubeChain chain = rt::CubeChain::Read(path);
    const Texture want = ReadKtx2(path);
    ASSERT_EQ(chain.Size(), 16);
    ASSERT_EQ(chain.Levels(), want.LevelCount());
    ASSERT_EQ(chain.Levels(), 3);  // 16, 8, 4: down to 4×4
    EXPECT_EQ(chain.IsHalf(), std::string(format) == "rgba16f");
    EXPECT_EQ(chain.KeyValues().at("probebake.roughness"), want.metadata.at("probebake.roughness"));
    for (int l = 0; l < chain.Levels(); ++l) {
      EXPECT_DOUBLE_EQ(chain.LevelRoughness(l), l / 2.0);
      EXPECT_DOUBLE_EQ(chain.RoughnessToLevel(l / 2.0), l);
      for (int f = 0; f < 6; ++f)
        for (int y = 0; y < chain.LevelSize(l); ++y)
          for (int x = 0; x < chain.LevelSize(l); ++x)
            for (int ch = 0; ch < 3; ++ch)
              ASSERT_EQ(chain.Texel(l, f, x, y)[ch], double(want.levels[l][f].Texel(x, y)[ch])) << format << " " << l << " " << f;
    }
    EXPECT_DOUBLE_EQ(chain.RoughnessToLevel(-1), 0);
    EXPECT_DOUBLE_EQ(chain.RoughnessToLevel(7), 2);
    EXPECT_DOUBLE_EQ(chain.RoughnessToLevel(0.25), 0.5);
    // Sampling: the nearest texel of DirectionToCube's face point, linear between levels.
    std::mt19937 rng(31);
    std::normal_distribution<double> n;
    for (int k = 0; k < 300; ++k) {
      const Vec3 d = glm::normalize(Vec3(n(rng), n(rng), n(rng)) + Vec3(1e-9, 0, 0));
      const CubeAddress a = DirectionToCube(d);
      const double roughness = std::uniform_real_distribution<double>(0, 1)(rng);
      const double level = roughness * 2;
      const int lo = std::min(int(level), 2), hi = std::min(lo + 1, 2);
      auto texel = [&](int l) {
        const int size = 16 >> l;
        const int x = std::clamp(int(a.s * size), 0, size - 1), y = std::clamp(int(a.t * size), 0, size - 1);
        return want.levels[l][int(a.face)].Texel(x, y);
      };
      const rt::Rgb got = chain.Sample({d.x, d.y, d.z}, roughness);
      for (int ch = 0; ch < 3; ++ch) {
        const double expect = texel(lo)[ch] + (level - lo) * (texel(hi)[ch] - texel(lo)[ch]);
        ASSERT_NEAR(got[ch], expect, 1e-6 * (1 + std::abs(expect))) << d << " r " << roughness;
      }
      const rt::CubeTexelPoint p = rt::DirectionToCubeFace({d.x, d.y, d.z});
      ASSERT_EQ(p.face, int(a.face));
      ASSERT_NEAR(p.s, a.s, 1e-12);
      ASSERT_NEAR(p.t, a.t, 1e-12);
    }
  }
}

TEST(RuntimeCubeChain, FaceAxesFollowTheConventionsTable) {
  // The face centres and the s/t directions of CONVENTIONS.md "Cube map".
  const rt::Vec3 centres[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const rt::CubeTexelPoint p = rt::DirectionToCubeFace(centres[f]);
    EXPECT_EQ(p.face, f);
    EXPECT_DOUBLE_EQ(p.s, 0.5);
    EXPECT_DOUBLE_EQ(p.t, 0.5);
  }
  // +X: s to the right is −z, t downward is −y; +Y: s is +x, t is +z.
  const rt::CubeTexelPoint px = rt::DirectionToCubeFace({1, -0.5, -0.5});
  EXPECT_DOUBLE_EQ(px.s, 0.75);
  EXPECT_DOUBLE_EQ(px.t, 0.75);
  const rt::CubeTexelPoint py = rt::DirectionToCubeFace({0.5, 1, 0.5});
  EXPECT_DOUBLE_EQ(py.s, 0.75);
  EXPECT_DOUBLE_EQ(py.t, 0.75);
}

TEST(RuntimeCubeChain, BrokenChainsFailWithOneLineNamingTheFile) {
  TempDir dir;
  const std::string good = testing::FileText(Chain(dir, "good.ktx2", "--size 8"));
  const std::string latlong = dir / "latlong.ktx2";
  ASSERT_EQ(
      testing::RunProbebake("convert " + Quote(testing::SourcePath("examples/courtyard.exr")) + " --to latlong --size 8 -q -o " + Quote(latlong))
          .exitCode,
      0);
  auto put = [](std::string bytes, size_t at, uint32_t v) {
    std::memcpy(&bytes[at], &v, 4);
    return bytes;
  };
  struct Case {
    const char* name;
    std::string bytes;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"truncated", good.substr(0, good.size() - 1), "truncated"},
      {"header", good.substr(0, 60), "not a KTX2 file"},
      {"format", put(good, 12, 37), "vkFormat"},
      {"typesize", put(good, 16, 4), "typeSize"},
      {"nonsquare", put(good, 24, 4), "square"},
      {"levels", put(good, 40, 9), "levelCount"},
      {"faces", put(good, 36, 1), "faceCount"},
      {"offset", put(good, 80, 4), "starts inside"},
      {"overlap", good.substr(0, 80 + 24) + good.substr(80, 8) + good.substr(80 + 32), "overlaps"},  // level 1 at level 0's offset
      {"latlong", testing::FileText(latlong), "faceCount"},
  };
  for (const Case& c : cases) {
    const std::string path = dir / (std::string(c.name) + ".ktx2");
    std::ofstream(path, std::ios::binary) << c.bytes;
    try {
      (void)rt::CubeChain::Read(path);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const rt::Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace probebake

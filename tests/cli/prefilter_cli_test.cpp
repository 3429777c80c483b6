// `probebake prefilter` as a user runs it: the chain as KTX2 and DDS checked by the independent
// readers (and a direction map through every level), EXR faces per level, the irradiance map, the
// DFG table, and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "probebake/formats/exr_file.h"
#include "probebake/formats/ktx2.h"
#include "probebake/sh/coeffs.h"
#include "probebake/sh/projection.h"
#include "probebake/sphere/env_map.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::Quote;
using testing::RunProbebake;
using testing::TempDir;

const std::string kPrefilterExample = testing::SourcePath("examples/courtyard.exr");

TEST(CliPrefilter, KtxAndDdsChainsPassTheIndependentReaders) {
  TempDir dir;
  const auto r = RunProbebake("prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "sky.ktx2") + " --size 64 --samples 32 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["levels"], 5);
  const auto k = testing::RunTexcheck("ktx2_check.mjs", dir / "sky.ktx2");
  EXPECT_EQ(k.exitCode, 0) << k.out;
  EXPECT_NE(k.out.find("probebake.roughness"), std::string::npos) << k.out;
  const Texture t = ReadKtx2(dir / "sky.ktx2");
  EXPECT_EQ(t.LevelCount(), 5);
  EXPECT_EQ(t.faceCount, 6);
  EXPECT_NE(t.metadata.at("probebake.roughness").find("r = k/4"), std::string::npos);
  ASSERT_EQ(RunProbebake("prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "sky.dds") + " --size 32 --samples 16 --format rgba32f -q")
                .exitCode,
            0);
  EXPECT_EQ(testing::RunTexcheck("dds_check.mjs", dir / "sky.dds").exitCode, 0);
  std::ifstream side(dir / "sky.dds.json");
  ASSERT_TRUE(side) << "no DDS sidecar";
  EXPECT_EQ(nlohmann::json::parse(side)["probebake.model"], "ggx");
}

TEST(CliPrefilter, DirectionMapThroughEveryLevelKeepsItsOrientation) {
  // A lat-long whose texels hold their own direction: at every level the lobe's mean direction
  // is still the texel's (the lobe is symmetric about it), so the chain passes --expect-dirs.
  TempDir dir;
  Image im(256, 128);
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 256; ++i) {
      const double phi = kTwoPi * ((i + 0.5) / 256 - 0.5), theta = kPi * (j + 0.5) / 128;
      float* t = im.Texel(i, j);
      t[0] = float(std::cos(phi) * std::sin(theta));
      t[1] = float(std::cos(theta));
      t[2] = float(std::sin(phi) * std::sin(theta));
    }
  ImageWriteOptions o;
  o.exrPixelType = ExrPixelType::Float;
  // Radiance cannot be negative: shift into [0, 1] (d·½ + ½) and check with the unorm encoding.
  for (size_t t = 0; t < im.TexelCount(); ++t)
    for (int c = 0; c < 3; ++c) im.Data()[4 * t + c] = 0.5f * im.Data()[4 * t + c] + 0.5f;
  WriteExr(dir / "dirs01.exr", im, o);
  ASSERT_EQ(RunProbebake("prefilter " + Quote(dir / "dirs01.exr") + " -o " + Quote(dir / "dirs.ktx2") + " --size 32 --samples 64 --format rgba32f -q")
                .exitCode,
            0);
  const auto check = testing::RunTexcheck("ktx2_check.mjs", dir / "dirs.ktx2", "--expect-dirs=10 --dir-encoding=unorm --dir-levels=all");
  EXPECT_EQ(check.exitCode, 0) << check.out;
}

TEST(CliPrefilter, ExrFacesIrradianceAndDfgTable) {
  TempDir dir;
  const auto r = RunProbebake("prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "sky.exr") + " --size 16 --samples 16 --irradiance " +
                              Quote(dir / "irr.exr") + " --irradiance-size 8 --brdf-lut " + Quote(dir / "lut.exr") + " --brdf-lut-size 16 -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (int k = 0; k < 3; ++k)
    for (const char* f : {"px", "nx", "py", "ny", "pz", "nz"})
      EXPECT_TRUE(fs::exists(dir / ("sky_L" + std::to_string(k) + "_" + f + ".exr"))) << k << f;
  EXPECT_FALSE(fs::exists(dir / "sky_L3_px.exr"));  // 16 → 4: three levels
  EXPECT_TRUE(fs::exists(dir / "irr_px.exr"));
  const auto lut = ReadExr(dir / "lut.exr");
  EXPECT_EQ(lut.image.Width(), 16);
  // A + B at n·v → 1, r → 0 is 1 (a smooth mirror reflects everything); energy is never gained.
  EXPECT_NEAR(lut.image.Texel(15, 0)[0] + lut.image.Texel(15, 0)[1], 1.0, 0.03);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      EXPECT_GE(lut.image.Texel(i, j)[1], 0.0f);
      EXPECT_LE(lut.image.Texel(i, j)[0] + lut.image.Texel(i, j)[1], 1.0f + 1e-3f) << i << " " << j;
    }
}

TEST(CliCapture, RoomCaptureAndItsChainPassTheReaders) {
  TempDir dir;
  const auto r = RunProbebake("capture " + Quote(testing::SourcePath("examples/room.gltf")) + " --bake " +
                              Quote(testing::SourcePath("examples/room_bake.json")) + " --at 0,1.5,0 --size 16 --samples 4 -o " +
                              Quote(dir / "cap.ktx2") + " --prefilter " + Quote(dir / "cap_ggx.ktx2") + " --prefilter-samples 16 -q");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(testing::RunTexcheck("ktx2_check.mjs", dir / "cap.ktx2").exitCode, 0);
  EXPECT_EQ(testing::RunTexcheck("ktx2_check.mjs", dir / "cap_ggx.ktx2").exitCode, 0);
  EXPECT_EQ(ReadKtx2(dir / "cap_ggx.ktx2").LevelCount(), 3);  // 16, 8, 4
  const auto bad = RunProbebake("capture " + Quote(testing::SourcePath("examples/room.gltf")) + " --at 0,1 -o " + Quote(dir / "x.ktx2"));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("--at 0,1: needs 3 comma-separated numbers"), std::string::npos) << bad.err;
}

TEST(CliPrefilter, DfgTableAsTwoChannelKtx2) {
  TempDir dir;
  for (const char* format : {"", " --format rgba32f"}) {
    const auto r = RunProbebake("prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "sky.ktx2") + " --size 8 --samples 4 --brdf-lut " +
                                Quote(dir / "dfg.ktx2") + " --brdf-lut-size 32 -q" + format);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto check = testing::RunTexcheck("ktx2_check.mjs", dir / "dfg.ktx2");
    EXPECT_EQ(check.exitCode, 0) << check.out;
    const Texture t = ReadKtx2(dir / "dfg.ktx2");
    EXPECT_EQ(t.format, *format ? PixelFormat::Rg32f : PixelFormat::Rg16f);
    EXPECT_EQ(t.width, 32);
    EXPECT_NEAR(t.levels[0][0].Texel(31, 0)[0] + t.levels[0][0].Texel(31, 0)[1], 1.0, 0.03);
  }
}

TEST(CliPrefilter, TheFileSaysWhichConvolutionMadeIt) {
  // The default convolution and the importance sampler name themselves in the KTX2 metadata.
  TempDir dir;
  ASSERT_EQ(RunProbebake("prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "conv.ktx2") + " --size 16 -q").exitCode, 0);
  ASSERT_EQ(RunProbebake("prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "samp.ktx2") + " --size 16 --samples 8 -q").exitCode, 0);
  EXPECT_NE(ReadKtx2(dir / "conv.ktx2").metadata.at("probebake.convolution").find("over a texel hierarchy, tolerance 0.004"), std::string::npos);
  EXPECT_NE(ReadKtx2(dir / "samp.ktx2").metadata.at("probebake.convolution").find("8 samples per texel, filtered importance sampling"),
            std::string::npos);
}

TEST(CliPrefilter, BadInput) {
  TempDir dir;
  struct Case {
    std::string args, expect;
    int exitCode;
  };
  const Case cases[] = {
      {"prefilter " + Quote(dir / "missing.exr") + " -o " + Quote(dir / "o.ktx2"), "missing.exr': no such file", 1},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.foo"), "o.foo': unknown extension", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "nope/o.ktx2"), "nope/o.ktx2': folder '", 1},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --model cook", "--model cook: unknown", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --size 2", "--size must be between 4 and 8192", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --levels 12 --size 64", "--levels 12 does not fit a 64 face", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --brdf-lut " + Quote(dir / "lut.png"),
       "the DFG table is written as .exr or .ktx2", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --gltf " + Quote(dir / "o.glb"), "--gltf writes a .gltf file", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --size 48 --gltf " + Quote(dir / "o.gltf"),
       "--gltf needs a power-of-two --size", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --tolerance 0", "--tolerance must be between 1e-6 and 1", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --unfiltered", "--unfiltered applies to --samples N", 2},
      {"prefilter " + Quote(kPrefilterExample) + " -o " + Quote(dir / "o.ktx2") + " --samples -3", "--samples must be between 1 and 1048576", 2},
  };
  for (const Case& c : cases) {
    const auto r = RunProbebake(c.args);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find("probebake prefilter: error:"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "o.ktx2"));
  EXPECT_FALSE(fs::exists(dir / "o.gltf"));
}

// A smooth map, L(d) = 1 + 0.6 x + 0.3 y − 0.4 z + 0.8 xy with green at half, and a 3000-nit spot
// of 4° radius around d_s = normalise(−1, 0.3, 1): the spot sets the light's intensity (RGBD holds
// 255) and makes the map lopsided, so any mirroring or turn of the frame moves E(n) by ~10 nits.
struct GltfFixture {
  EnvMap map = MakeEnvMap(Layout::LatLong, 512, 256);
  Vec3 spot = glm::normalize(Vec3{-1.0, 0.3, 1.0});
  static double Smooth(const Vec3& d) { return 1 + 0.6 * d.x + 0.3 * d.y - 0.4 * d.z + 0.8 * d.x * d.y; }
  GltfFixture() {
    Image& im = map.faces[0];
    for (int j = 0; j < im.Height(); ++j)
      for (int i = 0; i < im.Width(); ++i) {
        const Vec3 d = TexelPointToDirection(Layout::LatLong, im.Width(), im.Height(), {0, i + 0.5, j + 0.5});
        const double v = Smooth(d) + (glm::dot(d, spot) > std::cos(4.0 * kPi / 180) ? 3000.0 : 0.0);
        float* t = im.Texel(i, j);
        t[0] = t[2] = float(v);
        t[1] = float(0.5 * v);
      }
  }
  // E(n)/π through 9 coefficients in the glTF frame: what a consumer of the light must compute.
  ShRgb Irradiance9(const Vec3& n) const {
    const ShRgb e = EvaluateSh(RadianceToIrradiance(ProjectEnvMap(map, 9)), n);
    return {e[0] / kPi, e[1] / kPi, e[2] / kPi};
  }
};

TEST(CliPrefilter, GltfLightAsBabylonLoadsIt) {
  const std::string modules = PROBEBAKE_TEXCHECK_NODE_MODULES;
  ASSERT_TRUE(fs::exists(fs::path(modules) / "babylonjs-loaders")) << "Babylon.js is missing: run .ci/deps";
  TempDir dir;
  const GltfFixture f;
  ImageWriteOptions o;
  o.exrPixelType = ExrPixelType::Float;
  WriteExr(dir / "map.exr", f.map.faces[0], o);
  const auto r = RunProbebake("prefilter " + Quote(dir / "map.exr") + " -o " + Quote(dir / "map.ktx2") + " --size 64 --samples 64 --gltf " +
                              Quote(dir / "ibl.gltf") + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  const double intensity = report["gltf_intensity"];
  EXPECT_NEAR(intensity, 3000.0 / 255.0, 0.2) << "the spot must set the intensity (RGBD holds 255)";

  const std::vector<Vec3> normals = {
      {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, glm::normalize(Vec3{1, 1, 1}), glm::normalize(Vec3{-1, 0.2, -0.5}),
      f.spot};
  nlohmann::json in;
  for (const Vec3& n : normals) in["normals"].push_back({n.x, n.y, n.z});
  std::ofstream(dir / "normals.json") << in.dump();
  const auto b = testing::Run("node " + Quote(testing::SourcePath("tests/cli/babylon_ibl.cjs")) + " " + Quote(modules) + " " +
                              Quote(dir / "ibl.gltf") + " " + Quote(dir / "normals.json"));
  ASSERT_EQ(b.exitCode, 0) << b.err;
  const nlohmann::json out = nlohmann::json::parse(b.out.substr(b.out.find('{')));
  // Babylon's frame: its loader puts glTF (1, 2, 3) at (−1, 2, 3), the mirroring the light follows.
  EXPECT_EQ(out["probeWorld"], nlohmann::json({-1, 2, 3}));
  EXPECT_EQ(out["levels"], report["levels"]);
  EXPECT_EQ(out["size"], 64);
  EXPECT_DOUBLE_EQ(out["level"].get<double>(), intensity);
  for (size_t k = 0; k < normals.size(); ++k) {
    const ShRgb truth = f.Irradiance9(normals[k]);
    for (int ch = 0; ch < 3; ++ch) {
      // The coefficients, as Babylon's loader turns them into its polynomial, at the normal taken
      // into Babylon's world by the loader's own root transform.
      EXPECT_NEAR(out["loaderIrradiance"][k][ch].get<double>(), truth[ch], 2e-3 * std::abs(truth[ch]) + 1e-3) << k << " " << ch;
      // The faces, as Babylon projects them itself: the same, up to RGBD's 8 bits.
      EXPECT_NEAR(out["cubeIrradiance"][k][ch].get<double>(), truth[ch], 1e-2 * std::abs(truth[ch]) + 1e-2) << k << " " << ch;
    }
  }
  // What Babylon samples in each direction at level 0 (the mirror level): the map's radiance, to
  // RGBD's precision and a texel's step of the smooth part.
  for (size_t k = 0; k + 1 < normals.size(); ++k) {
    const double truth = GltfFixture::Smooth(normals[k]);
    EXPECT_NEAR(out["radiance"][k][0].get<double>(), truth, 0.04 * truth + 0.02) << k;
    EXPECT_NEAR(out["radiance"][k][1].get<double>(), 0.5 * truth, 0.04 * truth + 0.02) << k;
  }
  EXPECT_GT(out["radiance"][normals.size() - 1][0].get<double>(), 1000.0) << "the spot, where it is";
}

}  // namespace
}  // namespace probebake

// The resampler: what must hold for any input (constants, energy, determinism, fast path =
// reference), and how accurate it is on real HDRIs.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "formats/env_map_file.h"
#include "image/sanitize.h"
#include "resample/resample.h"
#include "sphere/sampler.h"
#include "test_support.h"

namespace probebake {
namespace {

struct Shape {
  Layout layout;
  int width, height;
};
const Shape kShapes[] = {{Layout::LatLong, 128, 64}, {Layout::Cube, 32, 32}, {Layout::MirrorBall, 96, 96},
                         {Layout::Angular, 96, 96},  {Layout::Octahedral, 64, 64}};

EnvMap Fill(Layout layout, int w, int h, double (*f)(const Vec3&)) {
  EnvMap map = MakeEnvMap(layout, w, h);
  for (int face = 0; face < map.FaceCount(); ++face)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double v = f(TexelPointToDirection(layout, w, h, {face, i + 0.5, j + 0.5}));
        float* t = map.faces[face].Texel(i, j);
        t[0] = float(v);
        t[1] = float(2 * v);
        t[2] = float(0.5 * v);
      }
  return map;
}

double Smooth(const Vec3& d) { return 1.0 + 0.6 * d.x + 0.3 * d.y * d.z - 0.2 * d.y + 0.25 * d.z * d.z; }

// Solid-angle-weighted relative RMS difference of two maps of one shape, channel R.
double RelativeRms(const EnvMap& a, const EnvMap& b) {
  const SolidAngleTable omega(a.layout, a.Width(), a.Height());
  double num = 0, den = 0;
  for (int f = 0; f < a.FaceCount(); ++f)
    for (int j = 0; j < a.Height(); ++j)
      for (int i = 0; i < a.Width(); ++i) {
        if (!TexelInDomain(a.layout, a.Width(), a.Height(), i, j)) continue;
        const double w = omega.At(f, i, j);
        for (int c = 0; c < 3; ++c) {
          const double x = a.faces[f].Texel(i, j)[c], y = b.faces[f].Texel(i, j)[c];
          num += w * (x - y) * (x - y);
          den += w * x * x;
        }
      }
  return std::sqrt(num / den);
}

TEST(Resample, ConstantStaysConstantBetweenEveryPairOfLayouts) {
  // ∫_T c dω / ∫_T dω = c for every texel T: any weighting mistake shows here.
  for (const Shape& in : kShapes)
    for (const Shape& out : kShapes) {
      const EnvMap src = Fill(in.layout, in.width, in.height, [](const Vec3&) { return 3.0; });
      const EnvMap dst = Resample(src, out.layout, out.width, out.height);
      for (int f = 0; f < dst.FaceCount(); ++f)
        for (size_t t = 0; t < dst.faces[f].TexelCount(); ++t)
          ASSERT_NEAR(dst.faces[f].Data()[4 * t], 3.0f, 3e-6f) << LayoutName(in.layout) << " -> " << LayoutName(out.layout);
    }
}

TEST(Resample, ConservesTheSolidAngleIntegral) {
  // ∫ L dω of a smooth map, through every pair of layouts, changes by less than 0.1% (the
  // issue's bound). Most pairs are near 1e-5; sources with a disc are worst (~3e-4 at 96²),
  // because their rim texels stand for large, strongly curved areas.
  for (const Shape& in : kShapes)
    for (const Shape& out : kShapes) {
      const EnvMap src = Fill(in.layout, in.width, in.height, Smooth);
      const EnvMap dst = Resample(src, out.layout, out.width, out.height);
      const ChannelIntegral a = IntegrateSphere(src), b = IntegrateSphere(dst);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(b.rgb[c] / a.rgb[c], 1.0, 1e-3) << LayoutName(in.layout) << " -> " << LayoutName(out.layout) << " channel " << c;
    }
}

TEST(Resample, FastPathMatchesTheExactNodeReference) {
  // The fast path interpolates node positions between texel corners; the reference maps every
  // node exactly. On a detailed (noisy) map they must agree far below the filter's own error.
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.1f, 4.0f);
  for (const Shape& in : kShapes) {
    EnvMap src = MakeEnvMap(in.layout, in.width * 4, in.height * 4);
    for (auto& face : src.faces)
      for (size_t t = 0; t < face.TexelCount(); ++t)
        for (int c = 0; c < 3; ++c) face.Data()[4 * t + c] = u(rng);
    for (const Shape& out : kShapes) {
      ResampleOptions exact;
      exact.exactNodes = true;
      const EnvMap fast = Resample(src, out.layout, out.width, out.height);
      const EnvMap ref = Resample(src, out.layout, out.width, out.height, exact);
      ResampleOptions finer = exact;
      finer.nodesPerInputTexel = 4.0;
      const EnvMap best = Resample(src, out.layout, out.width, out.height, finer);
      const double rms = RelativeRms(ref, fast), quadrature = RelativeRms(best, ref);
      std::printf("[figure] fast vs exact %s -> %s: %.2e (exact at 2 vs 4 nodes per texel: %.2e)\n", LayoutName(in.layout),
                  LayoutName(out.layout), rms, quadrature);
      // White noise at 4× the output's resolution is the worst case for interpolated node
      // positions: every 1e-3-texel shift changes values. The deviation stays below 1% RMS,
      // the same order as the quadrature's own change from 2 to 4 nodes per input texel.
      EXPECT_LT(rms, 1e-2) << LayoutName(in.layout) << " -> " << LayoutName(out.layout);
    }
  }
}

TEST(Resample, BitIdenticalForAnyThreadCount) {
  const EnvMap src = Fill(Layout::LatLong, 256, 128, Smooth);
  EnvMap one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = Resample(src, Layout::Cube, 64, 64);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = Resample(src, Layout::Cube, 64, 64);
  }
  for (int f = 0; f < 6; ++f)
    ASSERT_EQ(std::memcmp(one.faces[f].Data(), two.faces[f].Data(), one.faces[f].TexelCount() * 16), 0) << "face " << f;
}

// ---- Real HDRIs: round trips through each layout, error and energy drift asserted ------------
//
// Bounds, and why: a round trip at matched texel counts loses what the intermediate layout
// cannot hold (its texels are up to 5× larger in places: cube corners vs centres, the mirror
// ball's rim) and blurs by the bilinear reconstruction twice. On the studio and courtyard maps
// that is a few percent RMS; the sunset's sun (2000 nits in a few texels) dominates its RMS.
// Energy drift is bounded by the 0.1%.
struct RoundTrip {
  Layout via;
  int size;           // of the intermediate
  double maxRms;      // relative RMS, solid-angle weighted, for the studio and courtyard maps
  double maxRmsSun;   // for sunset.exr, whose 6500-nit one-texel sun dominates any RMS
};

std::vector<std::string> HdriFiles() {
  std::vector<std::string> files = {testing::SourcePath("examples/courtyard.exr")};
  for (const char* name : {"studio.exr", "sunset.exr"})
    if (std::filesystem::exists(testing::SharedPath(std::string("data/") + name)))
      files.push_back(testing::SharedPath(std::string("data/") + name));
  return files;
}

TEST(ResampleAccuracy, RealHdriRoundTrips) {
  // Measured: cube 0.10 / 0.14 / 0.58, mirror ball 0.12 / 0.13 / 0.47, angular 0.09 / 0.13 / 0.57
  // (courtyard / studio / sunset). Most of it is the blur of two footprint filters in a row; the
  // same-size lat-long → lat-long step alone blurs courtyard by 0.058 (see the README).
  const RoundTrip trips[] = {{Layout::Cube, 256, 0.16, 0.65}, {Layout::MirrorBall, 1024, 0.16, 0.55},
                             {Layout::Angular, 1024, 0.16, 0.65}};
  for (const std::string& file : HdriFiles()) {
    LoadedEnvMap in = ReadEnvMap(file);
    for (Image& f : in.map.faces) ReplaceBadTexels(f);
    const ChannelIntegral e0 = IntegrateSphere(in.map);
    // The blur floor: one footprint filter at the same size and layout.
    const double floorRms = RelativeRms(in.map, Resample(in.map, Layout::LatLong, in.map.Width(), in.map.Height()));
    std::printf("[figure] %s latlong -> latlong (same size): relative RMS %.4f\n", std::filesystem::path(file).filename().c_str(), floorRms);
    EXPECT_LT(floorRms, file.find("sunset") != std::string::npos ? 0.4 : 0.1) << file;
    for (const RoundTrip& trip : trips) {
      const EnvMap mid = Resample(in.map, trip.via, trip.size, trip.size);
      const EnvMap back = Resample(mid, Layout::LatLong, in.map.Width(), in.map.Height());
      const double rms = RelativeRms(in.map, back);
      const ChannelIntegral e1 = IntegrateSphere(mid), e2 = IntegrateSphere(back);
      double drift = 0;
      for (int c = 0; c < 3; ++c) drift = std::max({drift, std::abs(e1.rgb[c] / e0.rgb[c] - 1), std::abs(e2.rgb[c] / e0.rgb[c] - 1)});
      std::printf("[figure] %s latlong -> %s %d -> latlong: relative RMS %.4f, max energy drift %.2e\n",
                  std::filesystem::path(file).filename().c_str(), LayoutName(trip.via), trip.size, rms, drift);
      EXPECT_LT(drift, 1e-3) << file << " via " << LayoutName(trip.via);
      const bool sun = file.find("sunset") != std::string::npos;
      EXPECT_LT(rms, sun ? trip.maxRmsSun : trip.maxRms) << file << " via " << LayoutName(trip.via);
    }
  }
}

// Where single-tap resampling fails: a cube made with one bilinear tap per texel (what cmft and
// the glTF IBL Sampler do) against the footprint integral with 8 nodes per input texel as the
// reference. Ours must stay within 3% RMS of the reference and 4× closer than one tap, and keep
// the energy within 0.1% where one tap loses more than 0.5% at 64².
TEST(ResampleAccuracy, FootprintFilterAgainstOneTapAndReference) {
  for (const std::string& file : HdriFiles()) {
    LoadedEnvMap in = ReadEnvMap(file);
    for (Image& f : in.map.faces) ReplaceBadTexels(f);
    const ChannelIntegral e0 = IntegrateSphere(in.map);
    for (int n : {64, 256}) {
      ResampleOptions reference, oneTap;
      reference.nodesPerInputTexel = 8.0;
      oneTap.maxNodesPerAxis = 1;
      oneTap.prereduce = false;
      const EnvMap ref = Resample(in.map, Layout::Cube, n, n, reference);
      const EnvMap ours = Resample(in.map, Layout::Cube, n, n);
      const EnvMap tap = Resample(in.map, Layout::Cube, n, n, oneTap);
      const double rmsOurs = RelativeRms(ref, ours), rmsTap = RelativeRms(ref, tap);
      double driftOurs = 0, driftTap = 0;
      const ChannelIntegral eo = IntegrateSphere(ours), et = IntegrateSphere(tap);
      for (int c = 0; c < 3; ++c) {
        driftOurs = std::max(driftOurs, std::abs(eo.rgb[c] / e0.rgb[c] - 1));
        driftTap = std::max(driftTap, std::abs(et.rgb[c] / e0.rgb[c] - 1));
      }
      std::printf("[figure] %s latlong -> cube %d: RMS vs reference %.4f (one tap %.4f), energy drift %.1e (one tap %.1e)\n",
                  std::filesystem::path(file).filename().c_str(), n, rmsOurs, rmsTap, driftOurs, driftTap);
      EXPECT_LT(rmsOurs, 0.03) << file << " " << n;
      EXPECT_LT(4 * rmsOurs, rmsTap) << file << " " << n;
      EXPECT_LT(driftOurs, 1e-3) << file << " " << n;
      if (n == 64) {
        EXPECT_GT(driftTap, 5e-3) << file;  // the failure the footprint filter exists for
      }
    }
  }
}

}  // namespace
}  // namespace probebake

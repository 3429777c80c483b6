// The resampler: what must hold for any input (constants, energy, determinism, fast path =
// reference), and how accurate it is on real HDRIs.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "bake/jobs/convert_job.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/resample/resample.h"
#include "probebake/sphere/sampler_detail.h"
#include "test_support.h"

namespace probebake {
namespace {

struct Shape {
  Layout layout;
  int width, height;
};
const Shape kShapes[] = {
    {Layout::LatLong, 128, 64}, {Layout::Cube, 32, 32}, {Layout::MirrorBall, 96, 96}, {Layout::Angular, 96, 96}, {Layout::Octahedral, 64, 64}};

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
  // ∫_T c dω / ∫_T dω = c for every texel T: any weighting mistake shows here. The exact
  // footprint mean of a constant is c times the share of the footprint that the input texels'
  // outlines cover, which their chords leave within ~1e-5 (ResampleOptions::edgeTolerance); at a
  // disc's rim (−Z, where the map is singular and the chords are coarser) within ~0.2%.
  for (const Shape& in : kShapes)
    for (const Shape& out : kShapes) {
      const EnvMap src = Fill(in.layout, in.width, in.height, [](const Vec3&) { return 3.0; });
      const EnvMap dst = Resample(src, out.layout, out.width, out.height);
      for (int f = 0; f < dst.FaceCount(); ++f)
        for (size_t t = 0; t < dst.faces[f].TexelCount(); ++t)
          ASSERT_NEAR(dst.faces[f].Data()[4 * t], 3.0f, IsDiscLayout(in.layout) || IsDiscLayout(out.layout) ? 1e-2f : 3e-5f)
              << LayoutName(in.layout) << " -> " << LayoutName(out.layout);
    }
}

TEST(Resample, ConservesTheSolidAngleIntegral) {
  // ∫ L dω of a smooth map through every pair of layouts. With the exact footprint mean everywhere
  // (exactAbove = 0) the energy is conserved by construction, to rounding. At the defaults the
  // texels more than 4× finer than the input (here the disc outputs' centres and the cube's
  // corners from the 32² cube) are bilinear, which moves the integral by up to ~3e-4.
  ResampleOptions everywhere;
  everywhere.exactAbove = 0.0;
  for (const Shape& in : kShapes)
    for (const Shape& out : kShapes) {
      const EnvMap src = Fill(in.layout, in.width, in.height, Smooth);
      const ChannelIntegral a = IntegrateSphere(src);
      const ChannelIntegral exact = IntegrateSphere(Resample(src, out.layout, out.width, out.height, everywhere));
      const ChannelIntegral defaults = IntegrateSphere(Resample(src, out.layout, out.width, out.height));
      std::printf("[figure] smooth map %s -> %s: energy drift %.1e exact everywhere, %.1e at the defaults\n", LayoutName(in.layout),
                  LayoutName(out.layout), exact.rgb[0] / a.rgb[0] - 1, defaults.rgb[0] / a.rgb[0] - 1);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(exact.rgb[c] / a.rgb[c], 1.0, 1e-6) << LayoutName(in.layout) << " -> " << LayoutName(out.layout) << " channel " << c;
        EXPECT_NEAR(defaults.rgb[c] / a.rgb[c], 1.0, 1e-3) << LayoutName(in.layout) << " -> " << LayoutName(out.layout) << " channel " << c;
      }
    }
}

TEST(Resample, SameShapeReturnsTheInputAndHalvingIsTheSolidAngleWeightedMean) {
  // Texels of one grid overlap only themselves: the exact footprint mean is the texel itself
  // (negative values included), and a halving in the same layout is the Ω-weighted 2×2 mean.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 4.0f);
  for (const Shape& shape : {kShapes[0], kShapes[1], kShapes[4]}) {
    EnvMap src = MakeEnvMap(shape.layout, shape.width, shape.height);
    for (auto& face : src.faces)
      for (size_t t = 0; t < face.TexelCount(); ++t)
        for (int c = 0; c < 3; ++c) face.Data()[4 * t + c] = u(rng);
    const EnvMap same = Resample(src, shape.layout, shape.width, shape.height);
    for (int f = 0; f < src.FaceCount(); ++f)
      for (size_t t = 0; t < src.faces[f].TexelCount(); ++t)
        for (int c = 0; c < 3; ++c) {
          const float a = src.faces[f].Data()[4 * t + c], b = same.faces[f].Data()[4 * t + c];
          ASSERT_NEAR(b, a, 2e-6f * (1.0f + std::abs(a))) << LayoutName(shape.layout) << " texel " << t;
        }
    const EnvMap half = Resample(src, shape.layout, shape.width / 2, shape.height / 2);
    const SolidAngleTable omega(shape.layout, shape.width, shape.height);
    for (int f = 0; f < src.FaceCount(); ++f)
      for (int y = 0; y < shape.height / 2; ++y)
        for (int x = 0; x < shape.width / 2; ++x)
          for (int c = 0; c < 3; ++c) {
            double sum = 0, weight = 0;
            for (int dy = 0; dy < 2; ++dy)
              for (int dx = 0; dx < 2; ++dx) {
                const double w = omega.At(f, 2 * x + dx, 2 * y + dy);
                sum += w * src.faces[f].Texel(2 * x + dx, 2 * y + dy)[c];
                weight += w;
              }
            ASSERT_NEAR(half.faces[f].Texel(x, y)[c], sum / weight, 2e-6 * (1.0 + std::abs(sum / weight))) << LayoutName(shape.layout);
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
  for (int f = 0; f < 6; ++f) ASSERT_EQ(std::memcmp(one.faces[f].Data(), two.faces[f].Data(), one.faces[f].TexelCount() * 16), 0) << "face " << f;
}

// ---- The real corpus at the default size: energy drift per conversion and round-trip error ----
//
// `probebake convert map.exr -o cube.ktx2` keeps the texel count (bake/jobs/convert_job.h): a
// 1024×512 map gives a 256² cube, a 512×256 one a 128² cube. Every cube texel there is at least a
// quarter of a lat-long texel, so the cube is the exact footprint mean and the energy drift is
// rounding. Back to the lat-long, the polar rows are finer than the cube's texels (magnified,
// bilinear), and move the integral a little. The round trip's RMS is what the cube cannot hold
// (its texels are up to 5× larger than the lat-long's near the equator) plus the bilinear blur of
// the magnified rows. Figures: the README's "Accuracy".
double MaxDrift(const ChannelIntegral& a, const ChannelIntegral& b) {
  double drift = 0;
  for (int c = 0; c < 3; ++c) drift = std::max(drift, std::abs(b.rgb[c] / a.rgb[c] - 1));
  return drift;
}

std::pair<double, double> MedianAndWorst(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.back()};
}

TEST(ResampleAccuracy, CorpusThroughTheDefaultCube) {
  std::vector<double> there, back, rms;
  for (const testing::CorpusMap& m : testing::CorpusMaps()) {
    const EnvMap map = testing::ReadCorpusMap(m);
    const int size = DefaultOutputSize(map, Layout::Cube);
    const EnvMap cube = Resample(map, Layout::Cube, size, size);
    const ChannelIntegral e0 = IntegrateSphere(map), e1 = IntegrateSphere(cube);
    there.push_back(MaxDrift(e0, e1));
    std::printf("[figure] %s %dx%d -> cube %d: energy drift %.1e\n", m.name.c_str(), map.Width(), map.Height(), size, there.back());
    EXPECT_LT(there.back(), 1e-6) << m.name;
    // The way back for the case only, a one-texel sun through a 256² cube (each way back
    // costs about a second: tests/bench/convert_ab.sh times it).
    if (m.name != "sun30k") continue;
    const EnvMap home = Resample(cube, Layout::LatLong, map.Width(), map.Height());
    back.push_back(MaxDrift(e1, IntegrateSphere(home)));
    rms.push_back(RelativeRms(map, home));
    std::printf("[figure] %s cube %d -> latlong %dx%d: energy drift %.1e; round-trip relative RMS %.4f\n", m.name.c_str(), size, map.Width(),
                map.Height(), back.back(), rms.back());
    EXPECT_LT(back.back(), 2e-3) << m.name;
    EXPECT_LT(rms.back(), 0.8) << m.name;
  }
  const auto [t50, tmax] = MedianAndWorst(there);
  const auto [b50, bmax] = MedianAndWorst(back);
  const auto [r50, rmax] = MedianAndWorst(rms);
  std::printf(
      "[figure] corpus, %zu maps, latlong -> cube (default size): energy drift median %.1e worst %.1e; %zu maps back to latlong: "
      "energy drift median %.1e worst %.1e, round-trip relative RMS median %.3f worst %.3f\n",
      there.size(), t50, tmax, back.size(), b50, bmax, r50, rmax);
}

// --quality fast: bilinear taps only. Against the exact footprint mean on every corpus map, at the
// default size (one tap a texel almost everywhere) and at a 16² cube (a strong reduction, where the
// k × k taps must average what a texel covers: one tap would alias). The same bits for 1 and 2
// threads.
TEST(ResampleFast, CorpusNearTheExactMean) {
  ResampleOptions fast;
  fast.quality = ResampleQuality::Fast;
  std::vector<double> atDefault, reduced;
  for (const testing::CorpusMap& m : testing::CorpusMaps()) {
    const EnvMap map = testing::ReadCorpusMap(m);
    for (const int size : {DefaultOutputSize(map, Layout::Cube), 16}) {
      const EnvMap exact = Resample(map, Layout::Cube, size, size);
      const EnvMap quick = Resample(map, Layout::Cube, size, size, fast);
      const double rms = RelativeRms(exact, quick);
      const double drift = MaxDrift(IntegrateSphere(exact), IntegrateSphere(quick));
      std::printf("[figure] %s %dx%d -> cube %d, fast: relative RMS vs exact %.4f, energy drift %.1e\n", m.name.c_str(), map.Width(), map.Height(),
                  size, rms, drift);
      (size == 16 ? reduced : atDefault).push_back(rms);
      EXPECT_GT(rms, 0.0) << m.name;                                      // taps, not the exact path
      EXPECT_LT(rms, size == 16 ? 0.15 : 0.25) << m.name << " " << size;  // worst: 0.075, 0.19 (sky)
      EXPECT_LT(drift, 0.05) << m.name << " " << size;
    }
  }
  const auto [d50, dmax] = MedianAndWorst(atDefault);
  const auto [r50, rmax] = MedianAndWorst(reduced);
  std::printf("[figure] corpus, %zu maps, fast against exact: default cube relative RMS median %.4f worst %.4f; 16² cube median %.4f worst %.4f\n",
              atDefault.size(), d50, dmax, r50, rmax);
  const EnvMap map = testing::ReadCorpusMap(testing::CorpusMaps().front());
  EnvMap one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = Resample(map, Layout::Octahedral, 64, 64, fast);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = Resample(map, Layout::Octahedral, 64, 64, fast);
  }
  EXPECT_EQ(std::memcmp(one.faces[0].Data(), two.faces[0].Data(), one.faces[0].TexelCount() * 4 * sizeof(float)), 0);
}

// Near the poles a cube texel covers one or two lat-long rows but many columns: the fast taps
// read the longitude-averaged levels there (LongitudeLevels in resample.cpp). Columns alternating
// between 0 and 2 (every row's mean 1, the exact footprint mean about 1 there) give 1 within
// rounding in every ±Y texel within ~6° of a pole (sin θ < 0.1: every texel there reads a level);
// taps on the map itself, k² of them across hundreds of columns, alias such stripes (off by up to
// 0.59 at 256², 0.05 at 64², measured with the levels turned off). (Farther out a texel is about a source texel's size and one bilinear tap
// cannot average two columns: any tap filter aliases there.)
TEST(ResampleFast, PolarColumnsAveragedNotAliased) {
  EnvMap stripes = MakeEnvMap(Layout::LatLong, 1024, 512);
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 1024; ++i) {
      float* t = stripes.faces[0].Texel(i, j);
      t[0] = t[1] = t[2] = (i % 2 == 0) ? 2.0f : 0.0f;
    }
  ResampleOptions fast;
  fast.quality = ResampleQuality::Fast;
  for (const int size : {256, 64}) {
    const EnvMap cube = Resample(stripes, Layout::Cube, size, size, fast);
    double worst = 0.0;
    int texels = 0;
    for (const CubeFace face : {CubeFace::PosY, CubeFace::NegY})
      for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
          const Vec3 d = glm::normalize(CubeToDirection(face, (i + 0.5) / size, (j + 0.5) / size));
          if (std::sqrt(d.x * d.x + d.z * d.z) >= 0.1) continue;
          worst = std::max(worst, std::abs(cube.faces[size_t(face)].Texel(i, j)[0] - 1.0));
          ++texels;
        }
    std::printf("[figure] alternating columns -> fast cube %d: worst |texel - 1| over the %d polar texels %.2e\n", size, texels, worst);
    EXPECT_GT(texels, 0);
    EXPECT_LT(worst, 1e-4) << size;
  }
}

}  // namespace
}  // namespace probebake

// The runtime's probe-file reader against the baker: files written by formats/probe_file.cpp (every
// preset and coefficient count, grids with invalid probes, a point list) and by the built CLI are
// read back; the coefficients, the trilinear sampling and the radiance and irradiance are compared
// with lib/sh's evaluation of the bake's own double coefficients to 1e-6 relative; and broken
// files fail with one line naming the file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_file.h>

#include <cstring>
#include <functional>
#include <fstream>
#include <random>

#include "probebake/transport/probe_set.h"
#include "probebake/formats/probe_file.h"
#include "probebake/sh/coeffs.h"
#include "probebake/sh/convention.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace rt = probebake::runtime;
using testing::Quote;
using testing::TempDir;

constexpr ShConvention kProbeFilePresets[] = {ShConvention::Raw,   ShConvention::Three,   ShConvention::Filament, ShConvention::Unity,
                                              ShConvention::Godot, ShConvention::Babylon, ShConvention::ExtIbl};

// 1e-6 of the coefficients' size: float32 storage alone is 6e-8 relative per coefficient.
double Tolerance(const ShCoeffs& sh) {
  double s = 0;
  for (int i = 0; i < sh.count; ++i)
    for (double v : sh.c[i]) s += std::abs(v);
  return 1e-6 * std::max(s, 1e-3);
}

// The documented rule, built on lib's ProbeSet (its own lattice positions): per axis the two
// lattice positions around the clamped point, trilinear weights, invalid probes weighted out and
// the rest renormalised, all-invalid cells taken as they are.
ShCoeffs ReferenceSample(const ProbeSet& set, const std::vector<BakedProbe>& probes, const Vec3& p) {
  int lo[3], hi[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const int n = set.counts[a];
    lo[a] = hi[a] = 0;
    f[a] = 0;
    if (n == 1) continue;
    auto at = [&](int k) {
      size_t ijk[3] = {0, 0, 0};
      ijk[a] = size_t(k);
      return set.Position(ijk[0] + set.counts[0] * (ijk[1] + set.counts[1] * ijk[2]))[a];
    };
    const double q = std::clamp(p[a], at(0), at(n - 1));
    int k = 0;
    while (k < n - 2 && q > at(k + 1)) ++k;
    lo[a] = k;
    hi[a] = k + 1;
    f[a] = (q - at(k)) / (at(k + 1) - at(k));
  }
  ShCoeffs sum, all;
  sum.count = all.count = probes[0].sh.count;
  double validWeight = 0;
  for (int c = 0; c < 8; ++c) {
    const int i = c & 1 ? hi[0] : lo[0], j = c & 2 ? hi[1] : lo[1], k = c & 4 ? hi[2] : lo[2];
    const double w = (c & 1 ? f[0] : 1 - f[0]) * (c & 2 ? f[1] : 1 - f[1]) * (c & 4 ? f[2] : 1 - f[2]);
    const BakedProbe& b = probes[size_t(i) + set.counts[0] * (size_t(j) + set.counts[1] * size_t(k))];
    for (int n = 0; n < sum.count; ++n)
      for (int ch = 0; ch < 3; ++ch) {
        all.c[n][ch] += w * b.sh.c[n][ch];
        if (b.valid) sum.c[n][ch] += w * b.sh.c[n][ch];
      }
    if (b.valid) validWeight += w;
  }
  if (validWeight == 0) return all;
  for (int n = 0; n < sum.count; ++n)
    for (double& v : sum.c[n]) v /= validWeight;
  return sum;
}

struct BakedSets {
  std::vector<ProbeSet> sets;
  ProbeBakeResult result;
};

// Three sets: a 4×1×3 grid with three invalid probes, a 2×2×2 grid of invalid probes only (filled,
// as the bake does, by their neighbours' mean: here a constant), and a list of 4 points, one invalid.
BakedSets MakeBake(int coeffs, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2, 2);
  BakedSets b;
  b.sets.push_back(ProbeSet::Grid({-1, 0.5, -2}, {2, 0.5, 1}, {4, 1, 3}));
  b.sets.back().name = "hall";
  b.sets.push_back(ProbeSet::Grid({5, 0, 0}, {6, 1, 2}, {2, 2, 2}));
  b.sets.push_back(ProbeSet::Points({{0, 3, 0}, {1, 3, 0}, {0, 3, 1}, {4, 4, 4}}));
  b.sets.back().name = "spots";
  for (size_t s = 0; s < b.sets.size(); ++s) {
    b.result.sets.emplace_back();
    for (size_t k = 0; k < b.sets[s].Count(); ++k) {
      BakedProbe p;
      p.position = p.requested = b.sets[s].Position(k);
      p.sh.count = coeffs;
      for (int i = 0; i < coeffs; ++i)
        for (double& v : p.sh.c[i]) v = u(rng) / (1 + i);
      p.valid = !((s == 0 && (k == 1 || k == 6 || k == 11)) || s == 1 || (s == 2 && k == 1));
      p.filled = !p.valid;
      p.backFaceFraction = p.valid ? 0.0 : 0.6;
      p.rays = 64;
      b.result.sets.back().push_back(p);
    }
  }
  return b;
}

std::vector<Vec3> SamplePoints(const ProbeSet& set, std::mt19937& rng) {
  std::vector<Vec3> points;
  for (size_t k = 0; k < set.Count(); ++k) points.push_back(set.Position(k));  // on the probes
  std::uniform_real_distribution<double> u(-0.3, 1.3);                         // inside and outside the box
  for (int k = 0; k < 40; ++k) points.push_back(set.min + Vec3(u(rng), u(rng), u(rng)) * (set.max - set.min) + Vec3(0, u(rng) - 0.5, 0));
  return points;
}

Vec3 RandomProbeDirection(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(Vec3(n(rng), n(rng), n(rng)) + Vec3(1e-9, 0, 0));
}

rt::Vec3 R(const Vec3& v) { return {v.x, v.y, v.z}; }

void ExpectSame(const rt::ShCoeffs& got, const ShCoeffs& want, int kept, const std::string& what) {
  const double tol = Tolerance(want);
  for (int i = 0; i < want.count; ++i)
    for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(got.c[i][ch], i < kept ? want.c[i][ch] : 0.0, tol) << what << " coefficient " << i;
}

TEST(RuntimeProbeFile, ReadsWhatTheBakerWritesInEveryPresetAndCount) {
  std::mt19937 rng(21);
  TempDir dir;
  for (int coeffs : {4, 9, 16})
    for (ShConvention preset : kProbeFilePresets) {
      const BakedSets bake = MakeBake(coeffs, rng);
      const std::string path = dir / ("p" + std::to_string(coeffs) + ShConventionName(preset) + ".json");
      ProbeFileContents contents;
      contents.sets = bake.sets;
      contents.result = &bake.result;
      contents.coeffs = coeffs;
      contents.convention = preset;
      WriteProbeFiles(path, contents);
      const rt::ProbeFile file = rt::ProbeFile::Read(path);
      const std::string what = std::string(ShConventionName(preset)) + " " + std::to_string(coeffs);
      ASSERT_EQ(file.Coeffs(), coeffs);
      ASSERT_STREQ(rt::ConventionName(file.Convention()), ShConventionName(preset));
      ASSERT_EQ(file.Sets().size(), 3u);
      ASSERT_EQ(file.ProbeCount(), 12u + 8u + 4u);
      const int kept = rt::RecoverableCoeffs(coeffs, file.Convention());
      size_t index = 0;
      for (size_t s = 0; s < bake.sets.size(); ++s) {
        const ProbeSet& set = bake.sets[s];
        const rt::ProbeSetInfo& info = file.Sets()[s];
        EXPECT_EQ(info.name, set.name);
        EXPECT_EQ(info.first, index);
        EXPECT_EQ(info.count, set.Count());
        EXPECT_EQ(info.kind == rt::ProbeSetInfo::Kind::Grid, set.kind == ProbeSet::Kind::Grid);
        if (set.kind == ProbeSet::Kind::Grid) {
          EXPECT_EQ(info.counts, set.counts);
        }
        for (size_t k = 0; k < set.Count(); ++k, ++index) {
          const BakedProbe& b = bake.result.sets[s][k];
          const rt::ProbeInfo& p = file.Probes()[index];
          EXPECT_EQ(p.valid, b.valid);
          EXPECT_EQ(p.filled, b.filled);
          for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(p.position[a], b.position[a]);
          // Stored: the float32 of the preset's value, exactly; raw: the bake's coefficients.
          const ShCoeffs stored = ToConvention(b.sh, preset);
          const rt::ShCoeffs got = file.Stored(index);
          for (int i = 0; i < coeffs; ++i)
            for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(got.c[i][ch], double(float(stored.c[i][ch]))) << what;
          ExpectSame(file.Raw(index), b.sh, kept, what + " probe " + std::to_string(index));
        }
        // Sampling: coefficients, radiance and irradiance against lib/sh on the reference blend.
        for (const Vec3& q : SamplePoints(set, rng)) {
          ShCoeffs want;
          if (set.kind == ProbeSet::Kind::Grid) {
            want = ReferenceSample(set, bake.result.sets[s], q);
          } else {  // the nearest valid point
            size_t best = 0;
            for (size_t k = 0; k < set.Count(); ++k)
              if (bake.result.sets[s][k].valid &&
                  (!bake.result.sets[s][best].valid || glm::length(set.points[k] - q) < glm::length(set.points[best] - q)))
                best = k;
            want = bake.result.sets[s][best].sh;
          }
          const rt::ShCoeffs got = file.Sample(s, R(q));
          ExpectSame(got, want, kept, what + " set " + std::to_string(s) + " sample");
          ShCoeffs radiance = want;
          radiance.count = kept;
          const ShCoeffs irradiance = RadianceToIrradiance(want);
          for (int k = 0; k < 8; ++k) {
            const Vec3 d = RandomProbeDirection(rng);
            const ShRgb wantL = EvaluateSh(radiance, d), wantE = EvaluateSh(irradiance, d);
            const rt::Rgb gotL = file.Radiance(s, R(q), R(d)), gotE = file.Irradiance(s, R(q), R(d));
            for (int ch = 0; ch < 3; ++ch) {
              ASSERT_NEAR(gotL[ch], wantL[ch], Tolerance(want)) << what << " at " << q << " towards " << d;
              ASSERT_NEAR(gotE[ch], wantE[ch], 4 * Tolerance(want)) << what << " at " << q << " towards " << d;
            }
          }
        }
      }
    }
}

TEST(RuntimeProbeFile, InvalidProbesAreWeightedOut) {
  std::mt19937 rng(22);
  TempDir dir;
  const BakedSets bake = MakeBake(9, rng);
  ProbeFileContents contents;
  contents.sets = bake.sets;
  contents.result = &bake.result;
  WriteProbeFiles(dir / "w.json", contents);
  const rt::ProbeFile file = rt::ProbeFile::Read(dir / "w.json");
  // Grid 0 (4×1×3, k = 0 row): probe 1 is invalid. Between it and probe 2 the sample is probe 2
  // alone; between probe 0 and it, probe 0 alone (the k = 1 corners have weight 0 on the row).
  const Vec3 p0 = bake.sets[0].Position(0), p1 = bake.sets[0].Position(1), p2 = bake.sets[0].Position(2);
  const auto expectProbe = [&](const rt::ShCoeffs& got, size_t probe) {
    for (int i = 0; i < 9; ++i)
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got.c[i][ch], bake.result.sets[0][probe].sh.c[i][ch], 1e-6) << probe << " " << i;
  };
  expectProbe(file.Sample(0, R(p1 + 0.3 * (p2 - p1))), 2);
  expectProbe(file.Sample(0, R(p1 + 0.8 * (p0 - p1))), 0);
  // Clamped outside the box: far beyond probe 0 is probe 0.
  expectProbe(file.Sample(0, R(p0 - Vec3(50, -7, 0))), 0);
  // Grid 1 is all invalid: the filled coefficients, blended with the plain trilinear weights.
  const ProbeSet& g = bake.sets[1];
  const Vec3 centre = 0.5 * (g.min + g.max);
  ShCoeffs mean;
  for (const BakedProbe& b : bake.result.sets[1])
    for (int i = 0; i < 9; ++i)
      for (int ch = 0; ch < 3; ++ch) mean.c[i][ch] += b.sh.c[i][ch] / 8;
  const rt::ShCoeffs got = file.Sample(1, R(centre));
  for (int i = 0; i < 9; ++i)
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got.c[i][ch], mean.c[i][ch], 1e-6);
  // A point list: the nearest valid probe; point 1 is invalid, so near it point 0 answers.
  const rt::ShCoeffs near1 = file.Sample(2, {1, 3, 0});
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(near1.c[0][ch], bake.result.sets[2][0].sh.c[0][ch], 1e-6);
  EXPECT_THROW(file.Sample(0, {std::nan(""), 0, 0}), rt::Error);
  EXPECT_THROW(file.Sample(3, {0, 0, 0}), rt::Error);
  EXPECT_EQ(file.ProbeIndex(0, 3, 0, 2), 11u);
}

TEST(RuntimeProbeFile, CliBakesInEveryPresetGiveTheSameLight) {
  // The example room without relocation (3 of its 120 grid probes fall inside geometry and are
  // filled) in raw, unity and ext-ibl with 16 coefficients: the bake is the same, so the runtime's
  // irradiance from each file must match lib/sh's from the raw file's coefficients.
  TempDir dir;
  const std::string base = "probes " + Quote(testing::SourcePath("examples/room.gltf")) + " --grid -1.7,0.3,-2.2:1.7,2.7,2.2:5,4,6 --sky " +
                           Quote(testing::SourcePath("examples/courtyard.exr")) + " --rays 32 --coeffs 16 -q";
  for (const char* preset : {"raw", "unity", "ext-ibl"}) {
    const auto r = testing::RunProbebake(base + " --convention " + preset + " -o " + Quote(dir / (std::string(preset) + ".json")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const rt::ProbeFile raw = rt::ProbeFile::Read(dir / "raw.json");
  const auto json = nlohmann::json::parse(testing::FileText(dir / "raw.json"));
  const std::string bin = testing::FileText(dir / "raw.bin");
  ASSERT_EQ(raw.ProbeCount(), 120u);
  size_t invalid = 0;
  for (size_t p = 0; p < 120; ++p) {
    invalid += !raw.Probes()[p].valid;
    EXPECT_EQ(raw.Probes()[p].valid, json["probes"]["valid"][p].get<bool>());
    for (int a = 0; a < 3; ++a) EXPECT_EQ(raw.Probes()[p].position[a], json["probes"]["position"][p][a].get<double>());
    for (int i = 0; i < 16; ++i)
      for (int ch = 0; ch < 3; ++ch) {
        float v;
        std::memcpy(&v, bin.data() + 4 * ((p * 16 + i) * 3 + ch), 4);
        ASSERT_EQ(raw.Stored(p).c[i][ch], double(v));
      }
  }
  EXPECT_GT(invalid, 0u);
  std::mt19937 rng(23);
  const ProbeSet grid = ProbeSet::Grid({-1.7, 0.3, -2.2}, {1.7, 2.7, 2.2}, {5, 4, 6});
  std::vector<BakedProbe> probes(120);
  for (size_t p = 0; p < 120; ++p) {
    probes[p].valid = raw.Probes()[p].valid;
    probes[p].sh.count = 16;
    for (int i = 0; i < 16; ++i) probes[p].sh.c[i] = raw.Stored(p).c[i];
  }
  for (const char* preset : {"unity", "ext-ibl"}) {
    const rt::ProbeFile file = rt::ProbeFile::Read(dir / (std::string(preset) + ".json"));
    for (const Vec3& q : SamplePoints(grid, rng)) {
      const ShCoeffs want = RadianceToIrradiance(ReferenceSample(grid, probes, q));
      for (int k = 0; k < 8; ++k) {
        const Vec3 n = RandomProbeDirection(rng);
        const ShRgb e = EvaluateSh(want, n);
        const rt::Rgb got = file.Irradiance(0, R(q), R(n));
        for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(got[ch], e[ch], 1e-6 * (1 + std::abs(e[ch])) + Tolerance(want)) << preset << " at " << q;
      }
    }
  }
}

// Writes a small valid probe file, then `edit` changes its JSON text or binary bytes.
std::string BrokenFile(const TempDir& dir, const std::string& name, const std::function<void(std::string&, std::string&)>& edit) {
  std::mt19937 rng(24);
  const BakedSets bake = MakeBake(9, rng);
  ProbeFileContents contents;
  contents.sets = bake.sets;
  contents.result = &bake.result;
  std::string path = dir / (name + ".json");  // not const: the return moves it
  WriteProbeFiles(path, contents);
  std::string json = testing::FileText(path), bin = testing::FileText(dir / (name + ".bin"));
  edit(json, bin);
  std::ofstream(path, std::ios::binary) << json;
  std::ofstream(dir / (name + ".bin"), std::ios::binary) << bin;
  return path;
}

void Replace(std::string& s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

TEST(RuntimeProbeFile, BrokenFilesFailWithOneLineNamingTheFile) {
  TempDir dir;
  const float nan = std::nanf("");
  struct Case {
    const char* name;
    std::function<void(std::string&, std::string&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"short_bin", [](std::string&, std::string& b) { b.resize(b.size() - 4); }, "bytes"},
      {"long_bin", [](std::string&, std::string& b) { b += "abcd"; }, "bytes"},
      {"nan_bin", [&](std::string&, std::string& b) { std::memcpy(&b[40], &nan, 4); }, "not a finite number"},
      {"not_json", [](std::string& j, std::string&) { j = "{\"format\": "; }, "invalid JSON"},
      {"trailing", [](std::string& j, std::string&) { j += "x"; }, "text after"},
      {"format", [](std::string& j, std::string&) { Replace(j, "probebake-probes", "probebake-probez"); }, "format"},
      {"version", [](std::string& j, std::string&) { Replace(j, "\"format_version\": 1", "\"format_version\": 2"); }, "format_version"},
      {"coeffs", [](std::string& j, std::string&) { Replace(j, "\"coeffs\": 9", "\"coeffs\": 8"); }, "coeffs"},
      {"convention", [](std::string& j, std::string&) { Replace(j, "\"convention\": \"raw\"", "\"convention\": \"unreal\""); }, "convention"},
      {"count", [](std::string& j, std::string&) { Replace(j, "\"count\": 12", "\"count\": 13"); }, "sets[0]"},
      {"counts", [](std::string& j, std::string&) { Replace(j, "\"counts\": [\n    4", "\"counts\": [\n    -4"); }, "sets[0].counts"},
      {"kind", [](std::string& j, std::string&) { Replace(j, "\"kind\": \"grid\"", "\"kind\": \"cone\""); }, "sets[0].kind"},
      {"kind_newline", [](std::string& j, std::string&) { Replace(j, "\"kind\": \"grid\"", "\"kind\": \"gr\\nid\""); },
       "\"gr?id\" is not \"grid\", \"points\" or \"adaptive\""},
      {"valid", [](std::string& j, std::string&) { Replace(j, "\"valid\": [\n   true", "\"valid\": [\n   1"); }, "probes.valid[0]"},
      {"missing", [](std::string& j, std::string&) { Replace(j, "\"probe_count\"", "\"probe_total\""); }, "probe_count: missing"},
      {"duplicate", [](std::string& j, std::string&) { Replace(j, "\"coeffs\": 9", "\"coeffs\": 9, \"coeffs\": 9"); }, "duplicate"},
      {"huge", [](std::string& j, std::string&) { Replace(j, "\"coeffs\": 9", "\"coeffs\": 1e999"); }, "out of range"},
      {"deep",
       [](std::string& j, std::string&) {
         Replace(j, "\"coeffs\": 9", "\"deep\": " + std::string(100, '[') + std::string(100, ']') + ", \"coeffs\": 9");
       },
       "deeper"},
  };
  for (const Case& c : cases) {
    const std::string path = BrokenFile(dir, c.name, c.edit);
    try {
      (void)rt::ProbeFile::Read(path);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const rt::Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string(c.name) + (what.find(".bin'") != std::string::npos ? ".bin" : ".json")), std::string::npos) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  EXPECT_THROW(rt::ProbeFile::Read(dir / "absent.json"), rt::Error);
  // A broken JSON without its binary: the JSON's fault is reported first.
  std::ofstream(dir / "alone.json") << "{";
  try {
    (void)rt::ProbeFile::Read(dir / "alone.json");
    ADD_FAILURE() << "alone.json was accepted";
  } catch (const rt::Error& e) {
    EXPECT_NE(std::string(e.what()).find("alone.json': invalid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace probebake

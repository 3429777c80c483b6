// The error measures of tests/bench/frontier.sh (README "Speed against accuracy"): each compares
// what a method wrote with a reference computed here or by the project's exact paths, with the
// one error measure of the accuracy figures (lib/prefilter/chain_error.h: the solid-angle-weighted
// relative RMS over R, G and B). Prints plain numbers, one line per level, for the script.
//
//   frontier_measure levels GOT REF
//       GOT and REF of the same shape (a KTX2/DDS chain, or one map): the error of every level.
//   frontier_measure resample GOT SOURCE [LAYOUT]
//       GOT (one map, any layout; LAYOUT where a square image needs it) against SOURCE resampled into GOT's layout and size by the exact
//       footprint mean everywhere (ResampleOptions::exactAbove = 0).
//   frontier_measure lobe MODEL ALPHAS SOURCE [--base N] GOT...
//       A chain written by any tool (one KTX2/DDS file, or one file per level) against the exact
//       convolution of SOURCE's exact cube at GOT's level-0 size (or N²) with the lobe MODEL (ggx, phong,
//       blinn) of α = ALPHAS[k] (comma-separated, one per level; 0 = the mirror, the exact
//       footprint mean at that level's size). Irradiance E/π is the Phong lobe of exponent 1
//       (α = √(2/3)): the normalised cosine convolution. Levels wider than 32 texels are compared on a
//       grid of about 32² texels a face (OnReferenceGrid) to bound the O(texels²) reference.
//   frontier_measure lobe-ref MODEL ALPHAS SOURCE SIZE OUT [BASE]
//   frontier_measure lobe-error REF GOT...
//       The same in two steps: the reference of a chain of SIZE² level 0 (base BASE²) saved to
//       OUT, then any number of chains measured against it.
//   frontier_measure sh-exact MAP COEFFS
//       The exact projection of a lat-long map, each texel constant over its footprint: Gauss–
//       Legendre in θ and φ inside every texel, summed in double. Prints one line "r g b" per
//       coefficient (CONVENTIONS.md basis).
//   frontier_measure sh-error GOT REF
//       Two such coefficient files (or `probebake sh --json` lines): |got − ref| / |ref| over
//       every coefficient and channel, the relative L2 error of the reconstruction.
//   frontier_measure with-sun SOURCE COLUMN ROW NITS OUT
//       SOURCE (negatives clamped) with one texel set to NITS in every channel, as a float EXR
//       (the corpus's `sun30k`: examples/courtyard.exr, texel (700, 140), 30,000 nits).
//   frontier_measure sh-error-filament GOT REF
//       GOT in Filament's stored form (`cmgen --sh-shader`: L_i K_i Â_l / π, lib/sh/convention.h),
//       turned back into radiance coefficients, against REF as sh-error does.
//   frontier_measure reframe MAP OUT ROLL [mirror]
//       MAP (negatives clamped) with its columns permuted, as a float EXR: column i of OUT is
//       column (i' + ROLL) mod W of MAP, i' = W − 1 − i if mirrored, else i. A peer whose lat-long
//       frame differs from CONVENTIONS.md's by a turn about +Y or a mirror is handed this map so
//       that it sees every texel in our direction (exact: whole texels move).
//   frontier_measure raw MAP OUT
//       MAP (negatives clamped) as "W H\n" and W·H·3 little-endian floats, rows top first: the
//       input of a peer driver that has no image reader.
//   frontier_measure sun-map OUT HEIGHT ELEVATION RADIUS NITS BACKGROUND
//       A 2·HEIGHT × HEIGHT float lat-long of BACKGROUND nits with a disc of NITS nits, RADIUS
//       degrees wide, ELEVATION degrees above the horizon towards +X (the stability cases: a pure
//       sun, a grazing sun); texels are covered by the disc in proportion (8×8 samples each).
//   frontier_measure lobe-peak REF GOT...
//       Per level, the brightest texel of GOT relative to REF's (luminance, on REF's grid, texels
//       of REF above 1e-3 of its mean): fireflies show as ratios far above 1.
//   frontier_measure sh-grid-error GRID REF
//       A reconstruction sampled by another tool on a lat-long grid ("W H" then W·H lines "r g b",
//       texel centres, CONVENTIONS.md's lat-long) against REF's reconstruction at the same texels:
//       relative RMS, solid-angle weighted. A peer whose basis or frame differs from ours is then
//       compared without converting its coefficients.
//   frontier_measure cmft-sh-grid CFILE COEFFS GRID
//       cmft's `--filter shcoeffs` output (a C header of 25 "r, g, b" in its own basis, Sloan's real
//       SH with its signs: evalSHBasis5 in cmft's src/cmft/cubemapfilter.cpp, copied below)
//       reconstructed from its first COEFFS (bands below √COEFFS) at the texel centres of a 128×64
//       lat-long in CONVENTIONS.md's frame, written as sh-grid-error reads it. cmft is handed the
//       map reframed so that its cube directions are ours (frontier.sh), so no frame conversion.
//   frontier_measure probe-error REF.bin COEFFS GOT...
//       Probes against a reference bake (`probes`' NAME.bin, COEFFS coefficients a probe): GOT is one
//       such .bin of the same probes, or one coefficient file per probe (`probebake sh --json` of a
//       panorama rendered at the probe, e.g. by Cycles). The error of a probe is the README's probe
//       measure (RMS over coefficients and channels, relative to the luminance of the reference's
//       L_0: tests/bake/probe_accuracy.h); prints the RMS of it over the probes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include "probebake/core/error.h"
#include "probebake/core/gauss_legendre.h"
#include "probebake/formats/dds.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/formats/ktx2.h"
#include "probebake/prefilter/chain_error.h"
#include "probebake/prefilter/lobes.h"
#include "probebake/prefilter/prefilter.h"
#include "probebake/resample/resample.h"
#include "probebake/sh/basis.h"
#include "probebake/sh/coeffs.h"
#include "probebake/image/sanitize.h"
#include "probebake/sh/convention.h"

namespace probebake {
namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Negative texels to 0, as `sh` and `prefilter` do before filtering.
void ClampNegative(EnvMap& map) {
  for (Image& face : map.faces)
    for (size_t t = 0; t < face.TexelCount(); ++t)
      for (int c = 0; c < 3; ++c) face.Data()[t * 4 + c] = std::max(face.Data()[t * 4 + c], 0.0f);
}

// A DDS cube without the DX10 header, pixel format D3DFMT_A32B32G32R32F (FourCC 116): what cmft
// writes for rgba32f, which formats/dds.h (DX10 only) does not read. Faces in order, each with its
// mips. Empty if the file is not of that kind.
std::vector<EnvMap> ReadLegacyFloatDdsCube(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint32_t h[32] = {};  // "DDS " and the 124-byte header
  if (!in.read(reinterpret_cast<char*>(h), sizeof h) || h[0] != 0x20534444u || h[21] != 116u) return {};
  const int height = int(h[3]), width = int(h[4]), mips = std::max(1, int(h[7]));
  PROBEBAKE_CHECK(width == height && width > 0 && width <= 8192 && mips <= 16 && (h[28] & 0xfe00u) == 0xfe00u,
                  "'" + path + "' is not a float cube of six faces");
  std::vector<EnvMap> levels(mips);
  for (int f = 0; f < 6; ++f)
    for (int m = 0; m < mips; ++m) {
      const int s = std::max(1, width >> m);
      if (f == 0) levels[m] = MakeEnvMap(Layout::Cube, s, s);
      Image& face = levels[m].faces[f];
      PROBEBAKE_CHECK(bool(in.read(reinterpret_cast<char*>(face.Data()), std::streamsize(face.TexelCount() * 16))),
                      "'" + path + "' ends inside face " + std::to_string(f) + ", mip " + std::to_string(m));
    }
  return levels;
}

// Every level of a file: a KTX2/DDS chain, or one map.
std::vector<EnvMap> ReadLevels(const std::string& path, const std::string& from = "") {
  if (EndsWith(path, ".dds"))
    if (std::vector<EnvMap> legacy = ReadLegacyFloatDdsCube(path); !legacy.empty()) return legacy;
  if (EndsWith(path, ".ktx2") || EndsWith(path, ".dds")) {
    const Texture tex = EndsWith(path, ".ktx2") ? ReadKtx2(path) : ReadDds(path);
    std::vector<EnvMap> levels;
    for (const std::vector<Image>& faces : tex.levels) levels.push_back(EnvMap{tex.faceCount == 6 ? Layout::Cube : Layout::LatLong, faces});
    return levels;
  }
  EnvReadOptions options;
  if (!from.empty()) options.from = ParseEnvStorage(from);
  return {ReadEnvMap(path, options).map};
}

EnvMap ReadSource(const std::string& path) {
  EnvMap map = ReadEnvMap(path).map;
  ClampNegative(map);
  return map;
}

int Levels(const std::string& gotPath, const std::string& refPath) {
  const std::vector<EnvMap> got = ReadLevels(gotPath), ref = ReadLevels(refPath);
  PROBEBAKE_CHECK(got.size() == ref.size(), "'" + gotPath + "' and '" + refPath + "' differ in level count");
  for (size_t k = 0; k < got.size(); ++k) std::printf("%zu %.9g\n", k, RelativeRmsDifference(got[k], ref[k]));
  return 0;
}

int ResampleError(const std::string& gotPath, const std::string& sourcePath, const std::string& from) {
  const EnvMap got = ReadLevels(gotPath, from)[0];
  ResampleOptions exact;
  exact.exactAbove = 0;
  const EnvMap want = Resample(ReadSource(sourcePath), got.layout, got.Width(), got.Height(), exact);
  std::printf("0 %.9g\n", RelativeRmsDifference(got, want));
  return 0;
}

// The exact normalised convolution Σ L w Ω / Σ w Ω over every texel of `base` at the texels of a
// cube of `size`² faces on the grid OnReferenceGrid(size, stride) (the others left 0).
EnvMap LobeReference(const EnvMap& base, int size, int stride, LobeModel model, double alpha) {
  struct Texel {
    Vec3 d;
    double omega;
    double rgb[3];
  };
  std::vector<Texel> texels;
  const SolidAngleTable omega(base.layout, base.Width(), base.Height());
  for (int f = 0; f < base.FaceCount(); ++f)
    for (int j = 0; j < base.Height(); ++j)
      for (int i = 0; i < base.Width(); ++i) {
        const float* v = base.faces[f].Texel(i, j);
        texels.push_back(
            {TexelPointToDirection(base.layout, base.Width(), base.Height(), {f, i + 0.5, j + 0.5}), omega.At(f, i, j), {v[0], v[1], v[2]}});
      }
  // Phong's weight c^s is below 1e-14 of its peak for c < cMin: those texels are skipped (a sharp
  // lobe then costs its footprint, not the sphere; the sums move by less than 1e-12).
  const double cMin = model == LobeModel::Phong ? std::exp(std::log(1e-14) / PhongExponent(alpha)) : 0.0;
  EnvMap out = MakeEnvMap(Layout::Cube, size, size);
  tbb::parallel_for(0, 6 * size, [&](int row) {
    const int f = row / size, j = row % size;
    for (int i = 0; i < size; ++i) {
      if (!OnReferenceGrid(size, stride, i, j)) continue;
      const Vec3 n = TexelPointToDirection(Layout::Cube, size, size, {f, i + 0.5, j + 0.5});
      double sum[3] = {0, 0, 0}, weight = 0;
      for (const Texel& t : texels) {
        const double cosine = glm::dot(n, t.d);
        if (cosine < cMin) continue;
        const double w = LobeWeightOfCosine(model, alpha, cosine) * t.omega;
        if (w == 0) continue;
        weight += w;
        for (int c = 0; c < 3; ++c) sum[c] += w * t.rgb[c];
      }
      float* o = out.faces[f].Texel(i, j);
      for (int c = 0; c < 3; ++c) o[c] = weight > 0 ? float(sum[c] / weight) : 0.0f;
    }
  });
  return out;
}

// The reference of a chain: level k of `size` >> k faces, the exact footprint mean at α = 0, else
// LobeReference on the grid of stride max(1, edge/32).
struct ChainReference {
  std::vector<EnvMap> levels;
  std::vector<int> strides;
};

ChainReference MakeChainReference(const std::string& modelName, const std::string& alphaList, const std::string& sourcePath, int size, int baseSize) {
  const std::optional<LobeModel> model = ParseLobeModel(modelName);
  PROBEBAKE_CHECK(model.has_value(), "unknown lobe model '" + modelName + "'");
  std::vector<double> alphas;
  std::stringstream list(alphaList);
  for (std::string a; std::getline(list, a, ',');) alphas.push_back(std::atof(a.c_str()));
  const EnvMap source = ReadSource(sourcePath);
  const EnvMap base = Resample(source, Layout::Cube, baseSize > 0 ? baseSize : size, baseSize > 0 ? baseSize : size);
  ChainReference ref;
  for (size_t k = 0; k < alphas.size(); ++k) {
    const int edge = std::max(1, size >> k);
    if (alphas[k] <= 0) {
      ResampleOptions exact;
      exact.exactAbove = 0;
      ref.levels.push_back(Resample(source, Layout::Cube, edge, edge, exact));
      ref.strides.push_back(1);
    } else {
      ref.strides.push_back(std::max(1, edge / 32));
      ref.levels.push_back(LobeReference(base, edge, ref.strides.back(), *model, alphas[k]));
    }
  }
  return ref;
}

void PrintChainErrors(const ChainReference& ref, const std::vector<std::string>& gotPaths) {
  std::vector<EnvMap> got;
  for (const std::string& p : gotPaths)
    for (EnvMap& level : ReadLevels(p)) got.push_back(std::move(level));
  PROBEBAKE_CHECK(got.size() <= ref.levels.size(), "more levels in '" + gotPaths[0] + "' than roughness values");
  for (size_t k = 0; k < got.size(); ++k) std::printf("%zu %.9g\n", k, RelativeRmsDifference(got[k], ref.levels[k], ref.strides[k]));
}

int Lobe(const std::string& modelName, const std::string& alphaList, const std::string& sourcePath, std::vector<std::string> gotPaths) {
  int baseSize = 0;
  if (gotPaths.size() >= 3 && gotPaths[0] == "--base") {
    baseSize = std::atoi(gotPaths[1].c_str());
    gotPaths.erase(gotPaths.begin(), gotPaths.begin() + 2);
  }
  const int size = ReadLevels(gotPaths[0])[0].Width();
  PrintChainErrors(MakeChainReference(modelName, alphaList, sourcePath, size, baseSize), gotPaths);
  return 0;
}

// lobe-ref saves a ChainReference (level count, then per level its edge, stride and RGBA floats)
// for lobe-error: one reference for every setting of a tool on a map.
int LobeRef(const std::string& modelName, const std::string& alphaList, const std::string& sourcePath, int size, int baseSize,
            const std::string& outPath) {
  const ChainReference ref = MakeChainReference(modelName, alphaList, sourcePath, size, baseSize);
  std::ofstream out(outPath, std::ios::binary);
  const int count = int(ref.levels.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (int k = 0; k < count; ++k) {
    const int head[2] = {ref.levels[k].Width(), ref.strides[k]};
    out.write(reinterpret_cast<const char*>(head), sizeof head);
    for (const Image& face : ref.levels[k].faces) out.write(reinterpret_cast<const char*>(face.Data()), std::streamsize(face.TexelCount() * 16));
  }
  PROBEBAKE_CHECK(bool(out), "cannot write '" + outPath + "'");
  return 0;
}

ChainReference ReadChainReference(const std::string& refPath) {
  std::ifstream in(refPath, std::ios::binary);
  int count = 0;
  PROBEBAKE_CHECK(bool(in.read(reinterpret_cast<char*>(&count), sizeof count)) && count > 0 && count <= 16,
                  "'" + refPath + "' is not a lobe-ref file");
  ChainReference ref;
  for (int k = 0; k < count; ++k) {
    int head[2] = {0, 0};
    PROBEBAKE_CHECK(bool(in.read(reinterpret_cast<char*>(head), sizeof head)) && head[0] > 0 && head[0] <= 4096, "'" + refPath + "' is truncated");
    ref.levels.push_back(MakeEnvMap(Layout::Cube, head[0], head[0]));
    ref.strides.push_back(head[1]);
    for (Image& face : ref.levels.back().faces)
      PROBEBAKE_CHECK(bool(in.read(reinterpret_cast<char*>(face.Data()), std::streamsize(face.TexelCount() * 16))), "'" + refPath + "' is truncated");
  }
  return ref;
}

int LobeError(const std::string& refPath, const std::vector<std::string>& gotPaths) {
  PrintChainErrors(ReadChainReference(refPath), gotPaths);
  return 0;
}

int LobePeak(const std::string& refPath, const std::vector<std::string>& gotPaths) {
  const ChainReference ref = ReadChainReference(refPath);
  std::vector<EnvMap> got;
  for (const std::string& p : gotPaths)
    for (EnvMap& level : ReadLevels(p)) got.push_back(std::move(level));
  for (size_t k = 0; k < got.size() && k < ref.levels.size(); ++k) {
    const EnvMap& want = ref.levels[k];
    double mean = 0;
    int count = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < want.Height(); ++j)
        for (int i = 0; i < want.Width(); ++i)
          if (OnReferenceGrid(want.Width(), ref.strides[k], i, j)) mean += Luminance(want.faces[f].Texel(i, j)), ++count;
    mean /= std::max(count, 1);
    double peak = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < want.Height(); ++j)
        for (int i = 0; i < want.Width(); ++i) {
          if (!OnReferenceGrid(want.Width(), ref.strides[k], i, j)) continue;
          const double w = Luminance(want.faces[f].Texel(i, j));
          if (w > 1e-3 * mean) peak = std::max(peak, Luminance(got[k].faces[f].Texel(i, j)) / w);
        }
    std::printf("%zu %.9g\n", k, peak);
  }
  return 0;
}

int ShExact(const std::string& path, int coeffs) {
  PROBEBAKE_CHECK(IsShCoeffCount(coeffs), "coefficients must be 4, 9 or 16");
  const EnvMap map = ReadSource(path);
  PROBEBAKE_CHECK(map.layout == Layout::LatLong, "'" + path + "' is not a lat-long map");
  const int w = map.Width(), h = map.Height();
  constexpr int kNodes = 6;  // per texel and axis: the integrand is a smooth function of (θ, φ)
  const auto unit = GaussLegendre(kNodes, 0.0, 1.0);
  std::vector<std::array<ShRgb, kMaxShCoeffs>> rows(h);
  tbb::parallel_for(0, h, [&](int j) {
    std::array<ShRgb, kMaxShCoeffs> row{};
    for (int i = 0; i < w; ++i) {
      const float* v = map.faces[0].Texel(i, j);
      double texel[kMaxShCoeffs] = {};
      for (const auto& [tv, tw] : unit)
        for (const auto& [uv, uw] : unit) {
          const double theta = kPi * (j + tv) / h, phi = 2 * kPi * ((i + uv) / w - 0.5);
          const Vec3 d(std::cos(phi) * std::sin(theta), std::cos(theta), std::sin(phi) * std::sin(theta));
          double y[kMaxShCoeffs];
          EvalShBasis(d, coeffs, y);
          const double weight = tw * uw * std::sin(theta) * (kPi / h) * (2 * kPi / w);
          for (int c = 0; c < coeffs; ++c) texel[c] += weight * y[c];
        }
      for (int c = 0; c < coeffs; ++c)
        for (int ch = 0; ch < 3; ++ch) row[c][ch] += texel[c] * v[ch];
    }
    rows[j] = row;
  });
  for (int c = 0; c < coeffs; ++c) {
    double s[3] = {0, 0, 0};
    for (int j = 0; j < h; ++j)  // rows in order: the same sums for any thread count
      for (int ch = 0; ch < 3; ++ch) s[ch] += rows[j][c][ch];
    std::printf("%.17g %.17g %.17g\n", s[0], s[1], s[2]);
  }
  return 0;
}

// "r g b" lines, or a `probebake sh --json` line's "sh" array.
ShCoeffs ReadCoeffs(const std::string& path) {
  std::ifstream in(path);
  PROBEBAKE_CHECK(bool(in), "cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  ShCoeffs sh;
  sh.count = 0;
  const std::string s = text.str();
  if (!s.empty() && s[0] == '{') {
    const nlohmann::json j = nlohmann::json::parse(s.substr(0, s.find('\n')));
    for (const auto& c : j.at("sh")) sh.c[sh.count++] = {c[0].get<double>(), c[1].get<double>(), c[2].get<double>()};
  } else {
    std::stringstream lines(s);
    double r, g, b;
    while (sh.count < kMaxShCoeffs && lines >> r >> g >> b) sh.c[sh.count++] = {r, g, b};
  }
  PROBEBAKE_CHECK(IsShCoeffCount(sh.count), "'" + path + "' holds no 4, 9 or 16 coefficients");
  return sh;
}

int ShError(const std::string& gotPath, const std::string& refPath, bool filament = false) {
  ShCoeffs got = ReadCoeffs(gotPath);
  const ShCoeffs ref = ReadCoeffs(refPath);
  if (filament) {  // the convention is a factor per coefficient: divide it out
    for (int i = 0; i < got.count; ++i) {
      ShCoeffs unit;
      unit.count = got.count;
      unit.c[i] = {1, 1, 1};
      const double factor = ToConvention(unit, ShConvention::Filament).c[i][0];
      PROBEBAKE_CHECK(factor != 0, "Filament's form drops coefficient " + std::to_string(i));
      for (double& v : got.c[i]) v /= factor;
    }
  }
  PROBEBAKE_CHECK(got.count == ref.count, "'" + gotPath + "' and '" + refPath + "' differ in coefficient count");
  double num = 0, den = 0;
  for (int i = 0; i < ref.count; ++i)
    for (int ch = 0; ch < 3; ++ch) {
      num += (got.c[i][ch] - ref.c[i][ch]) * (got.c[i][ch] - ref.c[i][ch]);
      den += ref.c[i][ch] * ref.c[i][ch];
    }
  std::printf("0 %.9g\n", std::sqrt(num / den));
  return 0;
}

int ShGridError(const std::string& gridPath, const std::string& refPath) {
  const ShCoeffs ref = ReadCoeffs(refPath);
  std::ifstream in(gridPath);
  int w = 0, h = 0;
  PROBEBAKE_CHECK(bool(in >> w >> h) && w > 0 && h > 0, "'" + gridPath + "' does not start with its width and height");
  const SolidAngleTable omega(Layout::LatLong, w, h);
  double num = 0, den = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      double v[3];
      PROBEBAKE_CHECK(bool(in >> v[0] >> v[1] >> v[2]), "'" + gridPath + "' ends before its last texel");
      const ShRgb want = EvaluateSh(ref, TexelPointToDirection(Layout::LatLong, w, h, {0, i + 0.5, j + 0.5}));
      for (int ch = 0; ch < 3; ++ch) {
        num += omega.At(0, i, j) * (v[ch] - want[ch]) * (v[ch] - want[ch]);
        den += omega.At(0, i, j) * want[ch] * want[ch];
      }
    }
  std::printf("0 %.9g\n", std::sqrt(num / den));
  return 0;
}

int WithSun(const std::string& sourcePath, int column, int row, float nits, const std::string& outPath) {
  EnvMap map = ReadSource(sourcePath);
  PROBEBAKE_CHECK(column >= 0 && row >= 0 && column < map.Width() && row < map.Height(), "the sun's texel lies outside '" + sourcePath + "'");
  float* t = map.faces[0].Texel(column, row);
  t[0] = t[1] = t[2] = nits;
  EnvWriteOptions options;
  options.exrPixelType = ExrPixelType::Float;
  WriteEnvMap(outPath, std::move(map), options);
  return 0;
}

int Reframe(const std::string& mapPath, const std::string& outPath, int roll, bool mirror) {
  const EnvMap map = ReadSource(mapPath);
  PROBEBAKE_CHECK(map.layout == Layout::LatLong, "'" + mapPath + "' is not a lat-long map");
  EnvMap out = map;
  const int w = map.Width();
  for (int j = 0; j < map.Height(); ++j)
    for (int i = 0; i < w; ++i) {
      const int from = (((mirror ? w - 1 - i : i) + roll) % w + w) % w;
      std::copy_n(map.faces[0].Texel(from, j), 4, out.faces[0].Texel(i, j));
    }
  EnvWriteOptions options;
  options.exrPixelType = ExrPixelType::Float;
  WriteEnvMap(outPath, std::move(out), options);
  return 0;
}

int Raw(const std::string& mapPath, const std::string& outPath) {
  const EnvMap map = ReadSource(mapPath);
  std::ofstream out(outPath, std::ios::binary);
  out << map.Width() << " " << map.Height() << "\n";
  for (size_t t = 0; t < map.faces[0].TexelCount(); ++t) out.write(reinterpret_cast<const char*>(map.faces[0].Data() + 4 * t), 3 * sizeof(float));
  PROBEBAKE_CHECK(bool(out), "cannot write '" + outPath + "'");
  return 0;
}

int SunMap(const std::string& outPath, int height, double elevationDeg, double radiusDeg, float nits, float background) {
  EnvMap map = MakeEnvMap(Layout::LatLong, 2 * height, height);
  const double e = elevationDeg * kPi / 180, cosRadius = std::cos(radiusDeg * kPi / 180);
  const Vec3 sun(std::cos(e), std::sin(e), 0.0);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < 2 * height; ++i) {
      int inside = 0;
      for (int a = 0; a < 8; ++a)
        for (int b = 0; b < 8; ++b)
          inside += glm::dot(TexelPointToDirection(Layout::LatLong, 2 * height, height, {0, i + (a + 0.5) / 8, j + (b + 0.5) / 8}), sun) >= cosRadius;
      float* t = map.faces[0].Texel(i, j);
      t[0] = t[1] = t[2] = background + (nits - background) * float(inside) / 64.0f;
    }
  EnvWriteOptions options;
  options.exrPixelType = ExrPixelType::Float;
  WriteEnvMap(outPath, std::move(map), options);
  return 0;
}

int LobePeak(const std::string& refPath, const std::vector<std::string>& gotPaths);

// cmft's basis, its evalSHBasis5 (bands 0-4, Sloan's "Stupid SH tricks" with its signs).
void CmftShBasis(const Vec3& d, double b[25]) {
  const double x = d.x, y = d.y, z = d.z, x2 = x * x, y2 = y * y, z2 = z * z;
  const double pi4 = 4 * kPi, pi16 = 16 * kPi, pi64 = 64 * kPi, sqrtPi = std::sqrt(kPi);
  b[0] = 1.0 / (2.0 * sqrtPi);
  b[1] = -std::sqrt(3.0 / pi4) * y;
  b[2] = std::sqrt(3.0 / pi4) * z;
  b[3] = -std::sqrt(3.0 / pi4) * x;
  b[4] = std::sqrt(15.0 / pi4) * y * x;
  b[5] = -std::sqrt(15.0 / pi4) * y * z;
  b[6] = std::sqrt(5.0 / pi16) * (3.0 * z2 - 1.0);
  b[7] = -std::sqrt(15.0 / pi4) * x * z;
  b[8] = std::sqrt(15.0 / pi16) * (x2 - y2);
  b[9] = -std::sqrt(70.0 / pi64) * y * (3 * x2 - y2);
  b[10] = std::sqrt(105.0 / pi4) * y * x * z;
  b[11] = -std::sqrt(21.0 / pi16) * y * (-1.0 + 5.0 * z2);
  b[12] = std::sqrt(7.0 / pi16) * (5.0 * z2 * z - 3.0 * z);
  b[13] = -std::sqrt(42.0 / pi64) * x * (-1.0 + 5.0 * z2);
  b[14] = std::sqrt(105.0 / pi16) * (x2 - y2) * z;
  b[15] = -std::sqrt(70.0 / pi64) * x * (x2 - 3.0 * y2);
  b[16] = 3.0 * std::sqrt(35.0 / pi16) * x * y * (x2 - y2);
  b[17] = -3.0 * std::sqrt(70.0 / pi64) * y * z * (3.0 * x2 - y2);
  b[18] = 3.0 * std::sqrt(5.0 / pi16) * y * x * (-1.0 + 7.0 * z2);
  b[19] = -3.0 * std::sqrt(10.0 / pi64) * y * z * (-3.0 + 7.0 * z2);
  b[20] = (105.0 * z2 * z2 - 90.0 * z2 + 9.0) / (16.0 * sqrtPi);
  b[21] = -3.0 * std::sqrt(10.0 / pi64) * x * z * (-3.0 + 7.0 * z2);
  b[22] = 3.0 * std::sqrt(5.0 / pi64) * (x2 - y2) * (-1.0 + 7.0 * z2);
  b[23] = -3.0 * std::sqrt(70.0 / pi64) * x * z * (x2 - 3.0 * y2);
  b[24] = 3.0 * std::sqrt(35.0 / (4.0 * pi64)) * (x2 * x2 - 6.0 * y2 * x2 + y2 * y2);
}

int CmftShGrid(const std::string& cPath, int coeffs, const std::string& gridPath) {
  PROBEBAKE_CHECK(IsShCoeffCount(coeffs), "cmft-sh-grid reconstructs 4, 9 or 16 coefficients, not " + std::to_string(coeffs));
  std::ifstream in(cPath);
  PROBEBAKE_CHECK(bool(in), "cannot read '" + cPath + "'");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const size_t open = s.find('=');
  PROBEBAKE_CHECK(open != std::string::npos, "'" + cPath + "' is not cmft's shcoeffs output");
  s = s.substr(open + 1, s.find("};") - open - 1);
  for (size_t c = s.find("/*"); c != std::string::npos; c = s.find("/*")) s.erase(c, s.find("*/", c) + 2 - c);
  for (char& ch : s)
    if (ch == '{' || ch == '}' || ch == ',') ch = ' ';
  std::stringstream numbers(s);
  double c[25][3];
  for (auto& rgb : c) PROBEBAKE_CHECK(bool(numbers >> rgb[0] >> rgb[1] >> rgb[2]), "'" + cPath + "' holds fewer than 25 coefficients");
  const int w = 128, h = 64;
  std::ofstream out(gridPath);
  out.precision(9);
  out << w << " " << h << "\n";
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      double b[25], v[3] = {0, 0, 0};
      CmftShBasis(TexelPointToDirection(Layout::LatLong, w, h, {0, i + 0.5, j + 0.5}), b);
      for (int k = 0; k < coeffs; ++k)
        for (int ch = 0; ch < 3; ++ch) v[ch] += c[k][ch] * b[k];
      out << v[0] << " " << v[1] << " " << v[2] << "\n";
    }
  PROBEBAKE_CHECK(bool(out), "cannot write '" + gridPath + "'");
  return 0;
}

// `probes`' NAME.bin: float32 probe × coefficient × RGB (man 5 probebake-probes).
std::vector<ShCoeffs> ReadProbeBin(const std::string& path, int coeffs) {
  PROBEBAKE_CHECK(IsShCoeffCount(coeffs), "a probe has 4, 9 or 16 coefficients, not " + std::to_string(coeffs));
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  PROBEBAKE_CHECK(bool(in), "cannot read '" + path + "'");
  const size_t bytes = size_t(in.tellg());
  PROBEBAKE_CHECK(bytes > 0 && bytes % (sizeof(float) * 3 * coeffs) == 0,
                  "'" + path + "' is not a whole number of " + std::to_string(coeffs) + "-coefficient probes");
  std::vector<float> f(bytes / sizeof(float));
  in.seekg(0);
  PROBEBAKE_CHECK(bool(in.read(reinterpret_cast<char*>(f.data()), std::streamsize(bytes))), "cannot read '" + path + "'");
  std::vector<ShCoeffs> probes(f.size() / (3 * coeffs));
  for (size_t p = 0; p < probes.size(); ++p) {
    probes[p].count = coeffs;
    for (int i = 0; i < coeffs; ++i)
      for (int c = 0; c < 3; ++c) probes[p].c[i][c] = f[(p * coeffs + i) * 3 + c];
  }
  return probes;
}

int ProbeError(const std::string& refPath, int coeffs, const std::vector<std::string>& gotPaths) {
  const std::vector<ShCoeffs> ref = ReadProbeBin(refPath, coeffs);
  std::vector<ShCoeffs> got;
  if (gotPaths.size() == 1 && EndsWith(gotPaths[0], ".bin")) {
    got = ReadProbeBin(gotPaths[0], coeffs);
  } else {
    for (const std::string& path : gotPaths) got.push_back(ReadCoeffs(path));
  }
  PROBEBAKE_CHECK(got.size() == ref.size(), std::to_string(got.size()) + " probes against a reference of " + std::to_string(ref.size()));
  double sum = 0;
  for (size_t p = 0; p < ref.size(); ++p) {
    PROBEBAKE_CHECK(got[p].count >= coeffs, "probe " + std::to_string(p) + " has fewer than " + std::to_string(coeffs) + " coefficients");
    const double l0 = std::abs(0.2126 * ref[p].c[0][0] + 0.7152 * ref[p].c[0][1] + 0.0722 * ref[p].c[0][2]);
    PROBEBAKE_CHECK(l0 > 0, "probe " + std::to_string(p) + " of the reference is black");
    double e2 = 0;
    for (int i = 0; i < coeffs; ++i)
      for (int c = 0; c < 3; ++c) e2 += (got[p].c[i][c] - ref[p].c[i][c]) * (got[p].c[i][c] - ref[p].c[i][c]);
    sum += e2 / (3.0 * coeffs) / (l0 * l0);
  }
  std::printf("0 %.9g\n", std::sqrt(sum / double(ref.size())));
  return 0;
}

int Usage() {
  std::fprintf(stderr,
               "usage: frontier_measure levels GOT REF | resample GOT SOURCE [LAYOUT] | lobe MODEL ALPHAS SOURCE [--base N] GOT... |\n"
               "       lobe-ref MODEL ALPHAS SOURCE SIZE OUT [BASE] | lobe-error REF GOT... |\n"
               "       sh-exact MAP COEFFS | sh-error GOT REF | sh-grid-error GRID REF |\n"
               "       sh-error-filament GOT REF | raw MAP OUT | reframe MAP OUT ROLL [mirror] | with-sun SOURCE COLUMN ROW NITS OUT |\n"
               "       sun-map OUT HEIGHT ELEVATION RADIUS NITS BACKGROUND | lobe-peak REF GOT... |\n"
               "       cmft-sh-grid CFILE COEFFS GRID | probe-error REF.bin COEFFS GOT...\n");
  return 2;
}

int Main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.size() == 3 && a[0] == "levels") return Levels(a[1], a[2]);
  if ((a.size() == 3 || a.size() == 4) && a[0] == "resample") return ResampleError(a[1], a[2], a.size() == 4 ? a[3] : "");
  if (a.size() >= 5 && a[0] == "lobe") return Lobe(a[1], a[2], a[3], {a.begin() + 4, a.end()});
  if ((a.size() == 6 || a.size() == 7) && a[0] == "lobe-ref")
    return LobeRef(a[1], a[2], a[3], std::atoi(a[4].c_str()), a.size() == 7 ? std::atoi(a[6].c_str()) : 0, a[5]);
  if (a.size() >= 3 && a[0] == "lobe-error") return LobeError(a[1], {a.begin() + 2, a.end()});
  if (a.size() >= 3 && a[0] == "lobe-peak") return LobePeak(a[1], {a.begin() + 2, a.end()});
  if (a.size() == 7 && a[0] == "sun-map")
    return SunMap(a[1], std::atoi(a[2].c_str()), std::atof(a[3].c_str()), std::atof(a[4].c_str()), float(std::atof(a[5].c_str())),
                  float(std::atof(a[6].c_str())));
  if (a.size() == 3 && a[0] == "sh-exact") return ShExact(a[1], std::atoi(a[2].c_str()));
  if (a.size() == 3 && a[0] == "sh-error") return ShError(a[1], a[2]);
  if (a.size() == 3 && a[0] == "sh-error-filament") return ShError(a[1], a[2], true);
  if (a.size() == 3 && a[0] == "raw") return Raw(a[1], a[2]);
  if ((a.size() == 4 || (a.size() == 5 && a[4] == "mirror")) && a[0] == "reframe") return Reframe(a[1], a[2], std::atoi(a[3].c_str()), a.size() == 5);
  if (a.size() == 6 && a[0] == "with-sun")
    return WithSun(a[1], std::atoi(a[2].c_str()), std::atoi(a[3].c_str()), float(std::atof(a[4].c_str())), a[5]);
  if (a.size() == 3 && a[0] == "sh-grid-error") return ShGridError(a[1], a[2]);
  if (a.size() == 4 && a[0] == "cmft-sh-grid") return CmftShGrid(a[1], std::atoi(a[2].c_str()), a[3]);
  if (a.size() >= 4 && a[0] == "probe-error") return ProbeError(a[1], std::atoi(a[2].c_str()), {a.begin() + 3, a.end()});
  return Usage();
}

}  // namespace
}  // namespace probebake

int main(int argc, char** argv) {
  try {
    return probebake::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frontier_measure: error: %s\n", e.what());
    return 1;
  }
}

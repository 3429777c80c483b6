// The CPU side of the browser tests: the C++ runtime's values at chosen points, printed as JSON for
// the Node scripts beside it to compare with what the GLSL renders in headless Chromium.
//   browser_reference probes NAME.json COUNT SEED   irradiance and radiance at COUNT random points
//   browser_reference chain NAME.ktx2 COUNT SEED    the chain at COUNT directions and roughnesses
//   browser_reference irradiance NAME.json          stdin lines "px py pz nx ny nz" -> "r g b" (set 0)
//   browser_reference chainat NAME.ktx2 MARGIN      stdin lines "dx dy dz roughness" -> "r g b lo(rgb) hi(rgb) clear"
//                                                   (clear: MARGIN texels from every texel edge)
// Each sample also carries the value a wrong sign, axis or face order would give, so that the
// tests can show their tolerance rejects those.
#include <probebake/runtime/cube_chain.h>
#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_textures.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>

namespace rt = probebake::runtime;

namespace {

void Print(const char* key, const rt::Vec3& v, bool comma = true) {
  std::printf("\"%s\": [%.9g, %.9g, %.9g]%s", key, v[0], v[1], v[2], comma ? ", " : "");
}

rt::Vec3 RandomDirection(std::mt19937& rng) {
  std::normal_distribution<double> g;
  rt::Vec3 d{g(rng), g(rng), g(rng)};
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {d[0] / n, d[1] / n, d[2] / n};
}

// Per channel: the sum of the terms' sizes, Σ_i w_i |L_i| |Y_i(d)| (w_i = Â_l for irradiance, 1
// for radiance); float32 arithmetic on the GPU is exact to a small multiple of 2^-24 of it.
rt::Rgb TermSize(const rt::ShCoeffs& raw, const rt::Vec3& d, bool irradiance) {
  double y[rt::kMaxShCoeffs];
  rt::ShBasis(d, raw.count, y);
  rt::Rgb s{0, 0, 0};
  for (int i = 0; i < raw.count; ++i)
    for (int ch = 0; ch < 3; ++ch) s[ch] += (irradiance ? rt::CosineLobeBand(rt::ShBandOf(i)) : 1.0) * std::abs(raw.c[i][ch]) * std::abs(y[i]);
  return s;
}

int Probes(const std::string& json, int count, unsigned seed) {
  const rt::ProbeTextures tex = rt::ProbeTextures::Read(json);
  const rt::ProbeFile& file = tex.Description();
  const rt::ProbeSetInfo& grid = file.Sets()[0];
  std::mt19937 rng(seed);
  std::printf("{\"coeffs\": %d, \"convention\": \"%s\", \"samples\": [\n", file.Coeffs(), rt::ConventionName(file.Convention()));
  for (int s = 0; s < count; ++s) {
    rt::Vec3 p;
    for (int a = 0; a < 3; ++a) {  // the box and 10% around it (clamped)
      const double extent = grid.max[a] - grid.min[a];
      p[a] = std::uniform_real_distribution<double>(grid.min[a] - 0.1 * extent, grid.max[a] + 0.1 * extent)(rng);
    }
    // The first samples sit on valid probes (on an invalid one the rule jumps: float rounding of
    // the cell position decides whether a valid neighbour gets a tiny weight and all of the sum).
    const size_t on = file.ProbeIndex(0, s % grid.counts[0], s % grid.counts[1], s % grid.counts[2]);
    if (s < 8 && file.Probes()[on].valid) p = file.Probes()[on].position;
    const rt::Vec3 n = RandomDirection(rng);
    const rt::ShCoeffs raw = tex.Sample(0, p);
    std::printf("  {");
    Print("p", p);
    Print("n", n);
    Print("irradiance", rt::EvaluateIrradiance(raw, n));
    Print("irradiance_terms", TermSize(raw, n, true));
    Print("radiance", rt::EvaluateRadiance(raw, n));
    Print("radiance_terms", TermSize(raw, n, false));
    Print("file_irradiance", file.Irradiance(0, p, n));
    // What a shader with a wrong sign (x of the normal), axis (x and z of the grid swapped, as a
    // texture uploaded k fastest would read it) or the preset not undone would give.
    Print("wrong_sign", rt::EvaluateIrradiance(raw, {-n[0], n[1], n[2]}));
    rt::Vec3 swapped = p;
    for (int a : {0, 2}) {
      const int b = 2 - a;
      const double t = (p[a] - grid.min[a]) / (grid.max[a] - grid.min[a]);
      swapped[b] = grid.min[b] + t * (grid.max[b] - grid.min[b]);
    }
    Print("wrong_axis", tex.Irradiance(0, swapped, n));
    rt::ShCoeffs stored = raw;  // the preset not undone: its stored values taken for raw ones
    for (int i = 0; i < stored.count; ++i)
      for (double& v : stored.c[i]) v *= rt::ConventionFactor(file.Convention(), i);
    Print("wrong_preset", rt::EvaluateIrradiance(stored, n), false);
    std::printf("}%s\n", s + 1 < count ? "," : "");
  }
  std::printf("]}\n");
  return 0;
}

// Whether d is `margin` texels from every texel edge in the two levels around r and clear of the
// cube's edges, where a GPU's rounding may pick the neighbouring texel.
bool ClearOfTexelEdges(const rt::CubeChain& chain, const rt::Vec3& d, double r, double margin) {
  const double level = chain.RoughnessToLevel(r);
  const int lo = int(level), hi = lo + 1 < chain.Levels() ? lo + 1 : lo;
  const rt::CubeTexelPoint c = rt::DirectionToCubeFace(d);
  bool clear = std::abs(c.s - 0.5) < 0.48 && std::abs(c.t - 0.5) < 0.48;
  for (int l : {lo, hi}) {
    const int n = chain.LevelSize(l);
    for (double u : {c.s * n, c.t * n}) clear = clear && std::abs(u - std::floor(u) - 0.5) < 0.5 - margin;
  }
  return clear;
}

int Chain(const std::string& path, int count, unsigned seed) {
  const rt::CubeChain chain = rt::CubeChain::Read(path);
  std::mt19937 rng(seed);
  std::printf("{\"levels\": %d, \"size\": %d, \"samples\": [\n", chain.Levels(), chain.Size());
  int written = 0;
  while (written < count) {
    const rt::Vec3 d = RandomDirection(rng);
    const double r = std::uniform_real_distribution<double>(0, 1)(rng);
    const double level = chain.RoughnessToLevel(r);
    const int lo = int(level), hi = lo + 1 < chain.Levels() ? lo + 1 : lo;
    if (!ClearOfTexelEdges(chain, d, r, 0.1)) continue;
    std::printf("  {");
    Print("d", d);
    std::printf("\"roughness\": %.9g, ", r);
    Print("value", chain.Sample(d, r));
    Print("lo", chain.SampleLevel(d, lo));
    Print("hi", chain.SampleLevel(d, hi));
    Print("wrong_face", chain.Sample({-d[0], d[1], d[2]}, r));         // +X and −X swapped
    Print("wrong_flip", chain.Sample({d[0], -d[1], d[2]}, r), false);  // rows flipped on upload
    std::printf("}%s\n", ++written < count ? "," : "");
  }
  std::printf("]}\n");
  return 0;
}

int ChainAt(const std::string& path, double margin) {
  const rt::CubeChain chain = rt::CubeChain::Read(path);
  double d[3], r;
  while (std::cin >> d[0] >> d[1] >> d[2] >> r) {
    const rt::Vec3 v{d[0], d[1], d[2]};
    const double level = chain.RoughnessToLevel(r);
    const int lo = int(level), hi = lo + 1 < chain.Levels() ? lo + 1 : lo;
    const rt::Rgb s = chain.Sample(v, r), a = chain.SampleLevel(v, lo), b = chain.SampleLevel(v, hi);
    std::printf("%.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %d\n", s[0], s[1], s[2], a[0], a[1], a[2], b[0], b[1], b[2],
                ClearOfTexelEdges(chain, v, r, margin) ? 1 : 0);
  }
  return 0;
}

int Irradiance(const std::string& json) {
  const rt::ProbeFile file = rt::ProbeFile::Read(json);
  double p[3], n[3];
  while (std::cin >> p[0] >> p[1] >> p[2] >> n[0] >> n[1] >> n[2]) {
    const rt::Rgb e = file.Irradiance(0, {p[0], p[1], p[2]}, {n[0], n[1], n[2]});
    std::printf("%.9g %.9g %.9g\n", e[0], e[1], e[2]);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "probes" && argc == 5) return Probes(argv[2], std::stoi(argv[3]), unsigned(std::stoul(argv[4])));
    if (mode == "chain" && argc == 5) return Chain(argv[2], std::stoi(argv[3]), unsigned(std::stoul(argv[4])));
    if (mode == "irradiance" && argc == 3) return Irradiance(argv[2]);
    if (mode == "chainat" && argc == 4) return ChainAt(argv[2], std::stod(argv[3]));
    std::fprintf(stderr, "usage: browser_reference probes|chain FILE COUNT SEED | irradiance NAME.json | chainat NAME.ktx2 MARGIN\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "browser_reference: %s\n", e.what());
    return 1;
  }
}

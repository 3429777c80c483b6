#pragma once
// What a ray that leaves the scene sees: an environment map in any layout (times an intensity,
// turned by a yaw about +Y) or a constant colour, plus the bake's ambient light (a constant
// colour from every direction, blocked by geometry like the sky). Importance-sampled in
// proportion to luminance × texel solid angle, from two tables: the map's peaks (below), at the
// map's own resolution, drawn with probability equal to their share of the luminance; the rest,
// a sampling copy of the map with its peaks black (the copy itself up to 8k texels, else its
// footprint reduction to a 128×64 lat-long, by exact block means where the map's texels tile it,
// whose 128 KB table stays in cache: tables of 512 KB and 3 MB left the bake waiting on their
// misses), a texel by Walker's alias table (O(1)), then a point uniform in the texel's pixel
// square. The peaks' own draws in Draw use an alias table too. pdf(d) = share · P_peak(texel) / J(d) +
// (1 − share) · P_rest(copy texel) / J_copy(d), J = dω/dA. Radiance is always read from the full
// map. (A copy of the whole map made a one-texel 30,000-nit sun a sixteenth of a copy texel: a
// draw found it one time in sixteen, and the surfaces it lit were that noisy.)
//
// For the probes' own view of the sky (probe_bake.h): the map's exact SH projection, and its
// peaks, the map's texels more than kPeakContrast times brighter than the sphere's mean (a sun, a
// studio's lamps), with a table of their own for stratified draws.
#include <algorithm>
#include <optional>
#include <vector>

#include "probebake/core/random.h"
#include "probebake/sh/coeffs.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

class Environment {
 public:
  Environment() = default;  // black
  // A map (read and sanitised by the caller) times `intensity`, turned by `yawDegrees`, plus ambient.
  Environment(EnvMap map, double intensity, double yawDegrees, const Vec3& ambient);
  // A constant colour (colour + ambient).
  Environment(const Vec3& color, const Vec3& ambient);

  Vec3 Radiance(const Vec3& unitDirection) const;
  // Radiance outside the peaks (below), 0 inside them.
  Vec3 RadianceOutsidePeaks(const Vec3& unitDirection) const;
  bool IsBlack() const { return black_; }

  struct Sample {
    Vec3 direction;
    double pdf = 0;          // per steradian
    Vec3 radiance{0, 0, 0};  // DrawPeak only: Radiance(direction), the drawn texel's
  };
  // Nullopt when the sample fell where the map has no texels (beyond a disc map's rim). `u` picks
  // the texel; Prefetch(u) first lets the caller hide the table read behind other work (the
  // table misses cache, and the miss was a tenth of a probe bake).
  std::optional<Sample> Draw(double u, Rng& rng) const;
  inline void Prefetch(double u) const;  // environment_detail.h (a compiler builtin: not installed)
  double Pdf(const Vec3& unitDirection) const;

  // ∫ Radiance(d) Y_i(d) dω, exactly for the map as Radiance reads it (ProjectEnvMap: each texel
  // constant over its solid angle), times the intensity, turned by the yaw, plus the ambient.
  ShCoeffs Projection(int coeffs) const;

  // The peaks: the map's texels whose luminance (times the intensity, plus the ambient's) exceeds
  // kPeakContrast × the sphere's mean. Uniform probe rays sample the rest of the sky well (its
  // contrast is at most kPeakContrast); the peaks are sampled by DrawPeak.
  static constexpr double kPeakContrast = 16.0;
  // The part of Projection that the peaks' texels make (as ProjectEnvMap: each texel's value ×
  // its solid angle × Y at its centre).
  ShCoeffs PeakProjection(int coeffs) const;
  bool HasPeaks() const { return !peakTexels_.empty(); }
  // The sky outside the peaks (Radiance, 0 in the peaks) averaged over the texels of a lat-long
  // of `texels` to 2 × `texels` texels (fewer if the sampling copy has fewer), each the exact
  // mean over its footprint, in the map's own frame: for the probes' control variate. Read it
  // with the direction MapFrame gives.
  EnvMap MeanOutsidePeaks(int texels) const;
  Vec3 MapFrame(const Vec3& d) const { return ToMap(d); }
  // A direction inside the peaks with density `pdf` over them (∫_peaks pdf = 1): the texel at `u`
  // of the peaks' cumulative distribution by luminance × solid angle (u stratified by the caller
  // spreads the draws over every peak in proportion), a point uniform in its pixel square.
  // Nullopt beyond a disc map's rim.
  std::optional<Sample> DrawPeak(double u, Rng& rng) const;

 private:
  Vec3 ToMap(const Vec3& d) const { return {cosYaw_ * d.x - sinYaw_ * d.z, d.y, sinYaw_ * d.x + cosYaw_ * d.z}; }
  Vec3 FromMap(const Vec3& d) const { return {cosYaw_ * d.x + sinYaw_ * d.z, d.y, -sinYaw_ * d.x + cosYaw_ * d.z}; }
  static size_t TexelIndex(const EnvMap& m, const TexelPoint& p);
  // The sampling copy of a larger map: its 128 KB alias table stays in cache (at 256×128 its
  // 512 KB table missed cache on most draws once the peaks had their own table).
  static constexpr int kSamplingWidth = 128, kSamplingHeight = 64;
  double FindPeaks();  // returns the peaks' luminance × solid angle
  // The map outside its peaks reduced to a lat-long of width × height by exact block means, or
  // nullopt unless the map is a lat-long whose texels tile that one's.
  std::optional<EnvMap> BlockMeanOutsidePeaks(int width, int height) const;
  void MarkTexelsNearPeaks();
  double PeakPdf(const Vec3& mapDirection) const;                          // of DrawPeak
  double PeakPdfAt(const TexelPoint& mapPoint, double mapJacobian) const;  // the same at a point of the map
  // A point uniform in the pixel square of the peaks' texel `at`, drawn with `probability` (and,
  // if asked, that point of the map and its Jacobian).
  std::optional<Sample> PeakTexelSample(size_t at, double probability, Rng& rng, TexelPoint* point = nullptr, double* pointJacobian = nullptr) const;
  double RestPdf(const Vec3& mapDirection) const;  // of the alias table
  // The density of Draw from the alias table's: plus the peaks' where the texel may overlap one.
  double WithPeaks(double restPdf, size_t samplingTexel, const TexelPoint& samplingPoint, double samplingJacobian, const Vec3& mapDirection) const;

  std::optional<EnvMap> map_, sampling_;
  double intensity_ = 1.0, cosYaw_ = 1.0, sinYaw_ = 0.0;
  Vec3 constant_{0, 0, 0};  // the colour (no map) or the ambient (with a map)
  bool black_ = true;
  struct AliasEntry {        // 16 bytes: one memory read per draw
    float probability;       // of this texel
    float aliasProbability;  // of its alias
    float keep;              // take this texel when u < keep, else the alias
    uint32_t alias;
  };
  static std::vector<AliasEntry> AliasTable(const std::vector<double>& probability);
  std::vector<AliasEntry> alias_;      // per texel of the sampling copy
  std::vector<AliasEntry> peakAlias_;  // per peak texel, in peakTexels_'s order (Draw's)
  // For a lat-long sampling copy: sin and cos of each row's and column's first edge, so a point
  // inside a texel needs only short Taylor series (its offset is under one texel, π/128).
  std::vector<Vec2> rowSinCos_, columnSinCos_;
  double texelTheta_ = 0, texelPhi_ = 0;  // a texel's extent in θ and φ
  // The peaks' texels of the map, in the order they are drawn in, with their cumulative
  // probability (normalised to 1 over the peaks); (texel, its place in that order) sorted by
  // texel; a flag per texel of the map (empty without peaks).
  std::vector<uint32_t> peakTexels_;
  std::vector<std::pair<uint32_t, uint32_t>> peakSlot_;
  std::vector<double> peakCumulative_;
  std::vector<bool> inPeak_;
  std::vector<bool> nearPeak_;  // per texel of the sampling copy
  double peakShare_ = 0.0;      // of Draw's samples taken from the peaks' table
  // The map's pixel coordinates are the sampling copy's times this (a lat-long reduced by whole
  // blocks, or 1 for the map itself), so neither pdf needs the other's direction look-up; 0: not so.
  int blockFactor_ = 0;
};

}  // namespace probebake

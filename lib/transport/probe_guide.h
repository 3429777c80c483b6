#pragma once
// A probe's own guide for its rays: a piecewise-constant density over the sphere, learnt from a
// pilot of its uniform rays, that the rest of its rays are drawn from (path guiding at the
// probe; Müller et al. 2017 learn such a distribution per region, here one per probe).
//
// The sphere is cut into rows × 2·rows bins of equal solid angle 4π/B in the equal-area
// cylindrical map of the probe's own frame (the unturned Fibonacci set's: u = (1 − z)/2,
// v = φ / 2π), where the spherical Fibonacci set is a lattice. Each pilot ray records the size of
// the term it adds to the estimate (|luminance|); a bin's value is the mean of its rays' (a bin
// none fell in takes the mean of all), h_b its share of the total. The draws' density is the
// defensive mixture
//   p(d) = (a / B + (1 − a) h_b) · B / 4π     for d in bin b,
// a fraction a of it uniform, so a ray's weight 1 / p never exceeds 4π / a: a bin the pilot
// missed is still sampled at a times the uniform density. A point (u, v) of the unit square,
// uniform, is warped to a direction of density p by inverting the rows' marginal and then the
// row's conditional distribution (each linear inside a bin), which keeps a stratified set of
// points stratified.
#include <vector>

#include "probebake/core/math.h"

namespace probebake {

class ProbeGuide {
 public:
  // Bins for a pilot of `pilotRays` rays: about two rays a bin.
  explicit ProbeGuide(int pilotRays);
  // A pilot ray in direction `local` (the probe's own frame, unit) added a term of size `value` ≥ 0.
  void Record(const Vec3& local, double value);
  // Builds the density with `uniformShare` = a; false (no density) when no ray recorded a term
  // (a clear view, a black sky): nothing to guide by.
  bool Build(double uniformShare);

  struct Draw {
    Vec3 local;  // in the probe's own frame
    double pdf;  // per steradian
  };
  // The direction (u, v) ∈ [0, 1)² warps to, with its density.
  Draw Warp(double u, double v) const;
  double Pdf(const Vec3& local) const;

  // The map of the probe's own frame to the unit square and back (equal-area cylindrical).
  static Vec2 DirectionToSquare(const Vec3& local);
  static Vec3 SquareToDirection(const Vec2& uv);

 private:
  int Bin(const Vec2& uv) const;
  int rows_, columns_;
  std::vector<double> sum_;
  std::vector<int> count_;
  std::vector<double> probability_;       // per bin, rows × columns
  std::vector<double> rowCumulative_;     // rows + 1 entries
  std::vector<double> columnCumulative_;  // per row, columns + 1 entries, conditional on the row
};

}  // namespace probebake

#pragma once
// One interface for the things that emit: the punctual lights (light_directional, light_point,
// light_spot), the emissive triangles (emitters.h) and any light a caller adds to a LightSet
// (light_set.h). The integrator, the surface cache and the probes' own deltas sample lights only
// through it. The sky stays apart (environment.h): its draw is split in two (its table entry is
// fetched a stage early, the table misses cache) and its radiance is read only for clear shadow
// rays; neither fits a call that returns a whole sample.
//
// Estimators (x the receiver, c = n·ωi its cosine, the bounce cosine-weighted with pdf c/π):
//   delta        L_direct += f · E · c, E the illuminance the light gives a surface facing it;
//   surface      rays hit the light as scene geometry too, so the draw is weighed against the
//                bounce's hits by the power heuristic: f · Le · c/p · p² / (p² + (c/π)²);
//   invisible    rays pass through it: f · Le · c / p.
// p is the solid-angle pdf, kept as a ratio p = pdfAreaD2 / cosLight (pdf per unit area × d², over
// the cosine at the light), so that the weight needs one division (PowerHeuristicOverPdf).
#include "probebake/core/random.h"
#include "probebake/scene/scene.h"

namespace probebake {

enum class LightKind : uint8_t { Delta, Surface, Invisible };

// Where a light is sampled from: a surface point with its normal, or a probe (normal 0).
struct LightSampleContext {
  Vec3 position;
  Vec3 normal{0, 0, 0};
  double minDistance = 0.0;  // an area light's points nearer than this (the ray offset) are not lit
};

struct LightSample {
  Vec3 towardLight{0, 1, 0};  // unit
  double distance = 0.0;      // to the light's point; INFINITY for a direction
  double shadowDistance = 0.0;
  Vec3 arrival{0, 0, 0};  // delta: illuminance (lux); else radiance
  double pdfAreaD2 = 0.0, cosLight = 1.0;
  bool lit = false;  // the light sends something to x along towardLight (before the receiver's cosine)
};

class LightSource {
 public:
  virtual ~LightSource() = default;
  LightKind Kind() const { return kind_; }
  // Does a probe see this light directly? (a bake description's "contribution": "indirect" says
  // the engine draws it at run time, so only its bounces are baked.)
  bool SeenByProbes() const { return seenByProbes_; }

  // One sample of the light from `at`, drawing what it needs from `rng` (a delta light nothing)
  // always in the same order.
  virtual LightSample Sample(const LightSampleContext& at, Rng& rng) const = 0;
  // The solid-angle pdf of Sample giving `direction` from `at` (0 for a delta light).
  virtual double Pdf(const LightSampleContext& at, const Vec3& direction) const = 0;
  // The power it emits, per channel (watts-ish: luminous intensity, lux or nits × the geometry),
  // for choosing among lights and for reports.
  virtual Vec3 Power() const = 0;

 protected:
  LightSource(LightKind kind, bool seenByProbes) : kind_(kind), seenByProbes_(seenByProbes) {}

 private:
  LightKind kind_;
  bool seenByProbes_;
};

// c/p × the power heuristic of the light's p against the bounce's c/π, written
// c·a·d²·cos / ((a·d²)² + (cos·c/π)²): one division.
inline double PowerHeuristicOverPdf(double c, const LightSample& s) {
  const double light = s.pdfAreaD2, bsdf = s.cosLight * c * kInvPi;
  return c * light * s.cosLight / (light * light + bsdf * bsdf);
}

// What a sample adds to the receiver, per unit of f · arrival: the estimators above.
inline double NextEventScale(LightKind kind, double c, const LightSample& s) {
  switch (kind) {
    case LightKind::Delta: return c;
    case LightKind::Surface: return PowerHeuristicOverPdf(c, s);
    case LightKind::Invisible: return c * s.cosLight / s.pdfAreaD2;
  }
  return 0.0;
}

}  // namespace probebake

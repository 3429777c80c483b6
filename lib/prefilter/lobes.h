#pragma once
// The reflection lobes of a roughness mip chain (../shared/CONVENTIONS.md "Roughness mip chains"):
// level k of N has perceptual roughness r_k = k/(N − 1), GGX α = r², and the Phong / Blinn-Phong
// exponent s = 2/α² − 2 for the same α. With the split-sum assumption n = v = r:
//   GGX          weight of a direction l: D(h) (n·l), h = (n + l)/|n + l|, sampled by D(h)(n·h)
//   Phong        (r·l)^s, sampled as a power-cosine lobe about r
//   Blinn-Phong  (n·h)^s (n·l)
// Each level stores Σ L w / Σ w over the lobe's weights w (the normalised convolution).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "probebake/core/math.h"

namespace probebake {

enum class LobeModel : uint8_t { Ggx, Phong, BlinnPhong };
std::optional<LobeModel> ParseLobeModel(const std::string& name);
const char* LobeModelName(LobeModel model);

inline double LevelRoughness(int level, int levels) { return levels > 1 ? double(level) / (levels - 1) : 0.0; }
inline double GgxAlpha(double roughness) { return roughness * roughness; }
inline double PhongExponent(double alpha) { return alpha > 0 ? 2.0 / (alpha * alpha) - 2.0 : 1e9; }

// GGX normal distribution D(h) for cos θ_h = nh.
inline double GgxD(double nh, double alpha) {
  const double a2 = alpha * alpha, d = nh * nh * (a2 - 1.0) + 1.0;
  return a2 / (kPi * d * d);
}

// The unnormalised weight of direction l for the output direction n (unit vectors). Every lobe is
// symmetric about n, so the weight is a function of c = n·l alone: with n = v, n·h = cos(θ/2),
// (n·h)² = (1 + c)/2.
inline double LobeWeightOfCosine(LobeModel model, double alpha, double c) {
  if (c <= 0.0) return 0.0;
  switch (model) {
    case LobeModel::Ggx: {
      const double a2 = alpha * alpha, d = a2 + 0.5 * (1.0 - c) * (1.0 - a2);  // GgxD's denominator with nh² = (1 + c)/2
      return a2 / (kPi * d * d) * c;
    }
    case LobeModel::Phong: return std::pow(std::min(c, 1.0), PhongExponent(alpha));  // r = n
    case LobeModel::BlinnPhong: return std::pow(0.5 * (1.0 + std::min(c, 1.0)), 0.5 * PhongExponent(alpha)) * c;
  }
  return 0.0;
}
inline double LobeWeight(LobeModel model, double alpha, const Vec3& n, const Vec3& l) { return LobeWeightOfCosine(model, alpha, glm::dot(n, l)); }

// An orthonormal frame (t, b, n) about the unit vector n (Duff et al. 2017); for n = +Z it is
// the identity.
void OrthonormalFrame(const Vec3& n, Vec3& t, Vec3& b);

// A direction about n drawn from the lobe from two uniforms, with its pdf per steradian of l.
struct LobeSample {
  Vec3 l;
  double pdf = 0;     // of l
  double weight = 0;  // the lobe's weight of l over pdf, up to a constant: what the estimator sums
};
LobeSample SampleLobe(LobeModel model, double alpha, const Vec3& n, double u1, double u2);

}  // namespace probebake

#include "bake/environment.h"

#include <algorithm>

#include "image/sanitize.h"
#include "resample/resample.h"

namespace probebake {

Environment::Environment(EnvMap map, double intensity, double yawDegrees, const Vec3& ambient)
    : map_(std::move(map)), intensity_(intensity), cosYaw_(std::cos(yawDegrees * kPi / 180.0)),
      sinYaw_(std::sin(yawDegrees * kPi / 180.0)), constant_(ambient) {
  const double texels = double(map_->Width()) * map_->Height() * map_->FaceCount();
  sampling_ = texels > 32768.0 ? Resample(*map_, Layout::LatLong, 256, 128) : *map_;
  const EnvMap& s = *sampling_;
  const int w = s.Width(), h = s.Height();
  const SolidAngleTable omega(s.layout, w, h);
  const double ambientY = 0.2126 * ambient.x + 0.7152 * ambient.y + 0.0722 * ambient.z;
  std::vector<double> probability(size_t(s.FaceCount()) * w * h);
  double total = 0.0;
  for (int f = 0; f < s.FaceCount(); ++f)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double y = intensity_ * Luminance(s.faces[f].Texel(i, j)) + ambientY;
        const double p = std::max(0.0, y) * omega.At(f, i, j);
        probability[(size_t(f) * h + j) * w + i] = p;
        total += p;
      }
  black_ = !(total > 0.0);
  for (double& p : probability) p = black_ ? 0.0 : p / total;
  // Vose's construction of the alias table.
  const size_t n = probability.size();
  std::vector<double> scaled(n);
  std::vector<uint32_t> small, large, alias(n);
  std::vector<double> keep(n, 1.0);
  for (size_t k = 0; k < n; ++k) {
    alias[k] = uint32_t(k);
    scaled[k] = probability[k] * double(n);
    (scaled[k] < 1.0 ? small : large).push_back(uint32_t(k));
  }
  while (!small.empty() && !large.empty()) {
    const uint32_t sm = small.back(), lg = large.back();
    small.pop_back();
    keep[sm] = scaled[sm];
    alias[sm] = lg;
    scaled[lg] -= 1.0 - scaled[sm];
    if (scaled[lg] < 1.0) {
      large.pop_back();
      small.push_back(lg);
    }
  }
  if (s.layout == Layout::LatLong) {
    for (int j = 0; j < h; ++j) rowSinCos_.push_back({std::sin(kPi * j / h), std::cos(kPi * j / h)});
    for (int i = 0; i < w; ++i) columnSinCos_.push_back({std::sin(kTwoPi * (double(i) / w - 0.5)), std::cos(kTwoPi * (double(i) / w - 0.5))});
    texelTheta_ = kPi / h;
    texelPhi_ = kTwoPi / w;
  }
  alias_.resize(n);
  for (size_t k = 0; k < n; ++k) alias_[k] = {float(probability[k]), float(probability[alias[k]]), float(keep[k]), alias[k]};
}

Environment::Environment(const Vec3& color, const Vec3& ambient) : constant_(color + ambient) {
  black_ = !(constant_.x > 0 || constant_.y > 0 || constant_.z > 0);
}

size_t Environment::TexelIndex(const EnvMap& m, const TexelPoint& p) {
  const int w = m.Width(), h = m.Height();
  const int i = std::clamp(int(p.x), 0, w - 1), j = std::clamp(int(p.y), 0, h - 1);
  return (size_t(p.face) * h + j) * w + i;
}

Vec3 Environment::Radiance(const Vec3& d) const {
  if (!map_) return constant_;
  const TexelPoint p = DirectionToTexelPoint(map_->layout, map_->Width(), map_->Height(), ToMap(d));
  const int i = std::clamp(int(p.x), 0, map_->Width() - 1), j = std::clamp(int(p.y), 0, map_->Height() - 1);
  const float* t = map_->faces[p.face].Texel(i, j);
  return intensity_ * Vec3(t[0], t[1], t[2]) + constant_;
}

std::optional<Environment::Sample> Environment::Draw(double u1, Rng& rng) const {
  if (black_) return std::nullopt;
  const double u2 = rng.Uniform();
  if (!map_) {  // uniform over the sphere
    const double z = 1.0 - 2.0 * u1, r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = kTwoPi * u2;
    return Sample{{r * std::cos(phi), r * std::sin(phi), z}, 1.0 / kFourPi};
  }
  const size_t n = alias_.size();
  size_t k = std::min(n - 1, size_t(u1 * double(n)));
  const AliasEntry& e = alias_[k];
  const bool aliased = rng.Uniform() >= e.keep;  // selects, not a branch: it goes either way at random
  k = aliased ? e.alias : k;
  const double probability = aliased ? e.aliasProbability : e.probability;
  if (probability <= 0.0) return std::nullopt;
  const EnvMap& s = *sampling_;
  const int w = s.Width(), h = s.Height();
  // One 32-bit division for the row (the table has at most 6 · 256 · 128 entries), none for the face
  // of a single-face map: divisions are most of this function's cost otherwise.
  const uint32_t faceTexels = uint32_t(w) * uint32_t(h);
  const int face = s.FaceCount() == 1 ? 0 : int(uint32_t(k) / faceTexels);
  const uint32_t rest = uint32_t(k) - uint32_t(face) * faceTexels;
  const int j = int(rest / uint32_t(w)), i = int(rest - uint32_t(j) * uint32_t(w));
  const double u3 = rng.Uniform();
  if (!rowSinCos_.empty()) {
    // θ = θ_j + a, φ = φ_i + b with a, b under one texel: sin and cos by angle addition.
    const double a = u3 * texelTheta_, b = u2 * texelPhi_;
    auto sinCos = [](double x, double& sn, double& cs) {
      const double x2 = x * x;  // Taylor series; products by the reciprocals, not divisions
      sn = x * (1.0 - x2 * (1.0 / 6.0) * (1.0 - x2 * (1.0 / 20.0) * (1.0 - x2 * (1.0 / 42.0))));
      cs = 1.0 - x2 * 0.5 * (1.0 - x2 * (1.0 / 12.0) * (1.0 - x2 * (1.0 / 30.0) * (1.0 - x2 * (1.0 / 56.0))));
    };
    double sa, ca, sb, cb;
    sinCos(a, sa, ca);
    sinCos(b, sb, cb);
    const double sinTheta = rowSinCos_[j].x * ca + rowSinCos_[j].y * sa, cosTheta = rowSinCos_[j].y * ca - rowSinCos_[j].x * sa;
    const double sinPhi = columnSinCos_[i].x * cb + columnSinCos_[i].y * sb, cosPhi = columnSinCos_[i].y * cb - columnSinCos_[i].x * sb;
    const double jacobian = texelPhi_ * texelTheta_ * sinTheta;  // LatLongJacobian
    if (jacobian <= 0.0) return std::nullopt;
    return Sample{FromMap({cosPhi * sinTheta, cosTheta, sinPhi * sinTheta}), probability / jacobian};
  }
  const TexelPoint p{face, i + u2, j + u3};
  const double jacobian = TexelJacobian(s.layout, w, h, p);
  if (jacobian <= 0.0) return std::nullopt;  // beyond a disc map's rim
  return Sample{FromMap(TexelPointToDirection(s.layout, w, h, p)), probability / jacobian};
}

double Environment::Pdf(const Vec3& d) const {
  if (black_) return 0.0;
  if (!map_) return 1.0 / kFourPi;
  const EnvMap& s = *sampling_;
  const TexelPoint p = DirectionToTexelPoint(s.layout, s.Width(), s.Height(), ToMap(d));
  const double jacobian = TexelJacobian(s.layout, s.Width(), s.Height(), p);
  return jacobian > 0.0 ? alias_[TexelIndex(s, p)].probability / jacobian : 0.0;
}

}  // namespace probebake

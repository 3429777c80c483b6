#include "bake/environment.h"

#include <algorithm>

#include "image/sanitize.h"

namespace probebake {

Environment::Environment(EnvMap map, double intensity, double yawDegrees, const Vec3& ambient)
    : map_(std::move(map)), intensity_(intensity), cosYaw_(std::cos(yawDegrees * kPi / 180.0)),
      sinYaw_(std::sin(yawDegrees * kPi / 180.0)), constant_(ambient) {
  const int w = map_->Width(), h = map_->Height();
  const SolidAngleTable omega(map_->layout, w, h);
  const double ambientY = 0.2126 * ambient.x + 0.7152 * ambient.y + 0.0722 * ambient.z;
  probability_.resize(size_t(map_->FaceCount()) * w * h);
  double total = 0.0;
  for (int f = 0; f < map_->FaceCount(); ++f)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double y = intensity_ * Luminance(map_->faces[f].Texel(i, j)) + ambientY;
        const double p = std::max(0.0, y) * omega.At(f, i, j);
        probability_[(size_t(f) * h + j) * w + i] = p;
        total += p;
      }
  black_ = !(total > 0.0);
  cdf_.resize(probability_.size());
  double run = 0.0;
  for (size_t k = 0; k < probability_.size(); ++k) {
    probability_[k] = black_ ? 0.0 : probability_[k] / total;
    run += probability_[k];
    cdf_[k] = run;
  }
  if (!cdf_.empty()) cdf_.back() = 1.0;
}

Environment::Environment(const Vec3& color, const Vec3& ambient) : constant_(color + ambient) {
  black_ = !(constant_.x > 0 || constant_.y > 0 || constant_.z > 0);
}

size_t Environment::TexelIndex(const TexelPoint& p) const {
  const int w = map_->Width(), h = map_->Height();
  const int i = std::clamp(int(p.x), 0, w - 1), j = std::clamp(int(p.y), 0, h - 1);
  return (size_t(p.face) * h + j) * w + i;
}

Vec3 Environment::Radiance(const Vec3& d) const {
  if (!map_) return constant_;
  const Vec3 m = ToMap(d);
  const TexelPoint p = DirectionToTexelPoint(map_->layout, map_->Width(), map_->Height(), m);
  const size_t k = TexelIndex(p);
  const float* t = map_->faces[p.face].Data() + (k - size_t(p.face) * map_->Width() * map_->Height()) * 4;
  return intensity_ * Vec3(t[0], t[1], t[2]) + constant_;
}

std::optional<Environment::Sample> Environment::Draw(double u1, double u2) const {
  if (black_) return std::nullopt;
  if (!map_) {  // uniform over the sphere
    const double z = 1.0 - 2.0 * u1, r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = kTwoPi * u2;
    return Sample{{r * std::cos(phi), r * std::sin(phi), z}, 1.0 / kFourPi};
  }
  const size_t k = size_t(std::upper_bound(cdf_.begin(), cdf_.end(), u1) - cdf_.begin());
  if (k >= cdf_.size() || probability_[k] <= 0.0) return std::nullopt;
  // The rest of u1 places the point across the texel; u2 down it.
  const double below = k > 0 ? cdf_[k - 1] : 0.0;
  const double ux = std::clamp((u1 - below) / probability_[k], 0.0, 1.0 - 1e-12);
  const int w = map_->Width(), h = map_->Height();
  const int face = int(k / (size_t(w) * h)), rest = int(k % (size_t(w) * h));
  const TexelPoint p{face, rest % w + ux, rest / w + u2};
  const double jacobian = TexelJacobian(map_->layout, w, h, p);
  if (jacobian <= 0.0) return std::nullopt;  // beyond a disc map's rim
  return Sample{FromMap(TexelPointToDirection(map_->layout, w, h, p)), probability_[k] / jacobian};
}

double Environment::Pdf(const Vec3& d) const {
  if (black_) return 0.0;
  if (!map_) return 1.0 / kFourPi;
  const Vec3 m = ToMap(d);
  const TexelPoint p = DirectionToTexelPoint(map_->layout, map_->Width(), map_->Height(), m);
  const double jacobian = TexelJacobian(map_->layout, map_->Width(), map_->Height(), p);
  return jacobian > 0.0 ? probability_[TexelIndex(p)] / jacobian : 0.0;
}

}  // namespace probebake

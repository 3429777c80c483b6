#include "probebake/transport/environment.h"

#include <algorithm>

#include "probebake/image/sanitize.h"
#include "probebake/resample/resample.h"
#include "probebake/sh/projection.h"
#include "probebake/sh/rotation.h"

namespace probebake {

namespace {

struct TexelIndex {
  int face, i, j;
};

// Texel k = (face · height + j) · width + i of map m, as face, column and row. Only peak texels are
// decoded so, and a map with peaks is not empty: the static analyzer cannot see that, and takes the
// path where EnvMap::Width() is 0 for a map without faces.
TexelIndex PeakTexelIndex(const EnvMap& m, uint32_t k) {
  const uint32_t w = uint32_t(m.Width()), faceTexels = w * uint32_t(m.Height());
  const uint32_t rest = k % faceTexels;  // NOLINT(clang-analyzer-core.DivideZero)
  return {int(k / faceTexels), int(rest % w), int(rest / w)};
}

}  // namespace

Environment::Environment(EnvMap map, double intensity, double yawDegrees, const Vec3& ambient)
    : map_(std::move(map)),
      intensity_(intensity),
      cosYaw_(std::cos(yawDegrees * kPi / 180.0)),
      sinYaw_(std::sin(yawDegrees * kPi / 180.0)),
      constant_(ambient) {
  const double peakMass = FindPeaks();
  // The sampling copy holds the rest: the map with its peaks black (they have their own table).
  const double texels = double(map_->Width()) * map_->Height() * map_->FaceCount();
  const bool reduce = texels > double(kSamplingWidth) * kSamplingHeight;
  if (reduce) sampling_ = BlockMeanOutsidePeaks(kSamplingWidth, kSamplingHeight);
  if (sampling_) blockFactor_ = map_->Width() / kSamplingWidth;
  std::optional<EnvMap> rest;
  if (!sampling_ && !peakTexels_.empty()) {
    rest = *map_;
    for (uint32_t k : peakTexels_) {
      const auto [face, i, j] = PeakTexelIndex(*map_, k);
      float* t = rest->faces[face].Texel(i, j);
      t[0] = t[1] = t[2] = 0.0f;
    }
  }
  if (!sampling_) {
    const EnvMap& source = rest ? *rest : *map_;
    sampling_ = reduce ? Resample(source, Layout::LatLong, kSamplingWidth, kSamplingHeight) : source;
    if (!reduce) blockFactor_ = 1;  // the copy is the map
    rest.reset();
  }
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
  black_ = !(total > 0.0) && peakTexels_.empty();
  peakShare_ = peakTexels_.empty() ? 0.0 : total > 0.0 ? peakMass / (peakMass + total) : 1.0;
  for (double& p : probability) p = total > 0.0 ? p / total : 0.0;
  MarkTexelsNearPeaks();
  alias_ = AliasTable(probability);
  std::vector<double> peakProbability(peakTexels_.size());
  for (size_t k = 0; k < peakTexels_.size(); ++k) peakProbability[k] = peakCumulative_[k] - (k > 0 ? peakCumulative_[k - 1] : 0.0);
  peakAlias_ = AliasTable(peakProbability);
  if (s.layout == Layout::LatLong) {
    for (int j = 0; j < h; ++j) rowSinCos_.push_back({std::sin(kPi * j / h), std::cos(kPi * j / h)});
    for (int i = 0; i < w; ++i) columnSinCos_.push_back({std::sin(kTwoPi * (double(i) / w - 0.5)), std::cos(kTwoPi * (double(i) / w - 0.5))});
    texelTheta_ = kPi / h;
    texelPhi_ = kTwoPi / w;
  }
}

std::vector<Environment::AliasEntry> Environment::AliasTable(const std::vector<double>& probability) {
  // Vose's construction.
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
  std::vector<AliasEntry> table(n);
  for (size_t k = 0; k < n; ++k) table[k] = {float(probability[k]), float(probability[alias[k]]), float(keep[k]), alias[k]};
  return table;
}

std::optional<EnvMap> Environment::BlockMeanOutsidePeaks(int width, int height) const {
  // A lat-long whose texels are whole blocks of the target's: each target texel is exactly the
  // mean of its block, each source texel weighted by its row's solid angle (what the exact
  // footprint mean of a Resample gives, without its general clipping: that took a tenth of a
  // default probe bake), the peaks' texels counted as black.
  const EnvMap& m = *map_;
  if (m.layout != Layout::LatLong || m.Width() % width != 0 || m.Height() % height != 0 || m.Width() / width != m.Height() / height)
    return std::nullopt;
  const int f = m.Width() / width;
  const SolidAngleTable omega(Layout::LatLong, m.Width(), m.Height());
  EnvMap out = MakeEnvMap(Layout::LatLong, width, height);
  std::vector<double> sum(size_t(width) * 3);
  for (int j = 0; j < height; ++j) {
    std::fill(sum.begin(), sum.end(), 0.0);
    double rows = 0.0;
    for (int jj = j * f; jj < (j + 1) * f; ++jj) {
      const double w = omega.At(0, 0, jj);
      rows += w;
      for (int ii = 0; ii < m.Width(); ++ii) {
        if (!inPeak_.empty() && inPeak_[size_t(jj) * m.Width() + ii]) continue;
        const float* t = m.faces[0].Texel(ii, jj);
        double* s = &sum[size_t(ii / f) * 3];
        for (int c = 0; c < 3; ++c) s[c] += w * t[c];
      }
    }
    const double norm = 1.0 / (rows * f);
    for (int i = 0; i < width; ++i) {
      float* t = out.faces[0].Texel(i, j);
      for (int c = 0; c < 3; ++c) t[c] = float(sum[size_t(i) * 3 + c] * norm);  // alpha stays 1
    }
  }
  return out;
}

double Environment::FindPeaks() {
  // On the full map, as Radiance reads it: a peak's texel is constant, so a draw inside it
  // carries its share exactly (on the sampling copy a one-texel sun would fill a sixteenth of a
  // texel, and draws would find it or miss it by chance).
  const EnvMap& m = *map_;
  const int w = m.Width(), h = m.Height();
  const SolidAngleTable omega(m.layout, w, h);
  const double ambientY = 0.2126 * constant_.x + 0.7152 * constant_.y + 0.0722 * constant_.z;
  std::vector<double> density(size_t(m.FaceCount()) * w * h, 0.0);  // luminance per texel
  double total = 0.0;
  for (int f = 0; f < m.FaceCount(); ++f)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double y = std::max(0.0, intensity_ * Luminance(m.faces[f].Texel(i, j)) + ambientY);
        density[(size_t(f) * h + j) * w + i] = y;
        total += y * omega.At(f, i, j);
      }
  if (!(total > 0.0)) return 0.0;
  inPeak_.assign(density.size(), false);
  // The peaks' texels in the order of a Morton curve over each face, so that draws stratified
  // along their cumulative distribution are stratified over each lamp in two dimensions (in
  // row order, the strata were rows, and a lamp's edge across them kept the error at 1/M).
  std::vector<std::pair<uint64_t, uint32_t>> order;
  for (int f = 0; f < m.FaceCount(); ++f)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const size_t k = (size_t(f) * h + j) * w + i;
        if (omega.At(f, i, j) > 0.0 && density[k] * kFourPi > kPeakContrast * total) {
          inPeak_[k] = true;
          uint64_t code = 0;
          for (int b = 0; b < 16; ++b) code |= uint64_t((uint32_t(i) >> b) & 1u) << (2 * b) | uint64_t((uint32_t(j) >> b) & 1u) << (2 * b + 1);
          order.push_back({uint64_t(f) << 32 | code, uint32_t(k)});
        }
      }
  std::sort(order.begin(), order.end());
  double peakTotal = 0.0;
  for (const auto& [code, k] : order) {
    const int f = int(k / (uint32_t(w) * uint32_t(h))), j = int(k % (uint32_t(w) * uint32_t(h)) / uint32_t(w)), i = int(k % uint32_t(w));
    peakSlot_.push_back({k, uint32_t(peakTexels_.size())});
    peakTexels_.push_back(k);
    peakTotal += density[k] * omega.At(f, i, j);
    peakCumulative_.push_back(peakTotal);
  }
  for (double& c : peakCumulative_) c /= peakTotal;
  std::sort(peakSlot_.begin(), peakSlot_.end());
  if (peakTexels_.empty()) inPeak_.clear();
  return peakTotal;
}

void Environment::MarkTexelsNearPeaks() {
  // The sampling copy's texels that a peak texel may overlap: those of its corners and centre
  // and, where the copy is a reduction, their neighbours (a lat-long copy: columns wrap).
  if (peakTexels_.empty()) return;
  const EnvMap& m = *map_;
  const EnvMap& s = *sampling_;
  nearPeak_.assign(size_t(s.FaceCount()) * s.Width() * s.Height(), false);
  const bool same = s.layout == m.layout && s.Width() == m.Width() && s.Height() == m.Height();
  for (uint32_t k : peakTexels_) {
    if (same) {
      nearPeak_[k] = true;
      continue;
    }
    const auto [face, i, j] = PeakTexelIndex(m, k);
    for (const Vec2 at : {Vec2(0.5, 0.5), Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(0.0, 1.0), Vec2(1.0, 1.0)}) {
      const TexelPoint p{face, i + std::clamp(at.x, 1e-6, 1.0 - 1e-6), j + std::clamp(at.y, 1e-6, 1.0 - 1e-6)};
      const TexelPoint q = DirectionToTexelPoint(s.layout, s.Width(), s.Height(), TexelPointToDirection(m.layout, m.Width(), m.Height(), p));
      const int ci = std::clamp(int(q.x), 0, s.Width() - 1), cj = std::clamp(int(q.y), 0, s.Height() - 1);
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int jj = std::clamp(cj + dj, 0, s.Height() - 1),
                    ii = (ci + di + s.Width()) % s.Width();  // NOLINT(clang-analyzer-core.DivideZero): see PeakTexelIndex
          nearPeak_[(size_t(q.face) * s.Height() + jj) * s.Width() + ii] = true;
        }
    }
  }
}

double Environment::PeakPdf(const Vec3& mapDirection) const {
  const EnvMap& m = *map_;
  const TexelPoint p = DirectionToTexelPoint(m.layout, m.Width(), m.Height(), mapDirection);
  return PeakPdfAt(p, TexelJacobian(m.layout, m.Width(), m.Height(), p));
}

double Environment::PeakPdfAt(const TexelPoint& p, double jacobian) const {
  const size_t k = TexelIndex(*map_, p);
  if (!inPeak_[k]) return 0.0;
  const size_t at = std::lower_bound(peakSlot_.begin(), peakSlot_.end(), std::pair<uint32_t, uint32_t>(uint32_t(k), 0u))->second;
  const double probability = peakCumulative_[at] - (at > 0 ? peakCumulative_[at - 1] : 0.0);
  return jacobian > 0.0 ? probability / jacobian : 0.0;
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

Vec3 Environment::RadianceOutsidePeaks(const Vec3& d) const {
  if (!map_) return constant_;
  const TexelPoint p = DirectionToTexelPoint(map_->layout, map_->Width(), map_->Height(), ToMap(d));
  if (!inPeak_.empty() && inPeak_[TexelIndex(*map_, p)]) return {0, 0, 0};
  const int i = std::clamp(int(p.x), 0, map_->Width() - 1), j = std::clamp(int(p.y), 0, map_->Height() - 1);
  const float* t = map_->faces[p.face].Texel(i, j);
  return intensity_ * Vec3(t[0], t[1], t[2]) + constant_;
}

std::optional<Environment::Sample> Environment::Draw(double u1, Rng& rng) const {
  if (black_) return std::nullopt;
  const double u2 = rng.Uniform();
  if (!map_) {  // uniform over the sphere
    const double z = 1.0 - 2.0 * u1, r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = kTwoPi * u2;
    return Sample{{r * std::cos(phi), r * std::sin(phi), z}, 1.0 / kFourPi, {}};
  }
  if (u1 < peakShare_) {  // a peak, from its own alias table (DrawPeak's binary search was a tenth of the path tracer)
    const size_t n = peakAlias_.size();
    size_t at = std::min(n - 1, size_t(u1 / peakShare_ * double(n)));
    const AliasEntry& e = peakAlias_[at];
    const bool aliased = rng.Uniform() >= e.keep;
    at = aliased ? e.alias : at;
    TexelPoint p;
    double jacobian = 0.0;
    auto sample = PeakTexelSample(at, aliased ? e.aliasProbability : e.probability, rng, &p, &jacobian);
    if (!sample) return sample;
    double rest;
    if (blockFactor_ > 0) {  // the copy's texel under the map's point, without the direction's arctangents
      const double f = blockFactor_;
      const EnvMap& s = *sampling_;
      const TexelPoint q{p.face, p.x / f, p.y / f};
      rest = alias_[TexelIndex(s, q)].probability / (jacobian * f * f);
    } else {
      rest = RestPdf(ToMap(sample->direction));
    }
    sample->pdf = peakShare_ * sample->pdf + (1.0 - peakShare_) * rest;
    return sample;
  }
  if (peakShare_ > 0.0) u1 = (u1 - peakShare_) / (1.0 - peakShare_);
  const size_t n = alias_.size();
  size_t k = std::min(n - 1, size_t(u1 * double(n)));
  const AliasEntry& e = alias_[k];
  const bool aliased = rng.Uniform() >= e.keep;  // selects, not a branch: it goes either way at random
  k = aliased ? e.alias : k;
  const double probability = aliased ? e.aliasProbability : e.probability;
  if (probability <= 0.0) return std::nullopt;
  const EnvMap& s = *sampling_;
  const int w = s.Width(), h = s.Height();
  // One 32-bit division for the row (the table has at most 6 · 128 · 64 entries), none for the face
  // of a single-face map: divisions are most of this function's cost otherwise.
  const uint32_t faceTexels = uint32_t(w) * uint32_t(h);
  // NOLINTNEXTLINE(clang-analyzer-core.DivideZero): the sampling copy is never empty (see PeakTexelIndex)
  const int face = s.FaceCount() == 1 ? 0 : int(uint32_t(k) / faceTexels);
  const uint32_t rest = uint32_t(k) - uint32_t(face) * faceTexels;
  // NOLINTNEXTLINE(clang-analyzer-core.DivideZero): the sampling copy is never empty (see PeakTexelIndex)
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
    const Vec3 d{cosPhi * sinTheta, cosTheta, sinPhi * sinTheta};
    return Sample{FromMap(d), WithPeaks(probability / jacobian, k, {face, i + u2, j + u3}, jacobian, d), {}};
  }
  const TexelPoint p{face, i + u2, j + u3};
  const double jacobian = TexelJacobian(s.layout, w, h, p);
  if (jacobian <= 0.0) return std::nullopt;  // beyond a disc map's rim
  const Vec3 d = TexelPointToDirection(s.layout, w, h, p);
  return Sample{FromMap(d), WithPeaks(probability / jacobian, k, p, jacobian, d), {}};
}

ShCoeffs Environment::Projection(int coeffs) const {
  ShCoeffs sh;
  sh.count = coeffs;
  if (map_) {
    // Radiance(d) = intensity · map(ToMap d): the map's coefficients turned by ToMap's inverse.
    const Mat3 fromMap(Vec3(cosYaw_, 0.0, -sinYaw_), Vec3(0.0, 1.0, 0.0), Vec3(sinYaw_, 0.0, cosYaw_));  // columns
    sh = RotateSh(ProjectEnvMap(*map_, coeffs), fromMap);
    for (int i = 0; i < coeffs; ++i)
      for (double& v : sh.c[i]) v *= intensity_;
  }
  const double y0 = 0.5 / std::sqrt(kPi), fourPiY0 = kFourPi * y0;  // ∫ c Y_0 dω = 4π Y_0 c = 2√π c
  for (int ch = 0; ch < 3; ++ch) sh.c[0][ch] += fourPiY0 * constant_[ch];
  return sh;
}

ShCoeffs Environment::PeakProjection(int coeffs) const {
  ShAccumulator acc(coeffs);
  if (peakTexels_.empty()) return acc.Sum();
  const EnvMap& m = *map_;
  const int w = m.Width(), h = m.Height();
  for (uint32_t k : peakTexels_) {
    const auto [face, i, j] = PeakTexelIndex(m, k);
    const float* t = m.faces[face].Texel(i, j);
    const Vec3 d = FromMap(TexelPointToDirection(m.layout, w, h, {face, i + 0.5, j + 0.5}));
    const Vec3 radiance = intensity_ * Vec3(t[0], t[1], t[2]) + constant_;
    acc.Add(d, {radiance.x, radiance.y, radiance.z}, TexelSolidAngle(m.layout, w, h, face, i, j));
  }
  return acc.Sum();
}

EnvMap Environment::MeanOutsidePeaks(int texels) const {
  if (!map_) {
    EnvMap flat = MakeEnvMap(Layout::LatLong, 2, 1);
    for (int i = 0; i < 2; ++i) {
      float* t = flat.faces[0].Texel(i, 0);
      t[0] = float(constant_.x), t[1] = float(constant_.y), t[2] = float(constant_.z);
    }
    return flat;
  }
  EnvMap mean;
  if (map_->layout == Layout::LatLong) {
    // Exact block means of the map itself (a Resample of the whole map took longer than the
    // bake), at the finest size of whole blocks within the count.
    int w = map_->Width(), h = map_->Height();
    while (double(w) * h > 2.0 * texels && w % 2 == 0 && h % 2 == 0) w /= 2, h /= 2;
    if (auto m = BlockMeanOutsidePeaks(w, h)) mean = std::move(*m);
  }
  if (!mean.faces.empty()) {
    // done
  } else if (sampling_->layout == Layout::LatLong && sampling_->Height() % 2 == 0) {
    // The sampling copy is already the footprint mean of the map without its peaks: halved in
    // both directions, each 2 × 2 block weighted by its rows' solid angles, it stays one.
    mean = *sampling_;
    while (double(mean.Width()) * mean.Height() > 2.0 * texels && mean.Height() % 2 == 0 && mean.Width() % 2 == 0) {
      const int w = mean.Width() / 2, h = mean.Height() / 2;
      EnvMap half = MakeEnvMap(Layout::LatLong, w, h);
      const SolidAngleTable omega(Layout::LatLong, mean.Width(), mean.Height());
      for (int j = 0; j < h; ++j) {
        const double top = omega.At(0, 0, 2 * j), bottom = omega.At(0, 0, 2 * j + 1);
        for (int i = 0; i < w; ++i) {
          float* out = half.faces[0].Texel(i, j);
          const float *a = mean.faces[0].Texel(2 * i, 2 * j), *b = mean.faces[0].Texel(2 * i + 1, 2 * j);
          const float *c = mean.faces[0].Texel(2 * i, 2 * j + 1), *d = mean.faces[0].Texel(2 * i + 1, 2 * j + 1);
          for (int ch = 0; ch < 4; ++ch) out[ch] = float((top * (double(a[ch]) + b[ch]) + bottom * (double(c[ch]) + d[ch])) / (2.0 * (top + bottom)));
        }
      }
      mean = std::move(half);
    }
  } else {
    EnvMap rest = *map_;
    for (uint32_t k : peakTexels_) {
      const auto [face, i, j] = PeakTexelIndex(rest, k);
      float* t = rest.faces[face].Texel(i, j);
      t[0] = t[1] = t[2] = 0.0f;
    }
    const int h = std::max(2, int(std::lround(std::sqrt(texels / 2.0))));
    mean = Resample(rest, Layout::LatLong, 2 * h, h);
  }
  // Radiance's intensity and ambient (the ambient is kept in the peaks too: it is part of
  // their texels, and far below them).
  for (int j = 0; j < mean.Height(); ++j)
    for (int i = 0; i < mean.Width(); ++i) {
      float* t = mean.faces[0].Texel(i, j);
      for (int c = 0; c < 3; ++c) t[c] = float(intensity_ * t[c] + constant_[c]);
    }
  return mean;
}

std::optional<Environment::Sample> Environment::DrawPeak(double u, Rng& rng) const {
  if (peakTexels_.empty()) return std::nullopt;
  const size_t at =
      std::min(peakTexels_.size() - 1, size_t(std::upper_bound(peakCumulative_.begin(), peakCumulative_.end(), u) - peakCumulative_.begin()));
  return PeakTexelSample(at, peakCumulative_[at] - (at > 0 ? peakCumulative_[at - 1] : 0.0), rng);
}

std::optional<Environment::Sample> Environment::PeakTexelSample(size_t at, double probability, Rng& rng, TexelPoint* point,
                                                                double* pointJacobian) const {
  const EnvMap& m = *map_;
  const int w = m.Width(), h = m.Height();
  const auto [face, i, j] = PeakTexelIndex(m, peakTexels_[at]);
  const double u2 = rng.Uniform(), u3 = rng.Uniform();
  const TexelPoint p{face, i + u2, j + u3};
  const double jacobian = TexelJacobian(m.layout, w, h, p);
  if (!(jacobian > 0.0) || !(probability > 0.0)) return std::nullopt;
  if (point) *point = p;
  if (pointJacobian) *pointJacobian = jacobian;
  const float* t = m.faces[face].Texel(i, j);
  return Sample{FromMap(TexelPointToDirection(m.layout, w, h, p)), probability / jacobian, intensity_ * Vec3(t[0], t[1], t[2]) + constant_};
}

double Environment::RestPdf(const Vec3& mapDirection) const {
  const EnvMap& s = *sampling_;
  const TexelPoint p = DirectionToTexelPoint(s.layout, s.Width(), s.Height(), mapDirection);
  const double jacobian = TexelJacobian(s.layout, s.Width(), s.Height(), p);
  return jacobian > 0.0 ? alias_[TexelIndex(s, p)].probability / jacobian : 0.0;
}

double Environment::WithPeaks(double restPdf, size_t samplingTexel, const TexelPoint& samplingPoint, double samplingJacobian,
                              const Vec3& mapDirection) const {
  if (peakShare_ == 0.0) return restPdf;
  const double rest = (1.0 - peakShare_) * restPdf;
  if (!nearPeak_[samplingTexel]) return rest;
  if (blockFactor_ == 0) return rest + peakShare_ * PeakPdf(mapDirection);
  const double f = blockFactor_;  // the map's point under the copy's, as Draw and Pdf know it
  return rest + peakShare_ * PeakPdfAt({samplingPoint.face, samplingPoint.x * f, samplingPoint.y * f}, samplingJacobian / (f * f));
}

double Environment::Pdf(const Vec3& d) const {
  if (black_) return 0.0;
  if (!map_) return 1.0 / kFourPi;
  const EnvMap& s = *sampling_;
  const Vec3 m = ToMap(d);
  const TexelPoint p = DirectionToTexelPoint(s.layout, s.Width(), s.Height(), m);
  const double jacobian = TexelJacobian(s.layout, s.Width(), s.Height(), p);
  return WithPeaks(jacobian > 0.0 ? alias_[TexelIndex(s, p)].probability / jacobian : 0.0, TexelIndex(s, p), p, jacobian, m);
}

}  // namespace probebake

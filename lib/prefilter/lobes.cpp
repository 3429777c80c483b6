#include "probebake/prefilter/lobes.h"

#include <algorithm>

namespace probebake {
void OrthonormalFrame(const Vec3& n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z), a = -1.0 / (sign + n.z), c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

std::optional<LobeModel> ParseLobeModel(const std::string& name) {
  if (name == "ggx") return LobeModel::Ggx;
  if (name == "phong") return LobeModel::Phong;
  if (name == "blinn") return LobeModel::BlinnPhong;
  return std::nullopt;
}

const char* LobeModelName(LobeModel model) {
  switch (model) {
    case LobeModel::Ggx: return "ggx";
    case LobeModel::Phong: return "phong";
    case LobeModel::BlinnPhong: return "blinn";
  }
  return "?";
}

LobeSample SampleLobe(LobeModel model, double alpha, const Vec3& n, double u1, double u2) {
  Vec3 t, b;
  OrthonormalFrame(n, t, b);
  const double phi = kTwoPi * u1;
  LobeSample s;
  if (model == LobeModel::Phong) {
    // l from the power-cosine lobe about n: pdf = (s + 1)/(2π) cos^s, weight = w/pdf ∝ 1.
    const double e = PhongExponent(alpha), c = std::pow(1.0 - u2, 1.0 / (e + 1.0)), sn = std::sqrt(std::max(0.0, 1.0 - c * c));
    s.l = sn * std::cos(phi) * t + sn * std::sin(phi) * b + c * n;
    s.pdf = (e + 1.0) / kTwoPi * std::pow(c, e);
    s.weight = 1.0;
    return s;
  }
  // h from D(h)(n·h) (GGX) or the power-cosine (s + 1)/(2π) (n·h)^s (Blinn-Phong), l = reflect(n about h).
  double c;
  if (model == LobeModel::Ggx) {
    const double a2 = alpha * alpha;
    c = std::sqrt((1.0 - u2) / (1.0 + (a2 - 1.0) * u2));
  } else {
    c = std::pow(1.0 - u2, 1.0 / (PhongExponent(alpha) + 1.0));
  }
  const double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
  const Vec3 h = sn * std::cos(phi) * t + sn * std::sin(phi) * b + c * n;
  s.l = 2.0 * c * h - n;  // v = n, v·h = n·h = c
  const double nl = glm::dot(n, s.l);
  if (nl <= 0.0) return s;
  const double pdfH = model == LobeModel::Ggx ? GgxD(c, alpha) * c : (PhongExponent(alpha) + 1.0) / kTwoPi * std::pow(c, PhongExponent(alpha));
  s.pdf = pdfH / (4.0 * c);
  s.weight = nl;  // w = D(h)(n·l) or (n·h)^s (n·l); pdf ∝ D(h) or (n·h)^s: their ratio is n·l
  return s;
}

}  // namespace probebake

#include "probebake/prefilter/lobe_convolution.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "probebake/core/error.h"
#include "probebake/core/large_buffer.h"

namespace probebake {
namespace {

// W = ∫ w dω = 2π ∫ w(cos θ) sin θ dθ by the midpoint rule: fine enough for the narrowest lobe of
// an 8192² chain (its half width spans dozens of steps).
// The steps' cosines and sines are the same for every lobe: found once per process (they were a
// tenth of a coarse chain's time, found again for every level), the same values, so the same sums.
constexpr int kTotalWeightSteps = 1 << 16;
struct TotalWeightSteps {
  std::vector<double, LargeBufferAllocator<double>> cosine, sine;
  TotalWeightSteps() : cosine(kTotalWeightSteps), sine(kTotalWeightSteps) {
    const double h = 0.5 * kPi / kTotalWeightSteps;
    for (int s = 0; s < kTotalWeightSteps; ++s) {
      const double theta = (s + 0.5) * h;
      cosine[size_t(s)] = std::cos(theta);
      sine[size_t(s)] = std::sin(theta);
    }
  }
};

double TotalWeight(LobeModel model, double alpha) {
  static const TotalWeightSteps steps;  // thread-safe initialisation
  const double h = 0.5 * kPi / kTotalWeightSteps;
  double sum = 0.0;
  for (int s = 0; s < kTotalWeightSteps; ++s) sum += LobeWeightOfCosine(model, alpha, steps.cosine[size_t(s)]) * steps.sine[size_t(s)];
  return kTwoPi * sum * h;
}

}  // namespace

CubeTexelTree::CubeTexelTree(const EnvMap& cube) {
  PROBEBAKE_CHECK(cube.layout == Layout::Cube && cube.Width() == cube.Height(), "lobe convolution: the base must be a square cube");
  const int n = cube.Width();
  const SolidAngleTable omega(Layout::Cube, n, n);
  nodes_.reserve(size_t(6) * n * n * 4 / 3 + 64);
  nodes_.resize(6);
  for (int f = 0; f < 6; ++f) Build(cube, omega, f, 0, n, 0, n, f);
  double sum = 0.0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float* l = cube.faces[f].Texel(i, j);
        sum += omega.At(f, i, j) * (std::abs(l[0]) + std::abs(l[1]) + std::abs(l[2]));
      }
  meanRadiance_ = sum / (3.0 * kFourPi);
}

void CubeTexelTree::Build(const EnvMap& cube, const SolidAngleTable& omega, int face, int i0, int i1, int j0, int j1, int self) {
  const int n = cube.Width();
  if (i1 - i0 == 1 && j1 - j0 == 1) {
    // A texel: its centre direction and exact solid angle, as the reference sums them.
    const Vec3 d = TexelPointToDirection(Layout::Cube, n, n, {face, i0 + 0.5, j0 + 0.5});
    const double w = omega.At(face, i0, j0);
    const float* l = cube.faces[face].Texel(i0, j0);
    nodes_[self] = Node{{float(d.x), float(d.y), float(d.z)}, 1.0f, 0.0f, float(w), {float(w * l[0]), float(w * l[1]), float(w * l[2])}, 0.0f, 0, 0};
    return;
  }
  // Halve each side longer than one texel; the children are allocated together, then filled.
  const int im = i1 - i0 > 1 ? (i0 + i1) / 2 : i1, jm = j1 - j0 > 1 ? (j0 + j1) / 2 : j1;
  std::array<std::array<int, 4>, 4> ranges{};
  int count = 0;
  for (const auto& [a0, a1] : {std::pair{i0, im}, std::pair{im, i1}})
    for (const auto& [b0, b1] : {std::pair{j0, jm}, std::pair{jm, j1}})
      if (a1 > a0 && b1 > b0) ranges[count++] = {a0, a1, b0, b1};
  const int first = int(nodes_.size());
  nodes_.resize(nodes_.size() + count);
  for (int c = 0; c < count; ++c) Build(cube, omega, face, ranges[c][0], ranges[c][1], ranges[c][2], ranges[c][3], first + c);

  double solidAngle = 0.0;
  Vec3 d{0, 0, 0}, lOmega{0, 0, 0};
  for (int c = first; c < first + count; ++c) {
    const Node& k = nodes_[c];
    solidAngle += k.omega;
    d += double(k.omega) * Vec3(k.direction[0], k.direction[1], k.direction[2]);
    lOmega += Vec3(k.radianceOmega[0], k.radianceOmega[1], k.radianceOmega[2]);
  }
  d = glm::normalize(d);
  const Vec3 mean = lOmega / solidAngle;
  // D of the parent ≤ Σ over children of (D_child + |L̄_child − L̄| Ω_child), by the triangle inequality.
  double deviation = 0.0;
  for (int c = first; c < first + count; ++c) {
    const Node& k = nodes_[c];
    double step = 0.0;
    for (int ch = 0; ch < 3; ++ch) step = std::max(step, std::abs(k.radianceOmega[ch] / double(k.omega) - mean[ch]));
    deviation += k.deviation + step * k.omega;
  }
  // The farthest point of a face rectangle from an inside direction is one of its corners (on the
  // face plane, the set of points within an angle of d is an ellipse: convex).
  double cosRadius = 1.0;
  for (const int i : {i0, i1})
    for (const int j : {j0, j1})
      cosRadius = std::min(cosRadius, glm::dot(d, TexelPointToDirection(Layout::Cube, n, n, {face, double(i), double(j)})));
  const double radius = std::acos(std::clamp(cosRadius, -1.0, 1.0)) + 1e-6;  // float storage: err on the side of a wider node
  nodes_[self] = Node{{float(d.x), float(d.y), float(d.z)},
                      float(std::cos(radius)),
                      float(std::sin(radius)),
                      float(solidAngle),
                      {float(lOmega.x), float(lOmega.y), float(lOmega.z)},
                      float(deviation),
                      first,
                      count};
}

// The lobe's weight as a function of c = n·l, for the traversal's tests. For GGX (the default) the
// same arithmetic as LobeWeightOfCosine without its branches; the exponent lobes call std::pow.
template <LobeModel kModel>
struct RadialLobe {
  double alpha;
  double operator()(double c) const { return LobeWeightOfCosine(kModel, alpha, c); }
};
template <>
struct RadialLobe<LobeModel::Ggx> {
  double a2, scale;  // α², α²/π
  explicit RadialLobe(double alpha) : a2(alpha * alpha), scale(alpha * alpha / kPi) {}
  double operator()(double c) const {  // LobeWeightOfCosine(Ggx, α, c), c ≤ 0 giving 0
    const double cp = std::max(c, 0.0), d = a2 + 0.5 * (1.0 - cp) * (1.0 - a2);
    return scale * cp / (d * d);
  }
};

// The same in float, four cosines at a time, for the sums over a block's texels (ConvolveWith).
typedef float Float4 __attribute__((vector_size(16)));
template <LobeModel kModel>
struct FloatLobe {
  double alpha;
  Float4 operator()(Float4 c) const {
    Float4 w;
    for (int k = 0; k < 4; ++k) w[k] = float(LobeWeightOfCosine(kModel, alpha, c[k]));
    return w;
  }
};
template <>
struct FloatLobe<LobeModel::Ggx> {
  float a2, half, scale;  // α², (1 − α²)/2, α²/π
  explicit FloatLobe(double alpha) : a2(float(alpha * alpha)), half(float(0.5 * (1.0 - alpha * alpha))), scale(float(alpha * alpha / kPi)) {}
  Float4 operator()(Float4 c) const {
    const Float4 zero{0.0f, 0.0f, 0.0f, 0.0f};
    const Float4 cp = c > zero ? c : zero, d = a2 + half * (1.0f - cp);
    return scale * cp / (d * d);
  }
};

EnvMap CubeTexelTree::Convolve(LobeModel model, double alpha, int size, double tolerance) const {
  switch (model) {
    case LobeModel::Ggx: return ConvolveWith<LobeModel::Ggx>(alpha, size, tolerance);
    case LobeModel::Phong: return ConvolveWith<LobeModel::Phong>(alpha, size, tolerance);
    case LobeModel::BlinnPhong: return ConvolveWith<LobeModel::BlinnPhong>(alpha, size, tolerance);
  }
  throw Error("lobe convolution: unknown model");
}

template <LobeModel kModel>
EnvMap CubeTexelTree::ConvolveWith(double alpha, int size, double tolerance) const {
  constexpr int kBlock = 4;           // output texels per block side
  const RadialLobe<kModel> w{alpha};  // braces: clang 14 has no parenthesised aggregate init
  const double budget = tolerance * TotalWeight(kModel, alpha) * meanRadiance_;
  const int blocks = (size + kBlock - 1) / kBlock;
  EnvMap out = MakeEnvMap(Layout::Cube, size, size);
  tbb::parallel_for(0, 6 * blocks * blocks, [&](int b) {
    const int face = b / (blocks * blocks), bj = b / blocks % blocks, bi = b % blocks;
    const int i0 = bi * kBlock, j0 = bj * kBlock, i1 = std::min(size, i0 + kBlock), j1 = std::min(size, j0 + kBlock);
    // The block's texel directions, its centre direction and the angle that holds them all.
    std::array<Vec3, kBlock * kBlock> n;
    int texels = 0;
    Vec3 centre{0, 0, 0};
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) centre += n[texels++] = TexelPointToDirection(Layout::Cube, size, size, {face, i + 0.5, j + 0.5});
    centre = glm::normalize(centre);
    double cosBlock = 1.0;
    for (int t = 0; t < texels; ++t) cosBlock = std::min(cosBlock, glm::dot(centre, n[t]));
    cosBlock = std::max(-1.0, cosBlock - 1e-9);
    const double sinBlock = std::sqrt(std::max(0.0, 1.0 - cosBlock * cosBlock));

    // The cut, by a traversal from the six faces (depth ≤ 14 levels, ≤ 3 pending siblings each).
    std::vector<int> cut;
    cut.reserve(2048);
    std::array<int, 256> stack;
    int top = 0;
    for (int f = 5; f >= 0; --f) stack[top++] = f;
    while (top > 0) {
      const int index = stack[--top];
      const Node& node = nodes_[index];
      const double c = centre.x * node.direction[0] + centre.y * node.direction[1] + centre.z * node.direction[2];
      if (node.childCount > 0) {
        // ρ + β, and cos(θ ∓ (ρ + β)) clamped where the range passes 0 or π.
        const double cr = double(node.cosRadius) * cosBlock - double(node.sinRadius) * sinBlock;
        const double sr = double(node.sinRadius) * cosBlock + double(node.cosRadius) * sinBlock;
        const bool wide = sr < 0.0;  // ρ + β > π
        const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
        const double near = wide || c >= cr ? 1.0 : c * cr + s * sr, far = wide || -c >= cr ? -1.0 : c * cr - s * sr;
        const double wNear = w(near);
        if (wNear <= 0.0) continue;  // wholly beyond the lobe's horizon for every texel of the block
        const double wFar = w(far);
        const double error = (wNear - wFar) * node.deviation + std::abs(wNear + wFar - 2.0 * w(c)) * node.omega * meanRadiance_;
        if (error > budget) {
          for (int k = node.childCount - 1; k >= 0; --k) stack[top++] = node.firstChild + k;
          continue;
        }
      }
      cut.push_back(index);
    }

    // Each texel of the block sums the cut, in the cut's order: the weights in float, the block's
    // 16 texels as four vectors of four (a partial block repeats its last texel), summed in float
    // over runs of 64 nodes and the runs in double, so that the sums keep double precision while
    // the loop runs in SSE registers (GCC does not vectorise the plain loop: it sees control flow).
    constexpr int kVectors = kBlock * kBlock / 4, kRun = 64;
    std::array<Float4, kVectors> nx, ny, nz;
    for (int t = 0; t < 4 * kVectors; ++t) {
      const Vec3& d = n[std::min(t, texels - 1)];
      nx[t / 4][t % 4] = float(d.x), ny[t / 4][t % 4] = float(d.y), nz[t / 4][t % 4] = float(d.z);
    }
    std::array<double, kBlock * kBlock> r{}, g{}, bl{}, weight{};
    const FloatLobe<kModel> wf{alpha};
    for (size_t run = 0; run < cut.size(); run += kRun) {
      std::array<Float4, kVectors> rf{}, gf{}, bf{}, wsum{};
      const size_t end = std::min(cut.size(), run + kRun);
      for (size_t k = run; k < end; ++k) {
        const Node& node = nodes_[size_t(cut[k])];
        const float dx = node.direction[0], dy = node.direction[1], dz = node.direction[2], omega = node.omega;
        const float lr = node.radianceOmega[0], lg = node.radianceOmega[1], lb = node.radianceOmega[2];
        for (int v = 0; v < kVectors; ++v) {
          const Float4 wt = wf(nx[v] * dx + ny[v] * dy + nz[v] * dz);
          rf[v] += wt * lr;
          gf[v] += wt * lg;
          bf[v] += wt * lb;
          wsum[v] += wt * omega;
        }
      }
      for (int t = 0; t < 4 * kVectors; ++t)
        r[t] += rf[t / 4][t % 4], g[t] += gf[t / 4][t % 4], bl[t] += bf[t / 4][t % 4], weight[t] += wsum[t / 4][t % 4];
    }
    int t = 0;
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i, ++t) {
        float* o = out.faces[face].Texel(i, j);
        const double inv = weight[t] > 0.0 ? 1.0 / weight[t] : 0.0;
        o[0] = float(r[t] * inv);
        o[1] = float(g[t] * inv);
        o[2] = float(bl[t] * inv);
        o[3] = 1.0f;
      }
  });
  return out;
}

}  // namespace probebake

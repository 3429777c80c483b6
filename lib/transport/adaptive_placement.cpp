#include "probebake/transport/adaptive_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "probebake/core/error.h"
#include "probebake/core/random.h"

namespace probebake {
namespace {

// The relative noise of irradiance at a normal per unit relative noise σ of L_0, each coefficient
// carrying about L_0's variance (σ L_00)²: Var E(n) = (σ L_00)² Σ_l Â_l² (2l + 1)/4π
// = (σ L_00)² π (1/4 + 1/3 + 5/64), against the mean irradiance √π L_00 / 2.
const double kIrradianceNoise = 2.0 * std::sqrt(1.0 / 4 + 1.0 / 3 + 5.0 / 64);

using Key = std::array<int64_t, 3>;  // a point of the finest lattice, cell / (2 · 3^maxLevel)

int Pow3(int l) {
  int p = 1;
  while (l-- > 0) p *= 3;
  return p;
}

// The 14 normals of the error measure, with their SH basis values.
struct ErrorNormals {
  std::vector<std::array<double, kMaxShCoeffs>> y;
  std::array<double, 4> cosine{};
  ErrorNormals() {
    std::vector<Vec3> n = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int s = 0; s < 8; ++s) n.push_back(glm::normalize(Vec3(s & 1 ? 1 : -1, s & 2 ? 1 : -1, s & 4 ? 1 : -1)));
    for (const Vec3& d : n) {
      std::array<double, kMaxShCoeffs> v{};
      EvalShBasis(d, kMaxShCoeffs, v.data());
      y.push_back(v);
    }
    for (int l = 0; l < 4; ++l) cosine[l] = CosineLobeBand(l);
  }
};
const ErrorNormals& Normals() {
  static const ErrorNormals normals;
  return normals;
}

double Luminance(const ShRgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// The 8 block probes around t and their trilinear weights.
void BlockCorners(int side, const double t[3], size_t index[8], double weight[8]) {
  int lo[3];
  double frac[3];
  for (int a = 0; a < 3; ++a) {
    const double g = std::clamp(t[a], 0.0, double(side - 1));
    lo[a] = std::min(int(g), side - 2);
    frac[a] = g - lo[a];
  }
  for (int corner = 0; corner < 8; ++corner) {
    size_t ijk[3];
    double w = 1;
    for (int a = 0; a < 3; ++a) {
      const int up = (corner >> a) & 1;
      ijk[a] = size_t(lo[a] + up);
      w *= up ? frac[a] : 1.0 - frac[a];
    }
    index[corner] = ijk[0] + size_t(side) * (ijk[1] + size_t(side) * ijk[2]);
    weight[corner] = w;
  }
}

// The blend's weights after the invalid probes' are dropped (see BlendAdaptiveBlock).
void ValidWeights(const BakedProbe* block, const size_t index[8], double weight[8]) {
  double valid = 0;
  for (int c = 0; c < 8; ++c)
    if (weight[c] > 0 && block[index[c]].valid) valid += weight[c];
  if (valid == 0) return;
  for (int c = 0; c < 8; ++c) weight[c] = block[index[c]].valid ? weight[c] / valid : 0.0;
}

// Invalid block probes take the mean of their valid (or already filled) block neighbours,
// sweeping until nothing changes; those left take the nearest valid probe baked.
void FillBlock(std::vector<BakedProbe>& block, int side, const std::map<Key, BakedProbe>& baked) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t k = 0; k < block.size(); ++k) {
      if (block[k].valid || block[k].filled) continue;
      const int ijk[3] = {int(k % side), int(k / side % side), int(k / (size_t(side) * side))};
      ShCoeffs sum;
      sum.count = block[k].sh.count;
      int used = 0;
      for (int a = 0; a < 3; ++a)
        for (int s : {-1, 1}) {
          int n[3] = {ijk[0], ijk[1], ijk[2]};
          n[a] += s;
          if (n[a] < 0 || n[a] >= side) continue;
          const BakedProbe& q = block[size_t(n[0]) + size_t(side) * (size_t(n[1]) + size_t(side) * size_t(n[2]))];
          if (!q.valid && !q.filled) continue;
          for (int i = 0; i < sum.count; ++i)
            for (int c = 0; c < 3; ++c) sum.c[i][c] += q.sh.c[i][c];
          ++used;
        }
      if (used == 0) continue;
      for (int i = 0; i < sum.count; ++i)
        for (double& v : sum.c[i]) v /= used;
      block[k].sh = sum;
      block[k].filled = changed = true;
    }
  }
  for (BakedProbe& p : block) {
    if (p.valid || p.filled) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [key, q] : baked)
      if (q.valid && glm::length(q.position - p.position) < best) {
        best = glm::length(q.position - p.position);
        p.sh = q.sh;
        p.filled = true;
      }
  }
}

class Placement {
 public:
  Placement(const BakeWorld& world, const ProbeSet& coarse, double error, double minSpacing, const ProbeBakeSettings& settings,
            const std::function<void(uint64_t)>& onProbeDone)
      : world_(world), settings_(settings), onProbeDone_(onProbeDone) {
    out_.min = coarse.min;
    out_.max = coarse.max;
    for (int a = 0; a < 3; ++a) out_.cells[a] = coarse.counts[a] - 1;
    out_.maxLevel = AdaptiveMaxLevel(coarse, minSpacing);
    out_.error = error;
    lattice_ = 2 * Pow3(out_.maxLevel);
  }

  AdaptiveProbeSet Run() {
    const size_t cellCount = size_t(out_.cells[0]) * out_.cells[1] * out_.cells[2];
    out_.level.assign(cellCount, 0);
    std::vector<std::vector<BakedProbe>> blocks(cellCount);
    std::vector<size_t> refining(cellCount);
    for (size_t c = 0; c < cellCount; ++c) refining[c] = c;
    for (int level = 0; !refining.empty(); ++level) {
      // The blocks of the cells still refining, at this level.
      std::set<Key> wanted;
      for (size_t c : refining) ForBlock(c, level, [&](const Key& k) { wanted.insert(k); });
      Bake(wanted);
      for (size_t c : refining) {
        out_.level[c] = uint8_t(level);
        std::vector<BakedProbe>& block = blocks[c];
        block.clear();
        ForBlock(c, level, [&](const Key& k) { block.push_back(baked_.at(k)); });
        FillBlock(block, AdaptiveBlockSide(level), baked_);
      }
      if (level == out_.maxLevel) break;
      // Their tests: a cell refines if one of them misses the target, or if its block is partly
      // inside geometry (its valid side then gets probes closer to the surface).
      std::set<Key> tests;
      for (size_t c : refining) ForTests(c, level, [&](const Key& k, const double*) { tests.insert(k); });
      Bake(tests, true);
      std::vector<size_t> next;
      for (size_t c : refining) {
        const std::vector<BakedProbe>& block = blocks[c];
        const int side = AdaptiveBlockSide(level);
        double worst = 0;
        ForTests(c, level, [&](const Key& k, const double* t) {
          const BakedProbe& test = baked_.at(k);
          if (!test.valid) return;  // inside geometry: nothing a consumer sees
          size_t index[8];
          double weight[8];
          BlockCorners(side, t, index, weight);
          ValidWeights(block.data(), index, weight);
          double noise2 = test.noise * test.noise;
          for (int q = 0; q < 8; ++q) noise2 += weight[q] * weight[q] * block[index[q]].noise * block[index[q]].noise;
          const double e = IrradianceRelativeError(BlendAdaptiveBlock(block.data(), side, t), test.sh) - 3.0 * kIrradianceNoise * std::sqrt(noise2);
          worst = std::max(worst, e);
        });
        size_t valid = 0;
        for (const BakedProbe& p : block) valid += p.valid;
        // Geometry cutting through a coarse cell refines it once: the next level's probes lie closer
        // to the surface on its valid side. Below that only the lighting's error refines.
        const bool partlyInside = level == 0 && valid > 0 && valid < block.size();
        if (worst > out_.error || partlyInside) {
          next.push_back(c);
        } else {
          out_.worstTestError = std::max(out_.worstTestError, worst);
        }
      }
      refining = std::move(next);
    }
    for (size_t c = 0; c < cellCount; ++c) {
      out_.first.push_back(uint32_t(out_.probes.size()));
      out_.probes.insert(out_.probes.end(), blocks[c].begin(), blocks[c].end());
      ++out_.cellsAtLevel[out_.level[c]];
      out_.untestedAtMaxLevel += out_.level[c] == out_.maxLevel;
    }
    for (const auto& [key, p] : baked_) out_.rays += p.cast;
    out_.baked = baked_.size() - out_.tests;
    return std::move(out_);
  }

 private:
  // The lattice point of cell c at block-lattice coordinates m (in units of cell / 3^level) + half/2.
  Key KeyOf(size_t c, const int ijk[3], int level, const int twice[3]) const {
    const size_t cell[3] = {c % out_.cells[0], c / out_.cells[0] % out_.cells[1], c / (size_t(out_.cells[0]) * out_.cells[1])};
    const int64_t step = lattice_ / Pow3(level);  // lattice points per block spacing (even)
    Key k;
    for (int a = 0; a < 3; ++a) k[a] = int64_t(cell[a]) * lattice_ + int64_t(ijk[a]) * step + twice[a] * (step / 2);
    return k;
  }
  template <class F>
  void ForBlock(size_t c, int level, F&& f) const {
    const int side = AdaptiveBlockSide(level), none[3] = {0, 0, 0};
    for (int k = 0; k < side; ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
          const int ijk[3] = {i, j, k};
          f(KeyOf(c, ijk, level, none));
        }
  }
  // The centres of the block's sub-cells and of their faces, with their block-lattice coordinates.
  template <class F>
  void ForTests(size_t c, int level, F&& f) const {
    const int n = Pow3(level);
    for (int k = 0; k <= n; ++k)
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
          for (int centre = 0; centre < 4; ++centre) {  // 0: the sub-cell's centre; 1 + a: its face normal to axis a
            const int ijk[3] = {i, j, k};
            int half[3] = {1, 1, 1};
            if (centre > 0) half[centre - 1] = 0;
            bool inside = true;
            for (int a = 0; a < 3; ++a) inside &= half[a] ? ijk[a] < n : true;
            if (!inside) continue;
            const double t[3] = {ijk[0] + 0.5 * half[0], ijk[1] + 0.5 * half[1], ijk[2] + 0.5 * half[2]};
            f(KeyOf(c, ijk, level, half), t);
          }
  }

  Vec3 PositionOf(const Key& k) const {
    Vec3 p;
    for (int a = 0; a < 3; ++a)
      p[a] = out_.min[a] + double(k[a]) * (out_.max[a] - out_.min[a]) / (double(out_.cells[a]) * double(lattice_));
    return p;
  }

  // Bakes the points of `keys` not baked yet, as one point list in lattice order.
  void Bake(const std::set<Key>& keys, bool tests = false) {
    std::vector<Key> fresh;
    for (const Key& k : keys)
      if (!baked_.count(k)) fresh.push_back(k);
    if (fresh.empty()) return;
    std::vector<Vec3> points;
    for (const Key& k : fresh) points.push_back(PositionOf(k));
    ProbeBakeSettings round = settings_;
    round.seed = StreamSeed(settings_.seed, uint64_t(rounds_++), 0xada97ull);
    round.relocate = false;
    const ProbeBakeResult r = BakeProbeShard(world_, {ProbeSet::Points(std::move(points))}, round, Shard{}, onProbeDone_);
    for (size_t q = 0; q < fresh.size(); ++q) baked_.emplace(fresh[q], r.sets[0][q]);
    if (tests) out_.tests += fresh.size();
  }

  const BakeWorld& world_;
  const ProbeBakeSettings& settings_;
  const std::function<void(uint64_t)>& onProbeDone_;
  AdaptiveProbeSet out_;
  int64_t lattice_ = 2;
  int rounds_ = 0;
  std::map<Key, BakedProbe> baked_;
};

}  // namespace

int AdaptiveBlockSide(int level) { return Pow3(level) + 1; }

int AdaptiveMaxLevel(const ProbeSet& coarse, double minSpacing) {
  if (minSpacing <= 0) return 2;
  const Vec3 s = coarse.Spacing();
  const double finest = std::min({s.x, s.y, s.z});
  int level = 0;
  while (level < kMaxAdaptiveLevel && finest / Pow3(level + 1) >= minSpacing * (1 - 1e-9)) ++level;
  return level;
}

Vec3 AdaptiveProbeSet::CellSize() const {
  Vec3 s;
  for (int a = 0; a < 3; ++a) s[a] = (max[a] - min[a]) / cells[a];
  return s;
}

AdaptiveProbeSet BakeAdaptiveProbes(const BakeWorld& world, const ProbeSet& coarse, double error, double minSpacing,
                                    const ProbeBakeSettings& settings, const std::function<void(uint64_t)>& onProbeDone) {
  if (coarse.kind != ProbeSet::Kind::Grid || coarse.counts[0] < 2 || coarse.counts[1] < 2 || coarse.counts[2] < 2)
    throw UsageError("adaptive placement needs a grid of at least 2 probes along every axis");
  if (!(error > 0)) throw UsageError("adaptive placement needs a positive error target");
  return Placement(world, coarse, error, minSpacing, settings, onProbeDone).Run();
}

ShCoeffs BlendAdaptiveBlock(const BakedProbe* block, int side, const double t[3]) {
  size_t index[8];
  double weight[8];
  BlockCorners(side, t, index, weight);
  ValidWeights(block, index, weight);
  ShCoeffs out;
  out.count = block[0].sh.count;
  for (int c = 0; c < 8; ++c) {
    if (weight[c] == 0) continue;
    for (int i = 0; i < out.count; ++i)
      for (int ch = 0; ch < 3; ++ch) out.c[i][ch] += weight[c] * block[index[c]].sh.c[i][ch];
  }
  return out;
}

ShCoeffs SampleAdaptive(const AdaptiveProbeSet& set, const Vec3& p) {
  int cell[3];
  double local[3];
  for (int a = 0; a < 3; ++a) {
    const double extent = set.max[a] - set.min[a];
    const double g = extent > 0 ? std::clamp((p[a] - set.min[a]) / extent * set.cells[a], 0.0, double(set.cells[a])) : 0.0;
    cell[a] = std::min(int(g), set.cells[a] - 1);
    local[a] = g - cell[a];
  }
  const size_t c = set.CellIndex(cell[0], cell[1], cell[2]);
  const int level = set.level[c];
  const double t[3] = {local[0] * Pow3(level), local[1] * Pow3(level), local[2] * Pow3(level)};
  return BlendAdaptiveBlock(set.probes.data() + set.first[c], AdaptiveBlockSide(level), t);
}

double IrradianceRelativeError(const ShCoeffs& got, const ShCoeffs& want) {
  const ErrorNormals& n = Normals();
  const int count = std::min(got.count, want.count);
  double lumGot[kMaxShCoeffs], lumWant[kMaxShCoeffs];
  for (int i = 0; i < count; ++i) {
    const double a = n.cosine[ShBandOf(i)];
    lumGot[i] = a * Luminance(got.c[i]);
    lumWant[i] = a * Luminance(want.c[i]);
  }
  double level = 0, squares = 0;
  for (const auto& y : n.y) {
    double eg = 0, ew = 0;
    for (int i = 0; i < count; ++i) {
      eg += lumGot[i] * y[i];
      ew += lumWant[i] * y[i];
    }
    level += std::max(ew, 0.0) / double(n.y.size());
    squares += (eg - ew) * (eg - ew) / double(n.y.size());
  }
  if (level > 0) return std::sqrt(squares) / level;
  return squares > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

}  // namespace probebake

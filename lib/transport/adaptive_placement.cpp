#include "probebake/transport/adaptive_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "probebake/core/error.h"
#include "probebake/core/random.h"
#include "probebake/trace/ray_tracer.h"
#include "probebake/transport/invalid_fill.h"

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
      ijk[a] = size_t(lo[a]) + size_t(up);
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

// Invalid block probes fill from their block neighbours (FillInvalidProbes); those left take the
// nearest valid probe baked.
void FillBlock(std::vector<BakedProbe>& block, int side, const std::map<Key, BakedProbe>& baked) {
  const auto neighbours = [&](size_t k, const std::function<void(const BakedProbe&)>& visit) {
    const int ijk[3] = {int(k % side), int(k / side % side), int(k / (size_t(side) * side))};
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        int n[3] = {ijk[0], ijk[1], ijk[2]};
        n[a] += s;
        if (n[a] < 0 || n[a] >= side) continue;
        visit(block[size_t(n[0]) + size_t(side) * (size_t(n[1]) + size_t(side) * size_t(n[2]))]);
      }
  };
  FillInvalidProbes(block, neighbours, [&](const std::function<void(const BakedProbe&)>& visit) {
    for (const auto& [key, q] : baked) visit(q);
  });
}

class Placement {
 public:
  Placement(const BakeWorld& world, const ProbeSet& coarse, double error, double minSpacing, const ProbeBakeSettings& settings,
            const std::function<void(uint64_t)>& onProbeDone, const AdaptiveCriteria& criteria)
      : world_(world), settings_(settings), onProbeDone_(onProbeDone), criteria_(criteria) {
    out_.min = coarse.min;
    out_.max = coarse.max;
    for (int a = 0; a < 3; ++a) out_.cells[a] = coarse.counts[a] - 1;
    out_.maxLevel = AdaptiveMaxLevel(coarse, minSpacing);
    out_.error = error;
    lattice_ = 2 * Pow3(out_.maxLevel);
  }

  AdaptiveProbeSet Run() {
    std::vector<size_t> refining;
    for (int k = 0; k < out_.cells[2]; ++k)
      for (int j = 0; j < out_.cells[1]; ++j)
        for (int i = 0; i < out_.cells[0]; ++i) {
          refining.push_back(regions_.size());
          regions_.push_back({0, {i * lattice_, j * lattice_, k * lattice_}, {}});
        }
    std::vector<PassedTest> passed;
    int balanceRounds = 0;
    while (!refining.empty()) {
      while (!refining.empty()) refining = Round(refining, passed);
      // A finer brick's face probes beside a coarser brick test that brick's face, which its own
      // tests (inside its sub-cells) do not see: the coarser sub-cell they miss refines too.
      refining = criteria_.balance && balanceRounds++ < criteria_.balanceRounds ? Balance() : std::vector<size_t>{};
    }
    if (criteria_.transitions) AddTransitions();
    Assemble();
    Stitch();
    for (const PassedTest& t : passed)
      out_.worstTestError =
          std::max(out_.worstTestError, IrradianceRelativeError(SampleAdaptive(out_, PositionOf(t.key)), baked_.at(t.key).sh) - t.allowance);
    for (const auto& [key, p] : baked_) out_.rays += p.cast;
    return std::move(out_);
  }

 private:
  // A cube of the tree: at level 0 a coarse cell, at level L ≥ 1 a cube of edge cell / 3^(L−1);
  // `origin` is its lowest corner on the finest lattice.
  struct Region {
    int level = 0;
    Key origin{};
    std::vector<BakedProbe> brick;
    bool transition = false;  // a level-1 brick of a coarse cell, interpolated, not baked (AddTransitions)
  };
  struct Test {
    Key key;
    double t[3];  // brick-lattice coordinates
  };
  struct PassedTest {
    Key key;
    double allowance;  // the noise allowance of its test
  };

  // 3× the noise of the difference between `test` and the blend of `brick` at t. A probe's own
  // estimate comes from 4 groups of its rays (3 degrees of freedom: often half the true σ), so
  // each probe counts with at least the brick's pooled estimate (the mean σ² of its valid probes
  // per ray, over the probe's own rays: a test probe has more; nearby probes see much the same,
  // and 8 to 64 of them pooled are steady).
  static double PooledNoise(const std::vector<BakedProbe>& brick) {
    double pooled = 0;  // σ² × rays
    size_t valid = 0;
    for (const BakedProbe& p : brick)
      if (p.valid) {
        pooled += p.noise * p.noise * double(std::max(p.rays, 1));
        ++valid;
      }
    return valid ? pooled / double(valid) : 0.0;
  }
  static double Variance(const BakedProbe& p, double pooled) { return std::max(p.noise * p.noise, pooled / double(std::max(p.rays, 1))); }

  static double Allowance(const std::vector<BakedProbe>& brick, int side, const double t[3], const BakedProbe& test) {
    const double pooled = PooledNoise(brick);
    const auto variance = [&](const BakedProbe& p) { return Variance(p, pooled); };
    size_t index[8];
    double weight[8];
    BlockCorners(side, t, index, weight);
    ValidWeights(brick.data(), index, weight);
    double noise2 = variance(test);
    for (int q = 0; q < 8; ++q) noise2 += weight[q] * weight[q] * variance(brick[index[q]]);
    return 3.0 * kIrradianceNoise * std::sqrt(noise2);
  }

  // One round: bakes the bricks of `refining` (of any levels), then tests the sub-cells of those
  // above the finest level; returns the regions born of the sub-cells that miss the target, or
  // (at level 0) whose corners are partly inside geometry (the next level's probes then lie
  // closer to the surface on its valid side).
  std::vector<size_t> Round(const std::vector<size_t>& refining, std::vector<PassedTest>& passed) {
    std::set<Key> wanted;
    for (size_t r : refining) ForBrick(regions_[r], [&](const Key& k) { wanted.insert(k); });
    Bake(wanted);
    for (size_t r : refining) {
      Region& region = regions_[r];
      ForBrick(region, [&](const Key& k) { region.brick.push_back(baked_.at(k)); });
      FillBlock(region.brick, AdaptiveBrickSide(region.level), baked_);
    }
    std::set<Key> tests;
    for (size_t r : refining)
      if (regions_[r].level < out_.maxLevel)
        ForSubCells(regions_[r], [&](const Key&, const std::vector<Test>& ts) {
          for (const Test& t : ts) tests.insert(t.key);
        });
    Bake(tests, TestRays());
    std::vector<Region> born;  // appended after the loop: regions_ must not move under ForSubCells
    for (size_t r : refining) {
      if (regions_[r].level == out_.maxLevel) continue;
      ForSubCells(regions_[r], [&](const Key& subOrigin, const std::vector<Test>& ts) {
        const Region& region = regions_[r];
        const int side = AdaptiveBrickSide(region.level);
        if (region.level == 0 && criteria_.partlyInside && PartlyInside(region, subOrigin)) {
          ++out_.refinedInvalid;
          born.push_back({region.level + 1, subOrigin, {}});
          return;
        }
        if (region.level == 0 && criteria_.curvature && CurvatureError(region) > out_.error) {
          ++out_.refinedCurvature;
          born.push_back({region.level + 1, subOrigin, {}});
          return;
        }
        if (criteria_.surfaces && SurfaceCrosses(region.level, subOrigin)) {
          ++out_.refinedGeometry;
          born.push_back({region.level + 1, subOrigin, {}});
          return;
        }
        double worst = 0;
        std::vector<PassedTest> mine;
        for (const Test& t : ts) {
          const BakedProbe& test = baked_.at(t.key);
          if (!test.valid) continue;  // inside geometry: nothing a consumer sees
          const double allowance = Allowance(region.brick, side, t.t, test);
          worst = std::max(worst, IrradianceRelativeError(BlendAdaptiveBlock(region.brick.data(), side, t.t), test.sh) - allowance);
          mine.push_back({t.key, allowance});
        }
        if (worst > out_.error) {
          ++out_.refinedError;
          born.push_back({region.level + 1, subOrigin, {}});
        } else {
          passed.insert(passed.end(), mine.begin(), mine.end());
        }
      });
    }
    std::vector<size_t> next;
    for (Region& b : born) {
      next.push_back(regions_.size());
      regions_.push_back(std::move(b));
    }
    return next;
  }

  // The regions by level, coarse first (a region is never finer than one made after it at a
  // coarser level and inside it: Balance refines only sub-cells no region covers yet).
  std::vector<size_t> ByLevel() const {
    std::vector<size_t> order(regions_.size());
    for (size_t r = 0; r < order.size(); ++r) order[r] = r;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return regions_[a].level < regions_[b].level; });
    return order;
  }

  // The indirection grid at the finest level used: per cell the finest region over it.
  void Owners() {
    int finest = 0;
    for (const Region& r : regions_) finest = std::max(finest, r.level);
    out_.subdivision = finest <= 1 ? 1 : Pow3(finest - 1);
    cellKeys_ = lattice_ / out_.subdivision;
    const auto n = out_.IndirectionCells();
    owner_.assign(size_t(n[0]) * n[1] * n[2], 0);
    for (size_t r : ByLevel()) {  // coarse to fine: finer regions overwrite
      const Region& region = regions_[r];
      const int64_t span = Size(region.level) / cellKeys_;
      const int64_t c0[3] = {region.origin[0] / cellKeys_, region.origin[1] / cellKeys_, region.origin[2] / cellKeys_};
      for (int64_t k = c0[2]; k < c0[2] + span; ++k)
        for (int64_t j = c0[1]; j < c0[1] + span; ++j)
          for (int64_t i = c0[0]; i < c0[0] + span; ++i) owner_[out_.IndirectionIndex(int(i), int(j), int(k))] = r;
    }
  }

  // Calls f(probe key, its brick position q, the coarsest region touching it) for each face probe
  // of region r that a coarser region touches.
  template <class F>
  void ForCoarserNeighbours(size_t r, F&& f) const {
    const Region& region = regions_[r];
    if (region.level == 0) return;  // nothing is coarser
    const auto n = out_.IndirectionCells();
    const int side = AdaptiveBrickSide(region.level);
    size_t q = 0;
    ForBrick(region, [&](const Key& key) {
      const int i = int(q % side), j = int(q / side % side), k = int(q / (size_t(side) * side));
      const size_t at = q++;
      if (i > 0 && j > 0 && k > 0 && i < side - 1 && j < side - 1 && k < side - 1) return;
      // The indirection cells whose closure holds the probe.
      std::vector<int64_t> around[3];
      for (int a = 0; a < 3; ++a) {
        const int64_t m = key[a] / cellKeys_;
        if (key[a] % cellKeys_ == 0 && m > 0) around[a].push_back(m - 1);
        if (m < n[a]) around[a].push_back(m);
      }
      size_t coarsest = r;
      std::array<int64_t, 3> cell{};
      for (int64_t ck : around[2])
        for (int64_t cj : around[1])
          for (int64_t ci : around[0]) {
            const size_t o = owner_[out_.IndirectionIndex(int(ci), int(cj), int(ck))];
            if (regions_[o].level < regions_[coarsest].level) {
              coarsest = o;
              cell = {ci, cj, ck};
            }
          }
      if (coarsest != r) f(key, at, coarsest, cell);
    });
  }

  // Each coarse cell left at level 0 that a finer brick touches (by a face, an edge or a corner)
  // becomes a level-1 brick that is not baked: its probes already baked (on a finer brick, its
  // corners) are those probes, the others the coarse cell's own interpolation. The field is then continuous
  // across the seam (the transition's faces on level-0 cells are their bilinear, its faces on the
  // finer brick are that brick's probes) while the finer brick keeps every probe it baked: a lone
  // refined cell stitched to its coarse neighbours keeps only its 8 interior probes.
  void AddTransitions() {
    if (out_.maxLevel == 0) return;
    const size_t coarseCells = size_t(out_.cells[0]) * size_t(out_.cells[1]) * size_t(out_.cells[2]);
    std::vector<char> refined(coarseCells, 0), touched(coarseCells, 0);
    std::vector<size_t> finer;
    for (size_t r = coarseCells; r < regions_.size(); ++r)
      if (regions_[r].level >= 1) finer.push_back(r);
    const auto cellOf = [&](const Key& origin) {
      return size_t(origin[0] / lattice_) +
             size_t(out_.cells[0]) * (size_t(origin[1] / lattice_) + size_t(out_.cells[1]) * size_t(origin[2] / lattice_));
    };
    for (size_t r : finer) refined[cellOf(regions_[r].origin)] = 1;
    for (size_t c = 0; c < coarseCells; ++c) {
      if (refined[c]) continue;
      const Region& cell = regions_[c];
      for (size_t r : finer) {
        const Region& f = regions_[r];
        bool meets = true;
        for (int a = 0; a < 3 && meets; ++a) meets = f.origin[a] <= cell.origin[a] + lattice_ && cell.origin[a] <= f.origin[a] + Size(f.level);
        if (meets) {
          touched[c] = 1;
          break;
        }
      }
    }
    for (size_t c = 0; c < coarseCells; ++c) {
      if (!touched[c]) continue;
      Region t{1, regions_[c].origin, {}, true};
      // A baked point is a finer brick's probe (every point on a finer brick is one), a coarse
      // corner (equal to the coarse blend there) or a test inside the cell: its bake is used.
      ForBrick(t, [&](const Key& key) {
        if (const auto b = baked_.find(key); b != baked_.end()) {
          t.brick.push_back(b->second);
          return;
        }
        double at[3];
        for (int a = 0; a < 3; ++a) at[a] = double(key[a] - t.origin[a]) / double(lattice_);
        BakedProbe p;
        p.position = p.requested = PositionOf(key);
        p.sh = BlendAdaptiveBlock(regions_[c].brick.data(), 2, at);
        p.valid = false;
        for (const BakedProbe& q : regions_[c].brick) p.valid = p.valid || q.valid;
        p.filled = !p.valid;
        t.brick.push_back(p);
      });
      regions_.push_back(std::move(t));
    }
  }

  // The sub-cells of coarser regions whose face a finer brick's baked face probes find off by
  // more than the target: each becomes a region of the next level.
  std::vector<size_t> Balance() {
    Owners();
    std::set<std::pair<size_t, Key>> marked;
    for (size_t r = 0; r < regions_.size(); ++r)
      ForCoarserNeighbours(r, [&](const Key& key, size_t, size_t o, const std::array<int64_t, 3>& cell) {
        const BakedProbe& probe = baked_.at(key);
        if (!probe.valid) return;
        const Region& c = regions_[o];
        const int side = AdaptiveBrickSide(c.level);
        double t[3];
        for (int a = 0; a < 3; ++a) t[a] = double(key[a] - c.origin[a]) / double(Spacing(c.level));
        const double e = IrradianceRelativeError(BlendAdaptiveBlock(c.brick.data(), side, t), probe.sh) - Allowance(c.brick, side, t, probe);
        if (e <= out_.error) return;
        // The sub-cell of o holding the indirection cell beside the probe.
        Key sub;
        const int64_t s = Spacing(c.level);
        for (int a = 0; a < 3; ++a) sub[a] = c.origin[a] + (cell[a] * cellKeys_ - c.origin[a]) / s * s;
        marked.insert({o, sub});
      });
    std::vector<size_t> next;
    for (const auto& [o, sub] : marked) {
      next.push_back(regions_.size());
      regions_.push_back({regions_[o].level + 1, sub, {}});
    }
    return next;
  }

  // Finest-lattice points between a brick's probes at `level`.
  int64_t Spacing(int level) const { return level == 0 ? lattice_ : lattice_ / Pow3(level); }
  int64_t Size(int level) const { return Spacing(level) * (AdaptiveBrickSide(level) - 1); }

  template <class F>
  void ForBrick(const Region& r, F&& f) const {
    const int side = AdaptiveBrickSide(r.level);
    const int64_t s = Spacing(r.level);
    for (int k = 0; k < side; ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) f(Key{r.origin[0] + i * s, r.origin[1] + j * s, r.origin[2] + k * s});
  }
  // Each sub-cell of r's brick (its lowest corner) with its tests (AdaptiveCriteria::tests): its
  // centre, and/or points of the next level's lattice inside it (a failing sub-cell's brick holds
  // them): all 8 at level 0 with the centre, else the 2 on its diagonal (a brick has 27 sub-cells:
  // 9 tests each would cost 4 times its 64 probes).
  template <class F>
  void ForSubCells(const Region& r, F&& f) const {
    const int n = AdaptiveBrickSide(r.level) - 1;
    const int64_t s = Spacing(r.level);
    std::vector<Test> tests;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Key sub{r.origin[0] + i * s, r.origin[1] + j * s, r.origin[2] + k * s};
          tests.clear();
          auto add = [&](const int64_t offset[3]) {
            Test t;
            for (int a = 0; a < 3; ++a) {
              t.key[a] = sub[a] + offset[a];
              t.t[a] = double(t.key[a] - r.origin[a]) / double(s);
            }
            tests.push_back(t);
          };
          const AdaptiveTestPoints which = criteria_.tests;
          const int64_t centre[3] = {s / 2, s / 2, s / 2};
          if (which == AdaptiveTestPoints::CentreAndThirds || which == AdaptiveTestPoints::Centre) add(centre);
          for (int c = 0; c < 8; ++c) {
            if (which == AdaptiveTestPoints::Centre || which == AdaptiveTestPoints::None) break;
            const bool diagonal = c == 0 || c == 7;
            if (!diagonal && (r.level > 0 || which == AdaptiveTestPoints::Thirds)) continue;
            const int64_t third[3] = {(1 + (c & 1)) * s / 3, (1 + (c >> 1 & 1)) * s / 3, (1 + (c >> 2 & 1)) * s / 3};
            add(third);
          }
          f(sub, tests);
        }
  }

  Vec3 PositionOf(const Key& k) const {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = out_.min[a] + double(k[a]) * (out_.max[a] - out_.min[a]) / (double(out_.cells[a]) * double(lattice_));
    return p;
  }

  // Rays per test probe: more than a brick probe's, so that the test's own noise, which every
  // comparison of the round carries, weighs less than the brick's.
  int TestRays() const { return settings_.rays * std::max(criteria_.testRayFactor, 1); }

  // The interpolation error a coarse cell's middle would show, from the coarse grid's second
  // differences at its corners: interpolating a probe from its two neighbours along an axis misses
  // by h² f''/2 on a smooth field, the middle of a cell of edge h by h² f''/8, a quarter of it
  // (less the noise, as for a test). The worst over the corners and axes with both neighbours in
  // the grid and valid.
  double CurvatureError(const Region& cell) const {
    const double pooled = PooledNoise(cell.brick);
    double worst = 0;
    for (int c = 0; c < 8; ++c) {
      const Key k{cell.origin[0] + (c & 1) * lattice_, cell.origin[1] + (c >> 1 & 1) * lattice_, cell.origin[2] + (c >> 2 & 1) * lattice_};
      const BakedProbe& middle = baked_.at(k);
      if (!middle.valid) continue;
      for (int a = 0; a < 3; ++a) {
        if (k[a] < lattice_ || k[a] + lattice_ > int64_t(out_.cells[a]) * lattice_) continue;
        Key lo = k, hi = k;
        lo[a] -= lattice_;
        hi[a] += lattice_;
        const BakedProbe &p = baked_.at(lo), &q = baked_.at(hi);
        if (!p.valid || !q.valid) continue;
        ShCoeffs between = p.sh;
        for (int i = 0; i < between.count; ++i)
          for (int ch = 0; ch < 3; ++ch) between.c[i][ch] = 0.5 * (p.sh.c[i][ch] + q.sh.c[i][ch]);
        const double noise = 3.0 * kIrradianceNoise * std::sqrt(Variance(middle, pooled) + 0.25 * (Variance(p, pooled) + Variance(q, pooled)));
        worst = std::max(worst, (IrradianceRelativeError(between, middle.sh) - noise) / 4);
      }
    }
    return worst;
  }

  // Whether some of the sub-cell's 8 corners are inside geometry and some not: a surface crosses
  // it, and the blend there leans on the valid side only (the next level's probes lie nearer it).
  bool PartlyInside(const Region& region, const Key& subOrigin) const {
    const int64_t s = Spacing(region.level);
    int valid = 0;
    for (int c = 0; c < 8; ++c)
      valid += baked_.at(Key{subOrigin[0] + (c & 1) * s, subOrigin[1] + (c >> 1 & 1) * s, subOrigin[2] + (c >> 2 & 1) * s}).valid;
    return valid > 0 && valid < 8;
  }

  // Whether a surface passes through the sub-cell (the distance to geometry below its spacing, as
  // Unity's APV places bricks): some of 64 rays from its centre (a Fibonacci sphere) hits before
  // leaving its box. Every lattice blends probes from both sides of such a surface, whatever the
  // tests say (they are few, and a test probe beside the surface sees only its own side).
  bool SurfaceCrosses(int level, const Key& subOrigin) const {
    const int64_t s = Spacing(level);
    const Vec3 lo = PositionOf(subOrigin), hi = PositionOf(Key{subOrigin[0] + s, subOrigin[1] + s, subOrigin[2] + s});
    const Vec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const int n = 64;
    for (int k = 0; k < n; ++k) {
      const double z = 1 - (2 * k + 1.0) / n, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2.399963229728653 * k;
      const Vec3 d(r * std::cos(phi), z, r * std::sin(phi));
      double exit = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a)
        if (d[a] != 0) exit = std::min(exit, half[a] / std::abs(d[a]));
      if (world_.tracer->Intersect(centre, d, 0, exit).hit) return true;
    }
    return false;
  }

  // Bakes the points of `keys` not baked yet, as one point list in lattice order.
  void Bake(const std::set<Key>& keys, int rays = 0) {
    std::vector<Key> fresh;
    for (const Key& k : keys)
      if (!baked_.count(k)) fresh.push_back(k);
    if (fresh.empty()) return;
    std::vector<Vec3> points;
    points.reserve(fresh.size());
    for (const Key& k : fresh) points.push_back(PositionOf(k));
    ProbeBakeSettings round = settings_;
    if (rays > 0) round.rays = rays;
    round.seed = StreamSeed(settings_.seed, uint64_t(rounds_++), 0xada97ull);
    round.relocate = false;
    const ProbeBakeResult r = BakeProbeShard(world_, {ProbeSet::Points(std::move(points))}, round, Shard{}, onProbeDone_);
    for (size_t q = 0; q < fresh.size(); ++q) baked_.emplace(fresh[q], r.sets[0][q]);
  }

  // The indirection grid and the bricks some cell names, in the order they were made.
  void Assemble() {
    Owners();
    std::vector<char> named(regions_.size(), 0);
    for (size_t r : owner_) named[r] = 1;
    firstOf_.assign(regions_.size(), 0);
    std::set<Key> held, interpolated;
    for (size_t r = 0; r < regions_.size(); ++r) {
      if (!named[r]) continue;
      firstOf_[r] = uint32_t(out_.probes.size());
      out_.probes.insert(out_.probes.end(), regions_[r].brick.begin(), regions_[r].brick.end());
      ForBrick(regions_[r], [&](const Key& k) { (regions_[r].transition && !baked_.count(k) ? interpolated : held).insert(k); });
      ++out_.bricksAtLevel[regions_[r].level];
      out_.transitions += regions_[r].transition;
      out_.untestedAtMaxLevel += regions_[r].level == out_.maxLevel;
    }
    for (size_t r : owner_) {
      out_.level.push_back(uint8_t(regions_[r].level));
      out_.first.push_back(firstOf_[r]);
    }
    out_.baked = held.size();
    out_.tests = baked_.size() - held.size();
    out_.interpolated = interpolated.size();
  }

  // Face probes touching a coarser brick take its interpolation, coarse bricks first.
  void Stitch() {
    std::vector<char> named(regions_.size(), 0);
    for (size_t r : owner_) named[r] = 1;
    for (size_t r : ByLevel()) {
      if (!named[r] || regions_[r].transition) continue;  // a transition's faces on level-0 cells are their interpolation already
      BakedProbe* brick = out_.probes.data() + firstOf_[r];
      ForCoarserNeighbours(r, [&](const Key& key, size_t q, size_t o, const std::array<int64_t, 3>&) {
        const Region& c = regions_[o];
        double t[3];
        for (int a = 0; a < 3; ++a) t[a] = double(key[a] - c.origin[a]) / double(Spacing(c.level));
        brick[q].sh = BlendAdaptiveBlock(out_.probes.data() + firstOf_[o], AdaptiveBrickSide(c.level), t);
        ++out_.stitched;
      });
    }
  }

  const BakeWorld& world_;
  const ProbeBakeSettings& settings_;
  const std::function<void(uint64_t)>& onProbeDone_;
  const AdaptiveCriteria criteria_;
  AdaptiveProbeSet out_;
  int64_t lattice_ = 2;   // finest-lattice points per coarse cell
  int64_t cellKeys_ = 2;  // finest-lattice points per indirection cell
  int rounds_ = 0;
  std::map<Key, BakedProbe> baked_;
  std::vector<Region> regions_;    // in the order they were made
  std::vector<size_t> owner_;      // per indirection cell: its region
  std::vector<uint32_t> firstOf_;  // per region: its brick's first probe in out_.probes
};

}  // namespace

int AdaptiveBrickSide(int level) { return level == 0 ? 2 : 4; }

int AdaptiveMaxLevel(const ProbeSet& coarse, double minSpacing) {
  if (minSpacing <= 0) return 2;
  const Vec3 s = coarse.Spacing();
  const double finest = std::min({s.x, s.y, s.z});
  int level = 0;
  while (level < kMaxAdaptiveLevel && finest / Pow3(level + 1) >= minSpacing * (1 - 1e-9)) ++level;
  return level;
}

size_t AdaptiveProbeSet::IndirectionIndex(int i, int j, int k) const {
  const auto n = IndirectionCells();
  return size_t(i) + size_t(n[0]) * (size_t(j) + size_t(n[1]) * size_t(k));
}

int AdaptiveProbeSet::BrickSpan(int brickLevel) const { return subdivision / Pow3(std::max(brickLevel, 1) - 1); }

Vec3 AdaptiveProbeSet::CellSize() const {
  Vec3 s;
  for (int a = 0; a < 3; ++a) s[a] = (max[a] - min[a]) / cells[a];
  return s;
}

AdaptiveProbeSet BakeAdaptiveProbes(const BakeWorld& world, const ProbeSet& coarse, double error, double minSpacing,
                                    const ProbeBakeSettings& settings, const std::function<void(uint64_t)>& onProbeDone,
                                    const AdaptiveCriteria& criteria) {
  if (coarse.kind != ProbeSet::Kind::Grid || coarse.counts[0] < 2 || coarse.counts[1] < 2 || coarse.counts[2] < 2)
    throw UsageError("adaptive placement needs a grid of at least 2 probes along every axis");
  if (!(error > 0)) throw UsageError("adaptive placement needs a positive error target");
  return Placement(world, coarse, error, minSpacing, settings, onProbeDone, criteria).Run();
}

ShCoeffs BlendAdaptiveBlock(const BakedProbe* brick, int side, const double t[3]) {
  size_t index[8];
  double weight[8];
  BlockCorners(side, t, index, weight);
  ValidWeights(brick, index, weight);
  ShCoeffs out;
  out.count = brick[0].sh.count;
  for (int c = 0; c < 8; ++c) {
    if (weight[c] == 0) continue;
    for (int i = 0; i < out.count; ++i)
      for (int ch = 0; ch < 3; ++ch) out.c[i][ch] += weight[c] * brick[index[c]].sh.c[i][ch];
  }
  return out;
}

ShCoeffs SampleAdaptive(const AdaptiveProbeSet& set, const Vec3& p) {
  const auto n = set.IndirectionCells();
  int cell[3];
  double g[3];
  for (int a = 0; a < 3; ++a) {
    const double extent = set.max[a] - set.min[a];
    g[a] = extent > 0 ? std::clamp((p[a] - set.min[a]) / extent * n[a], 0.0, double(n[a])) : 0.0;
    cell[a] = std::min(int(g[a]), n[a] - 1);
  }
  const size_t c = set.IndirectionIndex(cell[0], cell[1], cell[2]);
  const int level = set.level[c], side = AdaptiveBrickSide(level), span = set.BrickSpan(level);
  double t[3];
  for (int a = 0; a < 3; ++a) {
    const int brickOrigin = cell[a] / span * span;  // the cell's brick starts at a multiple of its span
    t[a] = (g[a] - double(brickOrigin)) / span * (side - 1);
  }
  return BlendAdaptiveBlock(set.probes.data() + set.first[c], side, t);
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

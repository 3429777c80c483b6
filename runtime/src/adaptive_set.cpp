#include "probebake/runtime/adaptive_set.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "adaptive_set_reader.h"
#include "probebake/runtime/error.h"
#include "probebake/runtime/probe_file.h"

namespace probebake::runtime {
namespace {

int Pow3(int l) {
  int p = 1;
  while (l-- > 0) p *= 3;
  return p;
}

class AdaptiveFields {
 public:
  AdaptiveFields(const std::string& file, const std::string& field) : file_(file), field_(field) {}
  [[noreturn]] void Fail(const std::string& key, const std::string& why) const {
    throw Error("cannot read '" + file_ + "': " + field_ + "." + key + ": " + why);
  }
  const JsonValue& Member(const JsonValue& v, const std::string& key) const {
    const JsonValue* m = v.Find(key);
    if (!m) Fail(key, "missing");
    return *m;
  }
  const std::vector<JsonValue>& Array(const JsonValue& v, const std::string& key, size_t size) const {
    const JsonValue& a = Member(v, key);
    if (a.type != JsonValue::Type::Array) Fail(key, "an array expected");
    if (a.array.size() != size) Fail(key, std::to_string(size) + " entries expected, it has " + std::to_string(a.array.size()));
    return a.array;
  }
  uint64_t Integer(const JsonValue& v, const std::string& key, uint64_t max) const {
    if (v.type != JsonValue::Type::Number || v.number < 0 || v.number != std::floor(v.number) || v.number > double(max))
      Fail(key, "an integer from 0 to " + std::to_string(max) + " expected");
    return uint64_t(v.number);
  }
  // Member `key` of `object`: 3 numbers.
  Vec3 Vector(const JsonValue& object, const std::string& key) const {
    const auto& a = Array(object, key, 3);
    Vec3 out;
    for (int i = 0; i < 3; ++i) {
      if (a[i].type != JsonValue::Type::Number) Fail(key, "3 numbers expected");
      out[i] = a[i].number;
    }
    return out;
  }

 private:
  const std::string& file_;
  const std::string& field_;
};

}  // namespace

int AdaptiveIndirection::BrickSide(int level) { return level == 0 ? 2 : 4; }

int AdaptiveIndirection::BrickSpan(int brickLevel) const { return subdivision / Pow3(std::max(brickLevel, 1) - 1); }

size_t AdaptiveIndirection::Locate(const Vec3& p, double t[3]) const {
  const auto n = Cells();
  int cell[3];
  double g[3];
  for (int a = 0; a < 3; ++a) {
    const double extent = max[a] - min[a];
    g[a] = extent > 0 ? (p[a] - min[a]) / extent * n[a] : 0.0;
    g[a] = g[a] < 0 ? 0 : g[a] > n[a] ? double(n[a]) : g[a];
    cell[a] = std::min(int(g[a]), n[a] - 1);
  }
  const size_t c = size_t(cell[0]) + size_t(n[0]) * (size_t(cell[1]) + size_t(n[1]) * size_t(cell[2]));
  const int span = BrickSpan(level[c]), side = BrickSide(level[c]);
  for (int a = 0; a < 3; ++a) {
    const int brickOrigin = cell[a] / span * span;  // the cell's brick starts at a multiple of its span
    t[a] = (g[a] - double(brickOrigin)) / span * (side - 1);
  }
  return c;
}

AdaptiveIndirection ReadAdaptiveIndirection(const JsonValue& v, const std::string& field, const std::string& file, size_t count) {
  const AdaptiveFields f(file, field);
  AdaptiveIndirection a;
  a.min = f.Vector(v, "min");
  a.max = f.Vector(v, "max");
  a.maxLevel = int(f.Integer(f.Member(v, "max_level"), "max_level", kMaxAdaptiveLevel));
  const int finestSubdivision = a.maxLevel <= 1 ? 1 : Pow3(a.maxLevel - 1);
  a.subdivision = int(f.Integer(f.Member(v, "subdivision"), "subdivision", uint64_t(finestSubdivision)));
  if (a.subdivision < 1 || finestSubdivision % a.subdivision != 0)
    f.Fail("subdivision", "a power of 3 up to 3^(max_level - 1) expected, it is " + std::to_string(a.subdivision));
  const auto& cells = f.Array(v, "cells", 3);
  uint64_t cellCount = 1;
  for (int k = 0; k < 3; ++k) {
    a.cells[k] = int(f.Integer(cells[k], "cells", uint64_t(1) << 20));
    if (a.cells[k] < 1) f.Fail("cells", "at least 1 cell per axis");
    if (!(a.max[k] > a.min[k])) f.Fail("max", "not above min on axis " + std::to_string(k));
    cellCount *= uint64_t(a.cells[k]) * uint64_t(a.subdivision);
    if (cellCount > (uint64_t(1) << 26)) f.Fail("cells", "more than 2^26 indirection cells");
  }
  const auto& levels = f.Array(v, "cell_level", size_t(cellCount));
  const auto& firsts = f.Array(v, "cell_first", size_t(cellCount));
  std::map<uint64_t, int> bricks;  // first probe -> level
  for (size_t c = 0; c < levels.size(); ++c) {
    const int level = int(f.Integer(levels[c], "cell_level", uint64_t(a.maxLevel)));
    if (level >= 2 && a.subdivision % Pow3(level - 1) != 0)
      f.Fail("cell_level", "cell " + std::to_string(c) + "'s level " + std::to_string(level) + " is finer than the subdivision");
    const uint64_t first = f.Integer(firsts[c], "cell_first", count);
    if (const auto [it, fresh] = bricks.emplace(first, level); !fresh && it->second != level)
      f.Fail("cell_level",
             "cells name the brick at " + std::to_string(first) + " with levels " + std::to_string(it->second) + " and " + std::to_string(level));
    a.level.push_back(uint8_t(level));
    a.first.push_back(uint32_t(first));
  }
  // The bricks tile the set's probes: each starts where the one before it ends.
  uint64_t next = 0;
  for (const auto& [first, level] : bricks) {
    if (first != next)
      f.Fail("cell_first",
             "the brick at " + std::to_string(first) + " does not follow the one before it (which ends at " + std::to_string(next) + ")");
    const uint64_t side = uint64_t(AdaptiveIndirection::BrickSide(level));
    next += side * side * side;
  }
  if (next != count) f.Fail("count", std::to_string(count) + " is not the " + std::to_string(next) + " probes of the bricks");
  return a;
}

ShCoeffs SampleAdaptiveSet(const ProbeFile& file, const ProbeSetInfo& set, const Vec3& p) {
  const AdaptiveIndirection& a = set.adaptive;
  double t[3];
  const size_t c = a.Locate(p, t);
  const int side = AdaptiveIndirection::BrickSide(a.level[c]);
  const size_t brick = set.first + a.first[c];
  int lo[3];
  double frac[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(int(t[k]), side - 2);
    frac[k] = t[k] - lo[k];
  }
  double weight[8];
  size_t index[8];
  double validSum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1;
    size_t ijk[3];
    for (int k = 0; k < 3; ++k) {
      const int up = (corner >> k) & 1;
      ijk[k] = size_t(lo[k]) + size_t(up);
      w *= up ? frac[k] : 1.0 - frac[k];
    }
    weight[corner] = w;
    index[corner] = brick + ijk[0] + size_t(side) * (ijk[1] + size_t(side) * ijk[2]);
    if (w > 0 && file.Probes()[index[corner]].valid) validSum += w;
  }
  ShCoeffs stored;
  stored.count = file.Coeffs();
  for (int corner = 0; corner < 8; ++corner) {
    double w = weight[corner];
    if (validSum > 0) w = file.Probes()[index[corner]].valid ? w / validSum : 0.0;
    if (w == 0) continue;
    const ShCoeffs s = file.Stored(index[corner]);
    for (int i = 0; i < stored.count; ++i)
      for (int ch = 0; ch < 3; ++ch) stored.c[i][ch] += w * s.c[i][ch];
  }
  return ToRaw(stored, file.Convention());  // the presets are linear: blending stored values then undoing is the same
}

}  // namespace probebake::runtime

#include "probebake/runtime/probe_file.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "adaptive_set_reader.h"
#include "grid_taps.h"
#include "json.h"
#include "probebake/runtime/error.h"
#include "quote.h"
#include "read_bytes.h"

namespace probebake::runtime {
namespace {

constexpr int kProbeFileFormatVersion = 1;  // the version this reader knows

// Typed access to the JSON with the field's path in every error.
class Fields {
 public:
  explicit Fields(const std::string& file) : file_(file) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& why) const {
    throw Error("cannot read '" + file_ + "': " + field + ": " + why);
  }
  const JsonValue& Member(const JsonValue& object, const std::string& field, const std::string& key) const {
    const JsonValue* v = object.Find(key);
    if (!v) Fail(field, "missing");
    return *v;
  }
  const JsonValue& Object(const JsonValue& v, const std::string& field) const {
    if (v.type != JsonValue::Type::Object) Fail(field, "an object expected");
    return v;
  }
  const std::vector<JsonValue>& Array(const JsonValue& v, const std::string& field) const {
    if (v.type != JsonValue::Type::Array) Fail(field, "an array expected");
    return v.array;
  }
  const std::vector<JsonValue>& Array(const JsonValue& v, const std::string& field, size_t size) const {
    const auto& a = Array(v, field);
    if (a.size() != size) Fail(field, std::to_string(size) + " entries expected, it has " + std::to_string(a.size()));
    return a;
  }
  const std::string& String(const JsonValue& v, const std::string& field) const {
    if (v.type != JsonValue::Type::String) Fail(field, "a string expected");
    return v.string;
  }
  bool Bool(const JsonValue& v, const std::string& field) const {
    if (v.type != JsonValue::Type::Bool) Fail(field, "true or false expected");
    return v.boolean;
  }
  double Number(const JsonValue& v, const std::string& field) const {
    if (v.type != JsonValue::Type::Number) Fail(field, "a number expected");
    return v.number;  // the parser gives only finite numbers
  }
  uint64_t Integer(const JsonValue& v, const std::string& field, uint64_t max) const {
    const double d = Number(v, field);
    if (d < 0 || d != std::floor(d) || d > double(max)) Fail(field, "an integer from 0 to " + std::to_string(max) + " expected");
    return uint64_t(d);
  }
  Vec3 Vector(const JsonValue& v, const std::string& field) const {
    const auto& a = Array(v, field, 3);
    return {Number(a[0], field + "[0]"), Number(a[1], field + "[1]"), Number(a[2], field + "[2]")};
  }
  // The per-probe entries: element `index` of array `field`, its name built only for an error.
  Vec3 VectorAt(const JsonValue& v, const char* field, size_t index) const {
    if (v.type == JsonValue::Type::Array && v.array.size() == 3 && v.array[0].type == JsonValue::Type::Number &&
        v.array[1].type == JsonValue::Type::Number && v.array[2].type == JsonValue::Type::Number)
      return {v.array[0].number, v.array[1].number, v.array[2].number};
    return Vector(v, Name(field, index));
  }
  bool BoolAt(const JsonValue& v, const char* field, size_t index) const {
    return v.type == JsonValue::Type::Bool ? v.boolean : Bool(v, Name(field, index));
  }
  double NumberAt(const JsonValue& v, const char* field, size_t index) const {
    return v.type == JsonValue::Type::Number ? v.number : Number(v, Name(field, index));
  }
  const std::string& File() const { return file_; }
  static std::string Name(const char* field, size_t index) { return std::string(field) + "[" + std::to_string(index) + "]"; }

 private:
  const std::string& file_;
};

std::string Index(const std::string& field, size_t i) { return field + "[" + std::to_string(i) + "]"; }

ProbeSetInfo ReadSet(const Fields& f, const JsonValue& v, const std::string& field) {
  f.Object(v, field);
  ProbeSetInfo s;
  s.name = f.String(f.Member(v, field, "name"), field + ".name");
  s.first = size_t(f.Integer(f.Member(v, field, "first"), field + ".first", kMaxProbeCount));
  s.count = size_t(f.Integer(f.Member(v, field, "count"), field + ".count", kMaxProbeCount));
  const std::string& kind = f.String(f.Member(v, field, "kind"), field + ".kind");
  if (kind == "grid") {
    s.kind = ProbeSetInfo::Kind::Grid;
    s.min = f.Vector(f.Member(v, field, "min"), field + ".min");
    s.max = f.Vector(f.Member(v, field, "max"), field + ".max");
    const auto& counts = f.Array(f.Member(v, field, "counts"), field + ".counts", 3);
    uint64_t product = 1;
    for (int a = 0; a < 3; ++a) {
      const uint64_t n = f.Integer(counts[a], Index(field + ".counts", a), kMaxProbeCount);
      if (n == 0) f.Fail(Index(field + ".counts", a), "at least 1 probe per axis");
      s.counts[a] = int(n);
      product *= n;
      if (product > kMaxProbeCount) f.Fail(field + ".counts", "more than " + std::to_string(kMaxProbeCount) + " probes");
      if (s.max[a] < s.min[a]) f.Fail(field + ".max", "below min on axis " + std::to_string(a));
      s.spacing[a] = n > 1 ? (s.max[a] - s.min[a]) / double(n - 1) : 0.0;
      if (!std::isfinite(s.spacing[a])) f.Fail(field + ".max", "the grid's extent overflows");
    }
    if (product != s.count) f.Fail(field + ".count", std::to_string(s.count) + " is not counts' product " + std::to_string(product));
    if (const JsonValue* spacing = v.Find("spacing")) f.Vector(*spacing, field + ".spacing");  // informative: derived from min/max/counts
  } else if (kind == "points") {
    const auto& points = f.Array(f.Member(v, field, "points"), field + ".points", s.count);
    const std::string name = field + ".points";
    for (size_t i = 0; i < points.size(); ++i) s.points.push_back(f.VectorAt(points[i], name.c_str(), i));
  } else if (kind == "adaptive") {
    s.kind = ProbeSetInfo::Kind::Adaptive;
    s.adaptive = ReadAdaptiveIndirection(v, field, f.File(), s.count);
  } else {
    f.Fail(field + ".kind", Quote(kind) + " is not \"grid\", \"points\" or \"adaptive\"");
  }
  return s;
}

uint32_t LittleEndianU32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
}

}  // namespace

std::string ProbeBinaryPath(const std::string& jsonPath) {
  const size_t slash = jsonPath.find_last_of('/');
  const size_t dot = jsonPath.find_last_of('.');
  const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (hasExtension ? jsonPath.substr(0, dot) : jsonPath) + ".bin";
}

ProbeFile ProbeFile::Read(const std::string& jsonPath) {
  const std::string binPath = ProbeBinaryPath(jsonPath);
  ProbeFile file = ParseDescription(ReadFileBytes(jsonPath, kMaxProbeJsonBytes), jsonPath);
  // The binary is read only once the JSON has said how large it must be.
  const uint64_t bytes = uint64_t(file.probes_.size()) * uint64_t(file.coeffs_) * 3 * 4;
  file.DecodeBinary(ReadFileBytes(binPath, bytes + 1), jsonPath, binPath);
  return file;
}

ProbeFile ProbeFile::Parse(std::string_view json, std::string_view bin, const std::string& jsonName, const std::string& binName) {
  ProbeFile file = ParseDescription(json, jsonName);
  file.DecodeBinary(bin, jsonName, binName);
  return file;
}

ProbeFile ProbeFile::ParseDescription(std::string_view json, const std::string& jsonName) {
  if (json.size() > kMaxProbeJsonBytes) throw Error("cannot read '" + jsonName + "': larger than " + std::to_string(kMaxProbeJsonBytes) + " bytes");
  const JsonValue root = ParseJson(json, jsonName);
  const Fields f(jsonName);
  f.Object(root, "the file");
  ProbeFile file;
  if (f.String(f.Member(root, "format", "format"), "format") != "probebake-probes")
    f.Fail("format", "not \"probebake-probes\": not a probebake probe file");
  const uint64_t version = f.Integer(f.Member(root, "format_version", "format_version"), "format_version", 1000000);
  if (version != kProbeFileFormatVersion)
    f.Fail("format_version", std::to_string(version) + " is not the version this reader knows (" + std::to_string(kProbeFileFormatVersion) + ")");
  file.coeffs_ = int(f.Integer(f.Member(root, "coeffs", "coeffs"), "coeffs", 16));
  if (file.coeffs_ != 4 && file.coeffs_ != 9 && file.coeffs_ != 16) f.Fail("coeffs", std::to_string(file.coeffs_) + " is not 4, 9 or 16");
  const std::string& convention = f.String(f.Member(root, "convention", "convention"), "convention");
  const auto parsed = ParseConvention(convention);
  if (!parsed) f.Fail("convention", "unknown preset " + Quote(convention));
  file.convention_ = *parsed;
  const uint64_t probeCount = f.Integer(f.Member(root, "probe_count", "probe_count"), "probe_count", kMaxProbeCount);

  const auto& sets = f.Array(f.Member(root, "sets", "sets"), "sets");
  size_t first = 0;
  for (size_t s = 0; s < sets.size(); ++s) {
    ProbeSetInfo set = ReadSet(f, sets[s], Index("sets", s));
    if (set.first != first)
      f.Fail(Index("sets", s) + ".first", std::to_string(set.first) + " does not follow the sets before it (" + std::to_string(first) + ")");
    first += set.count;
    if (first > probeCount) f.Fail("sets", "hold more probes than probe_count " + std::to_string(probeCount));
    file.sets_.push_back(std::move(set));
  }
  if (first != probeCount) f.Fail("sets", "hold " + std::to_string(first) + " probes, probe_count says " + std::to_string(probeCount));

  const JsonValue& probes = f.Object(f.Member(root, "probes", "probes"), "probes");
  const size_t n = size_t(probeCount);
  const auto& position = f.Array(f.Member(probes, "probes", "position"), "probes.position", n);
  const auto& valid = f.Array(f.Member(probes, "probes", "valid"), "probes.valid", n);
  const auto& relocated = f.Array(f.Member(probes, "probes", "relocated"), "probes.relocated", n);
  const auto& filled = f.Array(f.Member(probes, "probes", "filled"), "probes.filled", n);
  const auto& backface = f.Array(f.Member(probes, "probes", "backface_fraction"), "probes.backface_fraction", n);
  const auto& noise = f.Array(f.Member(probes, "probes", "noise"), "probes.noise", n);
  const auto& rays = f.Array(f.Member(probes, "probes", "rays"), "probes.rays", n);
  file.probes_.resize(n);
  for (size_t p = 0; p < n; ++p) {
    ProbeInfo& info = file.probes_[p];
    info.position = f.VectorAt(position[p], "probes.position", p);
    info.valid = f.BoolAt(valid[p], "probes.valid", p);
    info.relocated = f.BoolAt(relocated[p], "probes.relocated", p);
    info.filled = f.BoolAt(filled[p], "probes.filled", p);
    info.backfaceFraction = f.NumberAt(backface[p], "probes.backface_fraction", p);
    info.noise = f.NumberAt(noise[p], "probes.noise", p);
    const double r = f.NumberAt(rays[p], "probes.rays", p);
    info.rays =
        r >= 0 && r == std::floor(r) && r <= 9007199254740992.0 ? uint64_t(r) : f.Integer(rays[p], Fields::Name("probes.rays", p), uint64_t(1) << 53);
  }

  if (const JsonValue* textures = root.Find("textures")) {
    const auto& list = f.Array(*textures, "textures");
    for (size_t t = 0; t < list.size(); ++t) {
      const std::string field = Index("textures", t);
      f.Object(list[t], field);
      ProbeTextureInfo info;
      info.set = size_t(f.Integer(f.Member(list[t], field, "set"), field + ".set", kMaxProbeCount));
      if (info.set >= file.sets_.size() || file.sets_[info.set].kind != ProbeSetInfo::Kind::Grid) f.Fail(field + ".set", "not a grid set");
      info.coefficient = int(f.Integer(f.Member(list[t], field, "coefficient"), field + ".coefficient", uint64_t(file.coeffs_ - 1)));
      info.file = f.String(f.Member(list[t], field, "file"), field + ".file");
      file.textures_.push_back(std::move(info));
    }
  }

  // binary: what NAME.bin must be. Its size is checked against the JSON before anything is decoded.
  const JsonValue& binary = f.Object(f.Member(root, "binary", "binary"), "binary");
  if (f.String(f.Member(binary, "binary", "type"), "binary.type") != "float32") f.Fail("binary.type", "not float32");
  if (f.String(f.Member(binary, "binary", "endianness"), "binary.endianness") != "little") f.Fail("binary.endianness", "not little");
  const auto& shape = f.Array(f.Member(binary, "binary", "shape"), "binary.shape", 3);
  if (f.Integer(shape[0], "binary.shape[0]", kMaxProbeCount) != probeCount || f.Integer(shape[1], "binary.shape[1]", 16) != uint64_t(file.coeffs_) ||
      f.Integer(shape[2], "binary.shape[2]", 3) != 3)
    f.Fail("binary.shape", "is not [probe_count, coeffs, 3]");
  const uint64_t bytes = probeCount * uint64_t(file.coeffs_) * 3 * 4;
  if (f.Integer(f.Member(binary, "binary", "bytes"), "binary.bytes", kMaxProbeCount * 16 * 12) != bytes)
    f.Fail("binary.bytes", "is not probe_count x coeffs x 3 x 4 = " + std::to_string(bytes));
  return file;
}

void ProbeFile::DecodeBinary(std::string_view bin, const std::string& jsonName, const std::string& binName) {
  const uint64_t bytes = uint64_t(probes_.size()) * uint64_t(coeffs_) * 3 * 4;
  if (bin.size() != bytes)
    throw Error("cannot read '" + binName + "': " + (bin.size() > bytes ? "more than " + std::to_string(bytes) : std::to_string(bin.size())) +
                " bytes, " + jsonName + " says " + std::to_string(bytes) + " (" + std::to_string(probes_.size()) + " probes x " +
                std::to_string(coeffs_) + " coefficients x RGB float32)");
  coefficients_.resize(bytes / 4);
  for (size_t k = 0; k < coefficients_.size(); ++k) {
    const uint32_t u = LittleEndianU32(bin.data() + 4 * k);
    float v;
    std::memcpy(&v, &u, 4);
    if (!std::isfinite(v)) {
      const size_t perProbe = size_t(coeffs_) * 3;
      throw Error("cannot read '" + binName + "': probe " + std::to_string(k / perProbe) + ", coefficient " + std::to_string(k % perProbe / 3) +
                  " is not a finite number");
    }
    coefficients_[k] = v;
  }
}

ShCoeffs ProbeFile::Stored(size_t index) const {
  if (index >= probes_.size()) throw Error("probe " + std::to_string(index) + " is out of range (" + std::to_string(probes_.size()) + " probes)");
  ShCoeffs sh;
  sh.count = coeffs_;
  const float* p = coefficients_.data() + index * size_t(coeffs_) * 3;
  for (int i = 0; i < coeffs_; ++i)
    for (int ch = 0; ch < 3; ++ch) sh.c[i][ch] = p[3 * i + ch];
  return sh;
}

ShCoeffs ProbeFile::Raw(size_t index) const { return ToRaw(Stored(index), convention_); }

size_t ProbeFile::ProbeIndex(size_t set, int i, int j, int k) const {
  if (set >= sets_.size()) throw Error("set " + std::to_string(set) + " is out of range (" + std::to_string(sets_.size()) + " sets)");
  const ProbeSetInfo& s = sets_[set];
  if (s.kind != ProbeSetInfo::Kind::Grid) {  // a point list, or an adaptive set's bricks in order
    if (i < 0 || size_t(i) >= s.count || j != 0 || k != 0) throw Error("probe " + std::to_string(i) + " is out of set " + std::to_string(set));
    return s.first + size_t(i);
  }
  if (i < 0 || j < 0 || k < 0 || i >= s.counts[0] || j >= s.counts[1] || k >= s.counts[2])
    throw Error("probe (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ") is outside grid " + std::to_string(set));
  return s.first + size_t(i) + size_t(s.counts[0]) * (size_t(j) + size_t(s.counts[1]) * size_t(k));
}

ShCoeffs ProbeFile::Sample(size_t set, const Vec3& p) const {
  if (set >= sets_.size()) throw Error("set " + std::to_string(set) + " is out of range (" + std::to_string(sets_.size()) + " sets)");
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) throw Error("the sample point is not finite");
  const ProbeSetInfo& s = sets_[set];
  ShCoeffs out;
  out.count = coeffs_;
  if (s.count == 0) return out;
  if (s.kind == ProbeSetInfo::Kind::Adaptive) return SampleAdaptiveSet(*this, s, p);
  if (s.kind == ProbeSetInfo::Kind::Points) {
    size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    bool bestValid = false;
    for (size_t q = 0; q < s.count; ++q) {
      const ProbeInfo& probe = probes_[s.first + q];
      const double dx = probe.position[0] - p[0], dy = probe.position[1] - p[1], dz = probe.position[2] - p[2];
      const double distance = dx * dx + dy * dy + dz * dz;
      if ((probe.valid && !bestValid) || (probe.valid == bestValid && distance < bestDistance)) {
        best = q;
        bestDistance = distance;
        bestValid = probe.valid;
      }
    }
    return Raw(s.first + best);
  }
  const auto taps = GridTaps(s, p, [&](int i, int j, int k) { return probes_[ProbeIndex(set, i, j, k)].valid; });
  ShCoeffs stored;
  stored.count = coeffs_;
  for (const GridTap& tap : taps) {
    if (tap.weight == 0) continue;
    const float* c = coefficients_.data() + ProbeIndex(set, tap.i, tap.j, tap.k) * size_t(coeffs_) * 3;
    for (int i = 0; i < coeffs_; ++i)
      for (int ch = 0; ch < 3; ++ch) stored.c[i][ch] += tap.weight * double(c[3 * i + ch]);
  }
  // The presets are linear, per coefficient: blending the stored values and then undoing the
  // preset is the same as blending raw ones.
  return ToRaw(stored, convention_);
}

}  // namespace probebake::runtime

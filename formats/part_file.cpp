#include "probebake/formats/part_file.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>

#include <sys/stat.h>

#include "probebake/core/error.h"
#include "probebake/sh/coeffs.h"

namespace probebake {
namespace {

constexpr int kPartFormatVersion = 1;

std::string Hex64(uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

uint64_t ParseHex64(const std::string& text, const std::string& where) {
  PROBEBAKE_CHECK(text.size() == 16 && text.find_first_not_of("0123456789abcdef") == std::string::npos,
                  where + ": \"batch\" must be 16 lower-case hex digits");
  return std::stoull(text, nullptr, 16);
}

// A non-negative integer member no larger than `most`.
uint64_t Count(const nlohmann::json& j, const char* key, uint64_t most, const std::string& where) {
  const auto it = j.find(key);
  PROBEBAKE_CHECK(it != j.end() && it->is_number_unsigned() && it->get<uint64_t>() <= most,
                  where + ": \"" + key + "\" must be an integer from 0 to " + std::to_string(most));
  return it->get<uint64_t>();
}

std::string Text(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  PROBEBAKE_CHECK(it != j.end() && it->is_string(), where + ": \"" + key + "\" must be a string");
  return it->get<std::string>();
}

// Doubles as their bit patterns: exact, NaN and Inf included (JSON numbers are neither).
std::string DoubleBits(const double* v, size_t n) {
  std::string text;
  for (size_t i = 0; i < n; ++i) {
    uint64_t u;
    std::memcpy(&u, &v[i], 8);
    text += Hex64(u);
  }
  return text;
}

std::vector<double> ParseDoubleBits(const nlohmann::json& j, const char* key, size_t most, const std::string& where) {
  const auto it = j.find(key);
  const std::string how = where + ": \"" + key + "\" must be doubles as 16 hex digits each";
  PROBEBAKE_CHECK(it != j.end() && it->is_string(), how);
  const std::string& text = it->get_ref<const std::string&>();
  PROBEBAKE_CHECK(
      !text.empty() && text.size() % 16 == 0 && text.size() / 16 <= most && text.find_first_not_of("0123456789abcdef") == std::string::npos, how);
  std::vector<double> v(text.size() / 16);
  for (size_t i = 0; i < v.size(); ++i) {
    const uint64_t u = std::stoull(text.substr(16 * i, 16), nullptr, 16);
    std::memcpy(&v[i], &u, 8);
  }
  return v;
}

bool Flag(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  PROBEBAKE_CHECK(it != j.end() && it->is_boolean(), where + ": \"" + key + "\" must be true or false");
  return it->get<bool>();
}

Vec3 ParseVec3Bits(const nlohmann::json& j, const char* key, const std::string& where) {
  const std::vector<double> v = ParseDoubleBits(j, key, 3, where);
  PROBEBAKE_CHECK(v.size() == 3, where + ": \"" + key + "\" must be 3 doubles");
  return {v[0], v[1], v[2]};
}

double ParseDouble(const nlohmann::json& j, const char* key, const std::string& where) {
  const std::vector<double> v = ParseDoubleBits(j, key, 1, where);
  return v[0];
}

BakedProbe ParseProbe(const nlohmann::json& j, const std::string& where) {
  BakedProbe p;
  p.valid = Flag(j, "valid", where);
  p.relocated = Flag(j, "relocated", where);
  p.rays = int(Count(j, "rays", uint64_t(std::numeric_limits<int>::max()), where));
  p.cast = Count(j, "cast", std::numeric_limits<uint64_t>::max(), where);
  p.position = ParseVec3Bits(j, "position", where);
  p.requested = ParseVec3Bits(j, "requested", where);
  p.backFaceFraction = ParseDouble(j, "backface", where);
  p.noise = ParseDouble(j, "noise", where);
  const std::vector<double> sh = ParseDoubleBits(j, "sh", 3 * kMaxShCoeffs, where);
  PROBEBAKE_CHECK(sh.size() % 3 == 0 && IsShCoeffCount(int(sh.size() / 3)), where + ": \"sh\" must hold 4, 9 or 16 RGB coefficients");
  p.sh.count = int(sh.size() / 3);
  for (int i = 0; i < p.sh.count; ++i)
    for (int c = 0; c < 3; ++c) p.sh.c[i][c] = sh[3 * i + c];
  return p;
}

// "backface_source", when present: the probe's index into the scene's sources, and their names.
void ParseBackFaceSource(const nlohmann::json& j, const std::string& where, BakedProbe& p, TriangleSource& source) {
  const auto it = j.find("backface_source");
  if (it == j.end()) return;
  const std::string w = where + ": \"backface_source\"";
  PROBEBAKE_CHECK(it->is_object(), w + " must be an object");
  const uint64_t most = uint64_t(std::numeric_limits<int32_t>::max());
  p.backFaceSource = int32_t(Count(*it, "index", most, w));
  source.mesh = Text(*it, "mesh", w);
  source.node = Text(*it, "node", w);
  auto index = [&](const char* key) {  // −1: not known
    const auto k = it->find(key);
    PROBEBAKE_CHECK(k != it->end() && k->is_number_integer() && k->get<int64_t>() >= -1 && k->get<int64_t>() <= int64_t(most),
                    w + ": \"" + key + "\" must be an integer from -1");
    return int(k->get<int64_t>());
  };
  source.meshIndex = index("mesh_index");
  source.nodeIndex = index("node_index");
}

}  // namespace

std::string PartHeaderLine(const PartHeader& h) {
  nlohmann::ordered_json j;
  j["probebake_part"] = kPartFormatVersion;
  j["command"] = h.command;
  j["batch"] = Hex64(h.batch);
  j["shard"] = h.shard;
  j["shards"] = h.shards;
  j["items"] = h.items;
  if (!h.bake.empty()) j["bake"] = nlohmann::ordered_json::parse(h.bake);
  return j.dump() + "\n";
}

std::string PartItemLine(const PartItem& item, const TriangleSource& backFaceSource) {
  nlohmann::ordered_json j;
  j["index"] = item.index;
  if (item.probe) {
    const BakedProbe& p = *item.probe;
    j["valid"] = p.valid;
    j["relocated"] = p.relocated;
    j["rays"] = p.rays;
    j["cast"] = p.cast;
    const double position[3] = {p.position.x, p.position.y, p.position.z}, requested[3] = {p.requested.x, p.requested.y, p.requested.z};
    j["position"] = DoubleBits(position, 3);
    j["requested"] = DoubleBits(requested, 3);
    j["backface"] = DoubleBits(&p.backFaceFraction, 1);
    j["noise"] = DoubleBits(&p.noise, 1);
    std::vector<double> sh;
    for (int i = 0; i < p.sh.count; ++i) sh.insert(sh.end(), p.sh.c[i].begin(), p.sh.c[i].end());
    j["sh"] = DoubleBits(sh.data(), sh.size());
    if (p.backFaceSource >= 0) {
      const TriangleSource& s = backFaceSource;
      j["backface_source"] = {
          {"index", p.backFaceSource}, {"mesh", s.mesh}, {"mesh_index", s.meshIndex}, {"node", s.node}, {"node_index", s.nodeIndex}};
    }
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  }
  j["file"] = item.file;
  j["text"] = item.text;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

PartFile ReadPartFile(const std::string& path) {
  // A regular file only: a device or FIFO could feed getline without end.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw Error("cannot read '" + path + "': not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  PartFile part;
  part.path = path;
  std::string line;
  uint64_t lineNumber = 0;
  bool haveHeader = false;
  uint64_t next = 0;  // the index the next item must have
  while (std::getline(in, line)) {
    ++lineNumber;
    const std::string where = "'" + path + "' line " + std::to_string(lineNumber);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const std::exception&) {
      throw Error(where + ": not a JSON object (is this a part file written by --shard?)");
    }
    PROBEBAKE_CHECK(j.is_object(), where + ": not a JSON object");
    if (!haveHeader) {
      PROBEBAKE_CHECK(j.contains("probebake_part"), "'" + path + "' is not a part file written by --shard (no \"probebake_part\" header)");
      PROBEBAKE_CHECK(Count(j, "probebake_part", 1000, where) == kPartFormatVersion,
                      where + ": part format " + j["probebake_part"].dump() + " is not the one this probebake reads (1)");
      PartHeader& h = part.header;
      h.command = Text(j, "command", where);
      h.batch = ParseHex64(Text(j, "batch", where), where);
      h.shards = int(Count(j, "shards", 1u << 20, where));
      PROBEBAKE_CHECK(h.shards >= 1, where + ": \"shards\" must be at least 1");
      h.shard = int(Count(j, "shard", uint64_t(h.shards - 1), where));
      h.items = Count(j, "items", std::numeric_limits<uint32_t>::max(), where);
      if (h.command == "probes") {
        PROBEBAKE_CHECK(j.contains("bake") && j["bake"].is_object(), where + ": a \"probes\" part needs its \"bake\" object");
        h.bake = j["bake"].dump();
      }
      next = uint64_t(h.shard);
      haveHeader = true;
      continue;
    }
    PartItem item;
    item.index = Count(j, "index", std::numeric_limits<uint64_t>::max(), where);
    if (part.header.command == "probes") {
      item.probe = ParseProbe(j, where);
      TriangleSource source;
      ParseBackFaceSource(j, where, *item.probe, source);
      if (const int32_t at = item.probe->backFaceSource; at >= 0) {
        if (size_t(at) >= part.sources.size()) part.sources.resize(size_t(at) + 1);
        part.sources[size_t(at)] = source;
      }
    } else {
      item.file = Text(j, "file", where);
      item.text = Text(j, "text", where);
    }
    PROBEBAKE_CHECK(item.index < part.header.items,
                    where + ": item " + std::to_string(item.index) + " is past the batch's " + std::to_string(part.header.items) + " items");
    PROBEBAKE_CHECK(item.index % uint64_t(part.header.shards) == uint64_t(part.header.shard),
                    where + ": item " + std::to_string(item.index) + " does not belong to shard " + std::to_string(part.header.shard) + " of " +
                        std::to_string(part.header.shards));
    PROBEBAKE_CHECK(item.index >= next, where + ": item " + std::to_string(item.index) + " is out of order or repeated");
    next = item.index + uint64_t(part.header.shards);
    part.items.push_back(std::move(item));
  }
  if (in.bad()) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  PROBEBAKE_CHECK(haveHeader, "'" + path + "' is empty, not a part file written by --shard");
  return part;
}

}  // namespace probebake

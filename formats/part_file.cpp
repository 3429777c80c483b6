#include "formats/part_file.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>

#include <sys/stat.h>

#include "core/error.h"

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

}  // namespace

std::string PartHeaderLine(const PartHeader& h) {
  nlohmann::ordered_json j;
  j["probebake_part"] = kPartFormatVersion;
  j["command"] = h.command;
  j["batch"] = Hex64(h.batch);
  j["shard"] = h.shard;
  j["shards"] = h.shards;
  j["items"] = h.items;
  return j.dump() + "\n";
}

std::string PartItemLine(const PartItem& item) {
  nlohmann::ordered_json j;
  j["index"] = item.index;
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
      next = uint64_t(h.shard);
      haveHeader = true;
      continue;
    }
    PartItem item;
    item.index = Count(j, "index", std::numeric_limits<uint64_t>::max(), where);
    item.file = Text(j, "file", where);
    item.text = Text(j, "text", where);
    PROBEBAKE_CHECK(item.index < part.header.items, where + ": item " + std::to_string(item.index) + " is past the batch's " +
                                                        std::to_string(part.header.items) + " items");
    PROBEBAKE_CHECK(item.index % uint64_t(part.header.shards) == uint64_t(part.header.shard),
                    where + ": item " + std::to_string(item.index) + " does not belong to shard " + std::to_string(part.header.shard) +
                        " of " + std::to_string(part.header.shards));
    PROBEBAKE_CHECK(item.index >= next, where + ": item " + std::to_string(item.index) + " is out of order or repeated");
    next = item.index + uint64_t(part.header.shards);
    part.items.push_back(std::move(item));
  }
  if (in.bad()) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  PROBEBAKE_CHECK(haveHeader, "'" + path + "' is empty, not a part file written by --shard");
  return part;
}

}  // namespace probebake

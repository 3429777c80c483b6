#include "probebake/formats/gltf_files.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace probebake {
namespace {

// RFC 3986 percent-decoding ("my%20buffer.bin"); a malformed escape is kept as it is.
std::string PercentDecoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) && std::isxdigit(uint8_t(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// The JSON of a .gltf, or the first chunk of a .glb (12-byte header, then length, type "JSON").
std::string JsonText(const std::string& bytes) {
  if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
    uint32_t length;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (bytes.compare(16, 4, "JSON") != 0 || length > bytes.size() - 20) return "";
    return bytes.substr(20, length);
  }
  return bytes;
}

}  // namespace

std::vector<std::string> GltfAssetFiles(const std::string& path) {
  std::vector<std::string> files{path};
  std::ifstream in(path, std::ios::binary);
  if (!in) return files;
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const nlohmann::json j = nlohmann::json::parse(JsonText(bytes), nullptr, false);
  if (!j.is_object()) return files;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (const char* list : {"buffers", "images"}) {
    if (!j.contains(list) || !j[list].is_array()) continue;
    for (const auto& item : j[list]) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      const std::filesystem::path p = PercentDecoded(uri);
      files.push_back(p.is_absolute() ? p.string() : (folder / p).string());
    }
  }
  return files;
}

}  // namespace probebake

#include "gltf_writer.h"

#include "probebake/core/error.h"

#include <cstring>
#include <fstream>
#include <glm/gtc/quaternion.hpp>

namespace probebake::testing {
namespace {

std::string Base64(const std::vector<uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n =
        (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) | (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

template <typename T>
void Append(std::vector<uint8_t>& b, const T& v) {
  const size_t at = b.size();
  b.resize(at + sizeof(T));
  std::memcpy(&b[at], &v, sizeof(T));
}

}  // namespace

std::string GltfText(const Scene& scene) {
  PROBEBAKE_CHECK(scene.instances.empty(), "the test writer writes world-space triangles only");
  using Json = nlohmann::json;
  Json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "probebake tests"}};
  std::vector<uint8_t> buffer;
  Json accessors = Json::array(), views = Json::array(), meshes = Json::array(), nodes = Json::array();
  auto addView = [&](size_t offset, size_t length, int target) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}});
    return int(views.size()) - 1;
  };
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    std::vector<Vec3> pos;
    std::vector<Vec2> uv;
    std::vector<uint32_t> idx;
    for (size_t t = 0; t < scene.TriangleCount(); ++t) {
      if (scene.triangleMaterial[t] != int(m)) continue;
      for (int k = 0; k < 3; ++k) {
        idx.push_back(uint32_t(pos.size()));
        pos.push_back(scene.positions[scene.indices[3 * t + k]]);
        uv.push_back(scene.uvs[scene.indices[3 * t + k]]);
      }
    }
    if (idx.empty()) continue;
    Vec3 lo(1e300), hi(-1e300);
    const size_t posAt = buffer.size();
    for (const Vec3& p : pos) {
      for (int c = 0; c < 3; ++c) Append(buffer, float(p[c]));
      lo = glm::min(lo, Vec3(glm::vec3(p)));
      hi = glm::max(hi, Vec3(glm::vec3(p)));
    }
    const size_t uvAt = buffer.size();
    for (const Vec2& t : uv)
      for (int c = 0; c < 2; ++c) Append(buffer, float(t[c]));
    const size_t idxAt = buffer.size();
    for (uint32_t i : idx) Append(buffer, i);
    const int pv = addView(posAt, uvAt - posAt, 34962), tv = addView(uvAt, idxAt - uvAt, 34962), iv = addView(idxAt, buffer.size() - idxAt, 34963);
    accessors.push_back({{"bufferView", pv},
                         {"componentType", 5126},
                         {"count", pos.size()},
                         {"type", "VEC3"},
                         {"min", {float(lo.x), float(lo.y), float(lo.z)}},
                         {"max", {float(hi.x), float(hi.y), float(hi.z)}}});
    accessors.push_back({{"bufferView", tv}, {"componentType", 5126}, {"count", uv.size()}, {"type", "VEC2"}});
    accessors.push_back({{"bufferView", iv}, {"componentType", 5125}, {"count", idx.size()}, {"type", "SCALAR"}});
    const int a = int(accessors.size()) - 3;
    meshes.push_back({{"name", scene.materials[m].name},
                      {"primitives", {{{"attributes", {{"POSITION", a}, {"TEXCOORD_0", a + 1}}}, {"indices", a + 2}, {"material", m}}}}});
    nodes.push_back({{"name", scene.materials[m].name}, {"mesh", meshes.size() - 1}});
  }
  Json materials = Json::array();
  bool emissiveStrength = false;
  for (const Material& m : scene.materials) {
    Json jm;
    jm["name"] = m.name;
    jm["pbrMetallicRoughness"] = {
        {"baseColorFactor", {m.baseColor.x, m.baseColor.y, m.baseColor.z, m.baseAlpha}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}};
    const double peak = std::max({m.emissive.x, m.emissive.y, m.emissive.z});
    if (peak > 0) {
      // emissiveFactor is at most 1: the rest goes to KHR_materials_emissive_strength.
      const double strength = std::max(1.0, peak);
      jm["emissiveFactor"] = {m.emissive.x / strength, m.emissive.y / strength, m.emissive.z / strength};
      if (strength > 1.0) {
        jm["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", strength}};
        emissiveStrength = true;
      }
    }
    if (m.alphaMode == AlphaMode::Mask) jm["alphaMode"] = "MASK", jm["alphaCutoff"] = m.alphaCutoff;
    if (m.alphaMode == AlphaMode::Blend) jm["alphaMode"] = "BLEND";
    if (m.doubleSided) jm["doubleSided"] = true;
    materials.push_back(jm);
  }
  Json lights = Json::array();
  for (size_t k = 0; k < scene.lights.size(); ++k) {
    const Light& l = scene.lights[k];
    Json jl = {{"name", l.name}, {"color", {l.color.x, l.color.y, l.color.z}}, {"intensity", l.intensity}};
    jl["type"] = l.type == LightType::Directional ? "directional" : l.type == LightType::Point ? "point" : "spot";
    if (l.range > 0) jl["range"] = l.range;
    if (l.type == LightType::Spot) jl["spot"] = {{"innerConeAngle", l.innerConeAngle}, {"outerConeAngle", l.outerConeAngle}};
    lights.push_back(jl);
    // The node's rotation takes −Z to the light's direction and +X to its right.
    const Vec3 z = -glm::normalize(l.direction), x = glm::normalize(l.right - glm::dot(l.right, z) * z), y = glm::cross(z, x);
    const glm::dquat q = glm::quat_cast(glm::dmat3(x, y, z));
    nodes.push_back({{"name", l.name},
                     {"translation", {l.position.x, l.position.y, l.position.z}},
                     {"rotation", {q.x, q.y, q.z, q.w}},
                     {"extensions", {{"KHR_lights_punctual", {{"light", k}}}}}});
  }
  Json sceneNodes = Json::array();
  for (size_t k = 0; k < nodes.size(); ++k) sceneNodes.push_back(k);
  j["scene"] = 0;
  j["scenes"] = {{{"nodes", sceneNodes}}};
  j["nodes"] = nodes;
  j["meshes"] = meshes;
  j["materials"] = materials;
  j["accessors"] = accessors;
  j["bufferViews"] = views;
  j["buffers"] = {{{"byteLength", buffer.size()}, {"uri", "data:application/octet-stream;base64," + Base64(buffer)}}};
  Json used = Json::array();
  if (!scene.lights.empty()) {
    j["extensions"]["KHR_lights_punctual"] = {{"lights", lights}};
    used.push_back("KHR_lights_punctual");
  }
  if (emissiveStrength) used.push_back("KHR_materials_emissive_strength");
  if (!used.empty()) j["extensionsUsed"] = used;
  return j.dump(1) + "\n";
}

void WriteGltf(const std::string& path, const Scene& scene) { std::ofstream(path) << GltfText(scene); }

int GltfBuffer::Add(const void* bytes, size_t size, int componentType, int components, size_t count, bool normalized) {
  bytes_.resize((bytes_.size() + 3) / 4 * 4, 0);  // glTF aligns accessors to their component size
  const size_t at = bytes_.size();
  bytes_.resize(at + size);
  std::memcpy(&bytes_[at], bytes, size);
  views_.push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", size}});
  static const char* kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
  nlohmann::json a = {{"bufferView", views_.size() - 1}, {"componentType", componentType}, {"count", count}, {"type", kTypes[components]}};
  if (normalized) a["normalized"] = true;
  accessors_.push_back(a);
  return int(accessors_.size()) - 1;
}

void GltfBuffer::Into(nlohmann::json& j) const {
  j["buffers"] = {{{"byteLength", bytes_.size()}, {"uri", "data:application/octet-stream;base64," + Base64(bytes_)}}};
  j["bufferViews"] = views_;
  j["accessors"] = accessors_;
}

std::string Png(int width, int height, const std::vector<uint8_t>& rgb) {
  auto crc = [](const std::string& bytes) {
    uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return ~c;
  };
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  auto chunk = [&](const std::string& type, const std::string& data) { return be32(uint32_t(data.size())) + type + data + be32(crc(type + data)); };
  std::string raw;  // filter byte 0 (none) before each row
  for (int y = 0; y < height; ++y) raw += '\0' + std::string(rgb.begin() + 3 * width * y, rgb.begin() + 3 * width * (y + 1));
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  const uint16_t n = uint16_t(raw.size());  // one stored block: the tests' images are tiny
  const std::string zlib = std::string{0x78, 0x01, 0x01, char(n), char(n >> 8), char(~n), char(uint16_t(~n) >> 8)} + raw + be32(b << 16 | a);
  const std::string ihdr = be32(width) + be32(height) + std::string{8, 2, 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", zlib) + chunk("IEND", "");
}

}  // namespace probebake::testing

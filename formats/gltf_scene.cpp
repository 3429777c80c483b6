#include "formats/gltf_scene.h"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <cstring>
#include <filesystem>
#include <functional>
#include <map>

#include "core/error.h"

namespace probebake {
namespace {

Mat4 LocalTransform(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    Mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[size_t(c) * 4 + r];  // glTF is column-major
    return m;
  }
  Mat4 t(1.0), r(1.0), s(1.0);
  if (n.translation.size() == 3) t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
  if (n.rotation.size() == 4) r = glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) s = glm::scale(Mat4(1.0), Vec3(n.scale[0], n.scale[1], n.scale[2]));
  return t * r * s;
}

class Loader {
 public:
  Loader(const std::string& path, const tinygltf::Model& model, LoadedScene& out) : path_(path), model_(model), out_(out) {}

  void Run() {
    for (const tinygltf::Material& m : model_.materials) out_.scene.materials.push_back(ReadMaterial(m));
    defaultMaterial_ = int(out_.scene.materials.size());
    Material fallback;
    fallback.name = "(default)";
    out_.scene.materials.push_back(fallback);
    int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (model_.scenes.empty()) {
      // No scene: every root node.
      std::vector<bool> child(model_.nodes.size(), false);
      for (const auto& n : model_.nodes)
        for (int c : n.children)
          if (c >= 0 && size_t(c) < child.size()) child[c] = true;
      for (size_t k = 0; k < model_.nodes.size(); ++k)
        if (!child[k]) roots_.push_back(int(k));
    } else {
      if (size_t(sceneIndex) >= model_.scenes.size()) Fail("the default scene " + std::to_string(sceneIndex) + " does not exist");
      for (int n : model_.scenes[sceneIndex].nodes) roots_.push_back(n);
    }
    // Two walks: the first counts how often each mesh is placed, so that the second stores a
    // reused mesh once and instances it.
    meshUses_.assign(model_.meshes.size(), 0);
    for (int n : roots_) Visit(n, Mat4(1.0), 0, true);
    for (int n : roots_) Visit(n, Mat4(1.0), 0, false);
    if (out_.scene.PlacedTriangleCount() == 0) Fail("the scene has no triangles");
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const { throw Error("cannot read '" + path_ + "': " + why); }
  void Warn(const std::string& what) { out_.warnings.push_back("'" + path_ + "': " + what); }

  void Visit(int index, const Mat4& parent, int depth, bool counting) {
    if (index < 0 || size_t(index) >= model_.nodes.size()) Fail("node " + std::to_string(index) + " does not exist");
    if (depth > 256) Fail("the node hierarchy is deeper than 256 (a cycle?)");
    const tinygltf::Node& node = model_.nodes[index];
    const Mat4 world = parent * LocalTransform(node);
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model_.meshes.size()) Fail("node " + std::to_string(index) + " uses mesh " + std::to_string(node.mesh) + ", which does not exist");
      if (counting) ++meshUses_[node.mesh];
      else PlaceMesh(node.mesh, world);
    }
    const auto ext = node.extensions.find("KHR_lights_punctual");
    if (!counting && ext != node.extensions.end() && ext->second.Has("light")) AddLight(ext->second.Get("light").GetNumberAsInt(), world);
    for (int c : node.children) Visit(c, world, depth + 1, counting);
  }

  // A mesh placed once goes into world space; a reused one is stored once in its own space
  // (on its first placement) and each placement is an instance of it.
  void PlaceMesh(int mesh, const Mat4& world) {
    if (meshUses_[mesh] < 2) {
      AddMesh(model_.meshes[mesh], world);
      return;
    }
    auto stored = storedMesh_.find(mesh);
    if (stored == storedMesh_.end()) {
      const uint32_t first = uint32_t(out_.scene.TriangleCount());
      AddMesh(model_.meshes[mesh], Mat4(1.0));
      stored = storedMesh_.emplace(mesh, std::make_pair(first, uint32_t(out_.scene.TriangleCount()) - first)).first;
    }
    if (stored->second.second == 0) return;  // nothing but skipped primitives
    MeshInstance instance;
    instance.firstTriangle = stored->second.first;
    instance.triangleCount = stored->second.second;
    instance.toWorld = world;
    out_.scene.instances.push_back(instance);
  }

  // The bytes of accessor `a` element by element, bounds-checked against its buffer.
  struct View {
    const unsigned char* data;
    size_t stride, count;
    int componentType, components;
    bool normalized;
  };
  View Access(int accessorIndex, const char* what) const {
    if (accessorIndex < 0 || size_t(accessorIndex) >= model_.accessors.size())
      Fail(std::string(what) + " accessor " + std::to_string(accessorIndex) + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[accessorIndex];
    if (a.bufferView < 0 || size_t(a.bufferView) >= model_.bufferViews.size())
      Fail(std::string(what) + " accessor " + std::to_string(accessorIndex) + " has no buffer view (sparse accessors are not supported)");
    const tinygltf::BufferView& bv = model_.bufferViews[a.bufferView];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size()) Fail("buffer view " + std::to_string(a.bufferView) + " names a missing buffer");
    const tinygltf::Buffer& b = model_.buffers[bv.buffer];
    const int components = tinygltf::GetNumComponentsInType(a.type);
    const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
    if (components <= 0 || size <= 0) Fail(std::string(what) + " accessor " + std::to_string(accessorIndex) + " has an unknown type");
    const size_t elem = size_t(components) * size, stride = bv.byteStride ? bv.byteStride : elem;
    const size_t start = bv.byteOffset + a.byteOffset;
    const size_t need = a.count == 0 ? 0 : start + stride * (a.count - 1) + elem;
    if (a.byteOffset + (a.count ? stride * (a.count - 1) + elem : 0) > bv.byteLength || need > b.data.size())
      Fail(std::string(what) + " accessor " + std::to_string(accessorIndex) + " reaches past the end of buffer " + std::to_string(bv.buffer) +
           " (" + std::to_string(b.data.size()) + " bytes): the buffer is missing or truncated");
    return {b.data.data() + start, stride, a.count, a.componentType, components, a.normalized};
  }
  static double Component(const View& v, size_t k, int c) {
    const unsigned char* p = v.data + k * v.stride;
    switch (v.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p + 4 * c, 4); return f; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { const double x = p[c]; return v.normalized ? x / 255.0 : x; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t s; std::memcpy(&s, p + 2 * c, 2); return v.normalized ? s / 65535.0 : s; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p + 4 * c, 4); return u; }
      default: return 0.0;
    }
  }

  void AddMesh(const tinygltf::Mesh& mesh, const Mat4& world) {
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    for (const tinygltf::Primitive& prim : mesh.primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
        Warn("mesh '" + mesh.name + "': a primitive of mode " + std::to_string(prim.mode) + " (not triangles) is skipped");
        continue;
      }
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) {
        Warn("mesh '" + mesh.name + "': a primitive without POSITION is skipped");
        continue;
      }
      const View p = Access(pos->second, "POSITION");
      if (p.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || p.components != 3) Fail("mesh '" + mesh.name + "': POSITION is not float VEC3");
      std::vector<Vec3> positions(p.count);
      for (size_t k = 0; k < p.count; ++k)
        positions[k] = Vec3(world * glm::dvec4(Component(p, k, 0), Component(p, k, 1), Component(p, k, 2), 1.0));
      std::vector<Vec2> uvs;
      const auto tc = prim.attributes.find("TEXCOORD_0");
      if (tc != prim.attributes.end()) {
        const View t = Access(tc->second, "TEXCOORD_0");
        if (t.count != p.count || t.components != 2) Fail("mesh '" + mesh.name + "': TEXCOORD_0 does not match POSITION");
        uvs.resize(t.count);
        for (size_t k = 0; k < t.count; ++k) uvs[k] = {Component(t, k, 0), Component(t, k, 1)};
      }
      std::vector<uint32_t> indices;
      if (prim.indices >= 0) {
        const View ix = Access(prim.indices, "index");
        indices.resize(ix.count);
        for (size_t k = 0; k < ix.count; ++k) {
          const double v = Component(ix, k, 0);
          if (v >= double(p.count)) Fail("mesh '" + mesh.name + "': index " + std::to_string(size_t(v)) + " is past the " + std::to_string(p.count) + " vertices");
          indices[k] = uint32_t(v);
        }
      } else {
        for (size_t k = 0; k < p.count; ++k) indices.push_back(uint32_t(k));
      }
      indices.resize(indices.size() / 3 * 3);
      if (mirrored)  // a mirroring transform turns the winding: keep glTF's counter-clockwise front
        for (size_t k = 0; k < indices.size(); k += 3) std::swap(indices[k + 1], indices[k + 2]);
      const int material = prim.material >= 0 && size_t(prim.material) < model_.materials.size() ? prim.material : defaultMaterial_;
      out_.scene.AddMesh(positions, uvs, indices, material);
    }
  }

  int TextureImage(int textureIndex, bool srgb) {
    if (textureIndex < 0 || size_t(textureIndex) >= model_.textures.size()) Fail("texture " + std::to_string(textureIndex) + " does not exist");
    const int source = model_.textures[textureIndex].source;
    if (source < 0 || size_t(source) >= model_.images.size()) Fail("texture " + std::to_string(textureIndex) + " has no image");
    const auto key = std::make_pair(source, srgb);
    if (const auto it = textureCache_.find(key); it != textureCache_.end()) return it->second;
    const tinygltf::Image& im = model_.images[source];
    if (im.image.empty() || im.width <= 0 || im.height <= 0) {
      const bool external = !im.uri.empty() && im.uri.rfind("data:", 0) != 0;
      if (external && !std::filesystem::exists(std::filesystem::path(path_).parent_path() / im.uri))
        Fail("image " + std::to_string(source) + " ('" + im.uri + "') does not exist");
      Fail("image " + std::to_string(source) + (im.uri.empty() ? "" : " ('" + im.uri + "')") + " could not be decoded");
    }
    if (im.bits != 8 && im.bits != 16) Fail("image " + std::to_string(source) + " has " + std::to_string(im.bits) + "-bit channels");
    MaterialTexture t;
    t.width = im.width;
    t.height = im.height;
    t.rgba.resize(size_t(im.width) * im.height * 4);
    const int comps = im.component, bytes = im.bits / 8;
    const double maxValue = im.bits == 8 ? 255.0 : 65535.0;
    for (size_t k = 0; k < size_t(im.width) * im.height; ++k)
      for (int c = 0; c < 4; ++c) {
        double v = 1.0;
        const int from = comps >= 3 ? c : (c < 3 ? 0 : 1);  // grey (+alpha) images
        if (from < comps) {
          const unsigned char* q = &im.image[(k * comps + from) * bytes];
          v = (bytes == 1 ? q[0] : q[0] | (q[1] << 8)) / maxValue;
        }
        t.rgba[k * 4 + c] = c < 3 && srgb ? SrgbToLinear(float(v)) : float(v);
      }
    out_.scene.textures.push_back(std::move(t));
    return textureCache_[key] = int(out_.scene.textures.size()) - 1;
  }

  Material ReadMaterial(const tinygltf::Material& m) {
    Material out;
    out.name = m.name;
    const auto& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      out.baseColor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
      out.baseAlpha = pbr.baseColorFactor[3];
    }
    if (pbr.baseColorTexture.index >= 0) out.baseColorTexture = TextureImage(pbr.baseColorTexture.index, true);
    if (m.emissiveFactor.size() == 3) out.emissive = {m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]};
    const auto strength = m.extensions.find("KHR_materials_emissive_strength");
    if (strength != m.extensions.end() && strength->second.Has("emissiveStrength"))
      out.emissive *= strength->second.Get("emissiveStrength").GetNumberAsDouble();
    if (m.emissiveTexture.index >= 0) out.emissiveTexture = TextureImage(m.emissiveTexture.index, true);
    if (m.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
    else if (m.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
    out.alphaCutoff = m.alphaCutoff;
    out.doubleSided = m.doubleSided;
    return out;
  }

  void AddLight(int index, const Mat4& world) {
    if (index < 0 || size_t(index) >= model_.lights.size()) Fail("KHR_lights_punctual light " + std::to_string(index) + " does not exist");
    const tinygltf::Light& l = model_.lights[index];
    Light out;
    out.name = l.name.empty() ? "light" + std::to_string(index) : l.name;
    if (l.type == "directional") out.type = LightType::Directional;
    else if (l.type == "point") out.type = LightType::Point;
    else if (l.type == "spot") out.type = LightType::Spot;
    else Fail("light '" + out.name + "' has the unknown type '" + l.type + "'");
    if (l.color.size() == 3) out.color = {l.color[0], l.color[1], l.color[2]};
    out.intensity = l.intensity;
    out.range = l.range;
    out.innerConeAngle = l.spot.innerConeAngle;
    out.outerConeAngle = l.spot.outerConeAngle;
    out.position = Vec3(world * glm::dvec4(0, 0, 0, 1));
    out.direction = glm::normalize(Vec3(world * glm::dvec4(0, 0, -1, 0)));
    out.right = glm::normalize(Vec3(world * glm::dvec4(1, 0, 0, 0)));
    out.up = glm::normalize(Vec3(world * glm::dvec4(0, 1, 0, 0)));
    out_.scene.lights.push_back(out);
  }

  const std::string& path_;
  const tinygltf::Model& model_;
  LoadedScene& out_;
  int defaultMaterial_ = 0;
  std::map<std::pair<int, bool>, int> textureCache_;
  std::vector<int> roots_;
  std::vector<int> meshUses_;                                   // placements per mesh
  std::map<int, std::pair<uint32_t, uint32_t>> storedMesh_;     // reused mesh → its first triangle and count
};

}  // namespace

LoadedScene LoadGltfScene(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("cannot read '" + path + "': no such file");
  const std::string ext = std::filesystem::path(path).extension().string();
  tinygltf::TinyGLTF gltf;
  tinygltf::Model model;
  std::string err, warn;
  bool ok;
  if (ext == ".glb") ok = gltf.LoadBinaryFromFile(&model, &err, &warn, path);
  else if (ext == ".gltf") ok = gltf.LoadASCIIFromFile(&model, &err, &warn, path);
  else throw Error("cannot read '" + path + "': unknown extension (known: .gltf .glb)");
  auto oneLine = [](std::string s) {
    for (char& c : s)
      if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
  };
  if (!ok) throw Error("cannot read '" + path + "': " + (err.empty() ? std::string("not a glTF file") : oneLine(err)));
  LoadedScene out;
  if (!warn.empty()) out.warnings.push_back("'" + path + "': " + oneLine(warn));
  Loader(path, model, out).Run();
  return out;
}

}  // namespace probebake

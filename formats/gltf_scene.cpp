#include "probebake/formats/gltf_scene.h"

#include <stb_image.h>
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "probebake/core/error.h"
#include "probebake/formats/gltf_compression.h"
#include "probebake/formats/input_limits.h"

namespace probebake {
namespace fs = std::filesystem;
namespace {

// The largest |coordinate| a vertex or a light may have in world space. Embree asserts on
// non-finite vertices (aborting the process), and works in float: at 1e18 m a squared distance
// (1e36) still fits a float (3.4e38), and no real scene comes near it.
constexpr double kMaxCoordinate = 1e18;
constexpr const char* kMaxCoordinateText = "1e18";

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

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
  Loader(const std::string& path, const std::string& sceneChoice, const SceneEdits& edits, const tinygltf::Model& model, LoadedScene& out)
      : path_(path), sceneChoice_(sceneChoice), edits_(edits), model_(model), out_(out) {}

  void Run() {
    for (const tinygltf::Material& m : model_.materials) out_.scene.materials.push_back(ReadMaterial(m));
    defaultMaterial_ = int(out_.scene.materials.size());
    Material fallback;
    fallback.name = "(default)";
    out_.scene.materials.push_back(fallback);
    if (edits_.doubleSided)
      for (Material& m : out_.scene.materials) m.doubleSided = true;
    CheckLights();
    // glTF's nodes form disjoint strict trees: each node has at most one parent, and a scene
    // lists roots only, each once. Checked here, this also rules out cycles, and a node listed
    // twice (which the walk below would follow 2^depth times).
    std::vector<int>& parent = parent_;
    parent.assign(model_.nodes.size(), -1);
    for (size_t p = 0; p < model_.nodes.size(); ++p)
      for (int c : model_.nodes[p].children) {
        if (c < 0 || size_t(c) >= model_.nodes.size())
          Fail("node " + std::to_string(p) + " has child " + std::to_string(c) + ", which does not exist");
        if (parent[c] == int(p)) Fail("node " + std::to_string(p) + " lists child " + std::to_string(c) + " twice");
        if (parent[c] >= 0)
          Fail("node " + std::to_string(c) + " is a child of both node " + std::to_string(parent[c]) + " and node " + std::to_string(p) +
               " (glTF allows one parent)");
        parent[c] = int(p);
      }
    const int sceneIndex = ChosenScene();
    if (model_.scenes.empty()) {
      // No scene: every root node.
      for (size_t k = 0; k < model_.nodes.size(); ++k)
        if (parent[k] < 0) roots_.push_back(int(k));
    } else {
      std::vector<bool> listed(model_.nodes.size(), false);
      for (int n : model_.scenes[sceneIndex].nodes) {
        const std::string lists = "scene " + std::to_string(sceneIndex) + " lists node " + std::to_string(n);
        if (n < 0 || size_t(n) >= model_.nodes.size()) Fail(lists + ", which does not exist");
        if (parent[n] >= 0) Fail(lists + ", a child of node " + std::to_string(parent[n]) + " (a scene lists root nodes)");
        if (listed[n]) Fail(lists + " twice");
        listed[n] = true;
        roots_.push_back(n);
      }
    }
    // Two walks: the first counts how often each mesh is placed, so that the second stores a
    // reused mesh once and instances it.
    meshUses_.assign(model_.meshes.size(), 0);
    for (int n : roots_) Visit(n, Mat4(1.0), 0, true);
    for (int n : roots_) Visit(n, Mat4(1.0), 0, false);
    for (const std::string& name : edits_.exclude)
      if (!excludedUsed_.count(name)) Warn("exclude: no node or mesh of the scene is named '" + name + "'");
    if (out_.scene.PlacedTriangleCount() == 0) Fail("the scene has no triangles");
    for (int uses : meshUses_) out_.meshes += uses > 0;
  }

 private:
  // The scene `sceneChoice_` names (its index or its name), else the file's default scene, else 0.
  int ChosenScene() const {
    if (sceneChoice_.empty()) {
      const int index = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (!model_.scenes.empty() && size_t(index) >= model_.scenes.size()) Fail("the default scene " + std::to_string(index) + " does not exist");
      return index;
    }
    std::string known;
    for (size_t k = 0; k < model_.scenes.size(); ++k) {
      const std::string& name = model_.scenes[k].name;
      if (name == sceneChoice_ || std::to_string(k) == sceneChoice_) return int(k);
      known += (k ? ", " : "") + std::to_string(k) + (name.empty() ? "" : " '" + name + "'");
    }
    throw UsageError("cannot read '" + path_ + "': no scene '" + sceneChoice_ + "' (" +
                     (known.empty() ? std::string("the file has no scenes") : "its scenes: " + known) + ")");
  }

  [[noreturn]] void Fail(const std::string& why) const { throw Error("cannot read '" + path_ + "': " + why); }
  void Warn(const std::string& what) { out_.warnings.push_back(Error::OneLine("'" + path_ + "': " + what)); }

  void Visit(int index, const Mat4& parent, int depth, bool counting) {
    if (index < 0 || size_t(index) >= model_.nodes.size()) Fail("node " + std::to_string(index) + " does not exist");
    if (depth > 256) Fail("the node hierarchy is deeper than 256 levels");
    const tinygltf::Node& node = model_.nodes[index];
    if (Excluded(node.name)) return;  // with its children
    const Mat4 world = parent * LocalTransform(node);
    if (node.mesh >= 0 && size_t(node.mesh) < model_.meshes.size() && Excluded(model_.meshes[node.mesh].name)) {
      // The mesh is left out; the node's lights and children stay.
    } else if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model_.meshes.size())
        Fail("node " + std::to_string(index) + " uses mesh " + std::to_string(node.mesh) + ", which does not exist");
      const std::vector<Mat4> placements = Placements(node, index, world);
      if (counting) meshUses_[node.mesh] += int(std::min<size_t>(placements.size(), 2));
      else
        for (const Mat4& placement : placements) PlaceMesh(node.mesh, placement, index);
    }
    const auto ext = node.extensions.find("KHR_lights_punctual");
    if (!counting && ext != node.extensions.end() && ext->second.Has("light")) AddLight(ext->second.Get("light").GetNumberAsInt(), world);
    for (int c : node.children) Visit(c, world, depth + 1, counting);
  }

  // Whether --exclude / `exclude` names this node or mesh (an unnamed one is never excluded).
  bool Excluded(const std::string& name) {
    if (name.empty()) return false;
    for (const std::string& e : edits_.exclude)
      if (e == name) {
        excludedUsed_.insert(name);
        return true;
      }
    return false;
  }

  // Where a node places its mesh: its world transform, or with EXT_mesh_gpu_instancing once per
  // instance, the node's transform applied after the instance's TRANSLATION · ROTATION · SCALE.
  std::vector<Mat4> Placements(const tinygltf::Node& node, int index, const Mat4& world) const {
    const auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
    if (ext == node.extensions.end()) return {world};
    const std::string where = "node " + std::to_string(index) + ", EXT_mesh_gpu_instancing";
    if (!ext->second.Has("attributes") || !ext->second.Get("attributes").IsObject()) Fail(where + " has no attributes");
    const tinygltf::Value& attributes = ext->second.Get("attributes");
    size_t count = 0;
    bool first = true;
    auto attribute = [&](const char* name, int components) -> std::vector<glm::dvec4> {
      if (!attributes.Has(name)) return {};
      const tinygltf::Value& a = attributes.Get(name);
      if (!a.IsInt() && !a.IsNumber()) Fail(where + ": " + name + " is not an accessor index");
      const View v = Access(a.GetNumberAsInt(), name);
      if (v.components != components) Fail(where + ": " + name + " is not VEC" + std::to_string(components));
      const bool floating = v.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
      const bool normalizedSigned =
          v.normalized && (v.componentType == TINYGLTF_COMPONENT_TYPE_BYTE || v.componentType == TINYGLTF_COMPONENT_TYPE_SHORT);
      if (!floating && !(components == 4 && normalizedSigned))
        Fail(where + ": " + name + " is not float" + std::string(components == 4 ? " or normalized signed byte or short" : ""));
      if (first) count = v.count, first = false;
      if (v.count != count)
        Fail(where + ": " + name + " has " + std::to_string(v.count) + " elements, the other attributes " + std::to_string(count));
      if (count > MaxTriangles()) Fail(where + ": " + std::to_string(count) + " instances, more than the scene's triangle limit");
      std::vector<glm::dvec4> out(v.count);
      for (size_t k = 0; k < v.count; ++k)
        for (int c = 0; c < components; ++c) {
          out[k][c] = Component(v, k, c);
          if (!std::isfinite(out[k][c])) Fail(where + ": " + name + " of instance " + std::to_string(k) + " is not finite");
        }
      return out;
    };
    const std::vector<glm::dvec4> t = attribute("TRANSLATION", 3), r = attribute("ROTATION", 4), s = attribute("SCALE", 3);
    if (first) Fail(where + " has none of TRANSLATION, ROTATION and SCALE");
    std::vector<Mat4> out(count);
    for (size_t k = 0; k < count; ++k) {
      Mat4 m(1.0);
      if (!t.empty()) m = glm::translate(m, Vec3(t[k]));
      if (!r.empty()) {
        const glm::dquat q(r[k].w, r[k].x, r[k].y, r[k].z);
        if (!(glm::length(q) > 0.5)) Fail(where + ": ROTATION of instance " + std::to_string(k) + " is not a unit quaternion");
        m = m * glm::mat4_cast(glm::normalize(q));
      }
      if (!s.empty()) m = glm::scale(m, Vec3(s[k]));
      out[k] = world * m;
    }
    return out;
  }

  // A mesh placed once goes into world space; a reused one is stored once in its own space
  // (on its first placement) and each placement is an instance of it.
  void PlaceMesh(int mesh, const Mat4& world, int node) {
    // A skinned or morphed mesh takes its shape from the node that places it (its joints, its
    // weights): each placement is its own world-space copy.
    ++out_.placements;
    placing_ = SourceOf(mesh, node);
    const Deformation deformation = DeformationOf(node, mesh);
    if (meshUses_[mesh] < 2 || deformation.Present()) {
      AddMesh(mesh, world, deformation);
      return;
    }
    auto stored = storedMesh_.find(mesh);
    if (stored == storedMesh_.end()) {
      const uint32_t first = uint32_t(out_.scene.TriangleCount());
      const double extent = AddMesh(mesh, Mat4(1.0));
      stored = storedMesh_.emplace(mesh, StoredMesh{first, uint32_t(out_.scene.TriangleCount()) - first, extent}).first;
    }
    if (stored->second.triangleCount == 0) return;  // nothing but skipped primitives
    // The instance's world-space vertices are bounded by |M|_inf · extent + |t|_inf.
    double rowSum = 0.0, shift = 0.0;
    for (int r = 0; r < 3; ++r) {
      rowSum = std::max(rowSum, std::abs(world[0][r]) + std::abs(world[1][r]) + std::abs(world[2][r]));
      shift = std::max(shift, std::abs(world[3][r]));
    }
    if (!(rowSum * stored->second.extent + shift <= kMaxCoordinate))
      Fail("node " + std::to_string(node) + " places mesh " + MeshName(mesh) + " with a transform that takes its vertices beyond " +
           kMaxCoordinateText + " (or is not finite)");
    MeshInstance instance;
    instance.firstTriangle = stored->second.firstTriangle;
    instance.triangleCount = stored->second.triangleCount;
    instance.toWorld = world;
    instance.source = placing_;
    out_.scene.instances.push_back(instance);
  }

  // The scene's TriangleSource for `mesh` placed by `node`, added the first time.
  int32_t SourceOf(int mesh, int node) {
    const auto [at, added] = sourceIndex_.emplace(std::make_pair(mesh, node), int32_t(out_.scene.sources.size()));
    if (added) out_.scene.sources.push_back({model_.meshes[mesh].name, model_.nodes[node].name, mesh, node});
    return at->second;
  }

  // What shapes a placed mesh at its default pose: its morph target weights (the node's
  // `weights`, else the mesh's), and its skin's joint matrices (each joint's world transform
  // times its inverse bind matrix).
  struct Deformation {
    std::vector<double> weights;      // one per morph target; empty: none
    std::vector<Mat4> jointMatrices;  // empty: not skinned
    bool Present() const { return !weights.empty() || !jointMatrices.empty(); }
  };
  Deformation DeformationOf(int nodeIndex, int meshIndex) const {
    const tinygltf::Node& node = model_.nodes[nodeIndex];
    const tinygltf::Mesh& mesh = model_.meshes[meshIndex];
    Deformation d;
    size_t targets = 0;
    for (const tinygltf::Primitive& prim : mesh.primitives) targets = std::max(targets, prim.targets.size());
    const std::vector<double>& weights = !node.weights.empty() ? node.weights : mesh.weights;
    for (size_t k = 0; k < std::min(targets, weights.size()); ++k)
      if (weights[k] != 0.0) d.weights = weights;  // all zero: the base shape
    for (double w : d.weights)
      if (!std::isfinite(w)) Fail("node " + std::to_string(nodeIndex) + ": a morph target weight is not finite");
    if (node.skin >= 0) {
      if (size_t(node.skin) >= model_.skins.size())
        Fail("node " + std::to_string(nodeIndex) + " uses skin " + std::to_string(node.skin) + ", which does not exist");
      const tinygltf::Skin& skin = model_.skins[node.skin];
      const std::string where = "skin " + std::to_string(node.skin);
      std::vector<Mat4> inverseBind(skin.joints.size(), Mat4(1.0));
      if (skin.inverseBindMatrices >= 0) {
        const View v = Access(skin.inverseBindMatrices, "inverseBindMatrices");
        if (v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || v.components != 16 || v.count < skin.joints.size())
          Fail(where + ": inverseBindMatrices is not one float MAT4 per joint");
        for (size_t j = 0; j < skin.joints.size(); ++j)
          for (int c = 0; c < 16; ++c) inverseBind[j][c / 4][c % 4] = Component(v, j, c);  // column-major
      }
      for (size_t j = 0; j < skin.joints.size(); ++j) {
        const int joint = skin.joints[j];
        if (joint < 0 || size_t(joint) >= model_.nodes.size()) Fail(where + ": joint " + std::to_string(joint) + " does not exist");
        d.jointMatrices.push_back(WorldOf(joint) * inverseBind[j]);
      }
      if (d.jointMatrices.empty()) Fail(where + " has no joints");
    }
    return d;
  }
  // A node's world transform, whether or not the chosen scene places it (a skin's joints may sit
  // anywhere in the hierarchy).
  Mat4 WorldOf(int node) const {
    Mat4 m(1.0);
    for (int n = node, depth = 0; n >= 0; n = parent_[n], ++depth) {
      if (depth > 256) Fail("the node hierarchy above node " + std::to_string(node) + " is deeper than 256 levels (or a cycle)");
      m = LocalTransform(model_.nodes[n]) * m;
    }
    return m;
  }

  // The bytes of accessor `a` element by element, bounds-checked against its buffer.
  struct View {
    const unsigned char* data;
    size_t stride, count;
    int componentType, components;
    bool normalized;
  };
  View Access(int accessorIndex, const char* what) const {
    const std::string name = std::string(what) + " accessor " + std::to_string(accessorIndex);
    if (accessorIndex < 0 || size_t(accessorIndex) >= model_.accessors.size()) Fail(name + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[accessorIndex];
    return a.sparse.isSparse ? Sparse(a, name) : Viewed(a, name);
  }

  // A sparse accessor made dense: its buffer view's elements (or zeros without one), then its
  // `sparse.count` replacements at their indices.
  View Sparse(const tinygltf::Accessor& a, const std::string& name) const {
    const int components = tinygltf::GetNumComponentsInType(a.type), size = tinygltf::GetComponentSizeInBytes(a.componentType);
    if (components <= 0 || size <= 0) Fail(name + " has an unknown type");
    if (a.count > MaxTriangles() * 3) Fail(name + " has " + std::to_string(a.count) + " elements, more than the scene's vertex limit");
    if (a.sparse.count < 1 || size_t(a.sparse.count) > a.count)
      Fail(name + ": sparse count " + std::to_string(a.sparse.count) + " (must be 1 to its " + std::to_string(a.count) + " elements)");
    const size_t elem = size_t(components) * size;
    std::vector<unsigned char>& dense = dense_.emplace_back(a.count * elem, 0);
    if (a.bufferView >= 0) {
      const View base = Viewed(a, name);
      for (size_t k = 0; k < a.count; ++k) std::memcpy(&dense[k * elem], base.data + k * base.stride, elem);
    }
    tinygltf::Accessor indices, values = a;
    indices.bufferView = a.sparse.indices.bufferView;
    indices.byteOffset = size_t(std::max(0, a.sparse.indices.byteOffset));
    indices.componentType = a.sparse.indices.componentType;
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = size_t(a.sparse.count);
    values.sparse.isSparse = false;
    values.bufferView = a.sparse.values.bufferView;
    values.byteOffset = size_t(std::max(0, a.sparse.values.byteOffset));
    values.count = size_t(a.sparse.count);
    const View ix = Viewed(indices, name + ", sparse indices"), v = Viewed(values, name + ", sparse values");
    if (ix.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ix.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ix.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      Fail(name + ": sparse indices must be unsigned byte, short or int");
    for (size_t k = 0; k < ix.count; ++k) {
      const double at = Component(ix, k, 0);
      if (at >= double(a.count))
        Fail(name + ": sparse index " + std::to_string(size_t(at)) + " is past its " + std::to_string(a.count) + " elements");
      std::memcpy(&dense[size_t(at) * elem], v.data + k * v.stride, elem);
    }
    return {dense.data(), elem, a.count, a.componentType, components, a.normalized};
  }

  View Viewed(const tinygltf::Accessor& a, const std::string& name) const {
    if (a.bufferView < 0 || size_t(a.bufferView) >= model_.bufferViews.size()) Fail(name + " has no buffer view");
    const tinygltf::BufferView& bv = model_.bufferViews[a.bufferView];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size()) Fail("buffer view " + std::to_string(a.bufferView) + " names a missing buffer");
    const tinygltf::Buffer& b = model_.buffers[bv.buffer];
    const int components = tinygltf::GetNumComponentsInType(a.type);
    const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
    if (components <= 0 || size <= 0) Fail(name + " has an unknown type");
    // Every sum and product below is checked against what it is compared with before it is
    // formed, so a byteOffset near 2^64 cannot wrap around a bounds check.
    const uint64_t elem = uint64_t(components) * size, stride = bv.byteStride ? bv.byteStride : elem;
    if (bv.byteStride && (bv.byteStride < elem || bv.byteStride > 252))
      Fail("buffer view " + std::to_string(a.bufferView) + " has byteStride " + std::to_string(bv.byteStride) + " (must be " + std::to_string(elem) +
           " to 252 for " + name + ")");
    auto fits = [](uint64_t offset, uint64_t length, uint64_t total) { return offset <= total && length <= total - offset; };
    if (!fits(bv.byteOffset, bv.byteLength, b.data.size()))
      Fail("buffer view " + std::to_string(a.bufferView) + " reaches past the end of buffer " + std::to_string(bv.buffer) + " (" +
           std::to_string(b.data.size()) + " bytes): the buffer is missing or truncated");
    // count ≤ byteLength (an element has at least one byte), so (count − 1) · stride ≤ 2^48 · 252.
    if (a.count > bv.byteLength || (a.count && !fits(a.byteOffset, (uint64_t(a.count) - 1) * stride + elem, bv.byteLength)))
      Fail(name + " (" + std::to_string(a.count) + " elements from byte " + std::to_string(a.byteOffset) + ") reaches past the end of buffer view " +
           std::to_string(a.bufferView) + " (" + std::to_string(bv.byteLength) + " bytes)");
    return {b.data.data() + bv.byteOffset + (a.count ? a.byteOffset : 0), size_t(stride), a.count, a.componentType, components, a.normalized};
  }
  static double Component(const View& v, size_t k, int c) {
    const unsigned char* p = v.data + k * v.stride;
    switch (v.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p + 4 * c, 4);
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const double x = p[c];
        return v.normalized ? x / 255.0 : x;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t s;
        std::memcpy(&s, p + 2 * c, 2);
        return v.normalized ? s / 65535.0 : s;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t u;
        std::memcpy(&u, p + 4 * c, 4);
        return u;
      }
      // Signed (KHR_mesh_quantization): normalized as glTF defines it, max(c / 127, −1).
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double x = int8_t(p[c]);
        return v.normalized ? std::max(x / 127.0, -1.0) : x;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t s;
        std::memcpy(&s, p + 2 * c, 2);
        return v.normalized ? std::max(s / 32767.0, -1.0) : s;
      }
      default: return 0.0;
    }
  }

  std::string MeshName(int mesh) const {
    const std::string& name = model_.meshes[mesh].name;
    return name.empty() ? std::to_string(mesh) : "'" + name + "' (" + std::to_string(mesh) + ")";
  }

  // A UV set of a primitive (float, or byte or short, signed or not, normalized or not, as
  // KHR_mesh_quantization allows; a texture transform carries the dequantization), or none.
  std::vector<Vec2> ReadUvs(const tinygltf::Primitive& prim, const char* attribute, size_t vertices, const std::string& where) const {
    const auto it = prim.attributes.find(attribute);
    if (it == prim.attributes.end()) return {};
    const View t = Access(it->second, attribute);
    if (t.count != vertices || t.components != 2) Fail(where + ": " + attribute + " does not match POSITION");
    if (t.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      Fail(where + ": " + attribute + " is unsigned int (glTF allows float, byte or short)");
    std::vector<Vec2> uvs(t.count);
    for (size_t k = 0; k < t.count; ++k) uvs[k] = {Component(t, k, 0), Component(t, k, 1)};
    return uvs;
  }

  // COLOR_0, linear RGB or RGBA (alpha 1 when VEC3), which multiplies the base colour; or none.
  std::vector<glm::vec4> ReadColors(const tinygltf::Primitive& prim, size_t vertices, const std::string& where) const {
    const auto it = prim.attributes.find("COLOR_0");
    if (it == prim.attributes.end()) return {};
    const View c = Access(it->second, "COLOR_0");
    const bool normalizedInteger =
        c.normalized && (c.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || c.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    if ((c.components != 3 && c.components != 4) || (c.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalizedInteger))
      Fail(where + ": COLOR_0 accessor " + std::to_string(it->second) + " is not VEC3 or VEC4 of float or normalized unsigned byte or short");
    if (c.count != vertices) Fail(where + ": COLOR_0 does not match POSITION");
    std::vector<glm::vec4> colors(c.count);
    for (size_t k = 0; k < c.count; ++k) {
      for (int i = 0; i < c.components; ++i) {
        const double v = Component(c, k, i);
        if (!std::isfinite(v)) Fail(where + ": COLOR_0 of vertex " + std::to_string(k) + " is not finite");
        colors[k][i] = float(v);
      }
      if (c.components == 3) colors[k][3] = 1.0f;
    }
    return colors;
  }

  // A triangle strip's or fan's vertices (in primitive order) as a triangle list, as glTF's
  // spec defines them: strip triangle i is (i, i + 1 + i % 2, i + 2 − i % 2), fan triangle i is
  // (i + 1, i + 2, 0), both counter-clockwise when the first is.
  static std::vector<uint32_t> StripOrFanTriangles(const std::vector<uint32_t>& v, bool fan) {
    std::vector<uint32_t> out;
    for (size_t i = 0; i + 2 < v.size(); ++i)
      if (fan) out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
      else out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
    return out;
  }

  // The primitive's positions (in the mesh's space) at its default pose: plus each morph
  // target's POSITION displacement times its weight, then through the skin's joints (the
  // weighted sum of the joint matrices JOINTS_n / WEIGHTS_n name), into the world.
  void Deform(const tinygltf::Primitive& prim, const Deformation& d, std::vector<Vec3>& positions, const std::string& where) const {
    for (size_t t = 0; t < std::min(d.weights.size(), prim.targets.size()); ++t) {
      const auto it = prim.targets[t].find("POSITION");
      if (d.weights[t] == 0.0 || it == prim.targets[t].end()) continue;
      const View v = Access(it->second, "morph target POSITION");
      if (v.count != positions.size() || v.components != 3) Fail(where + ": morph target " + std::to_string(t) + " POSITION does not match POSITION");
      for (size_t k = 0; k < v.count; ++k) positions[k] += d.weights[t] * Vec3{Component(v, k, 0), Component(v, k, 1), Component(v, k, 2)};
    }
    if (d.jointMatrices.empty()) return;
    std::vector<glm::dmat4> skin(positions.size(), glm::dmat4(0.0));
    bool any = false;
    for (int set = 0;; ++set) {
      const auto joints = prim.attributes.find("JOINTS_" + std::to_string(set)), weights = prim.attributes.find("WEIGHTS_" + std::to_string(set));
      if (joints == prim.attributes.end() || weights == prim.attributes.end()) break;
      const View j = Access(joints->second, "JOINTS"), w = Access(weights->second, "WEIGHTS");
      if (j.count != positions.size() || w.count != positions.size() || j.components != 4 || w.components != 4)
        Fail(where + ": JOINTS_" + std::to_string(set) + " or WEIGHTS_" + std::to_string(set) + " is not VEC4 per vertex");
      if (j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && j.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        Fail(where + ": JOINTS_" + std::to_string(set) + " is not unsigned byte or short");
      for (size_t k = 0; k < positions.size(); ++k)
        for (int c = 0; c < 4; ++c) {
          const double weight = Component(w, k, c);
          if (weight == 0.0) continue;
          const size_t joint = size_t(Component(j, k, c));
          if (joint >= d.jointMatrices.size())
            Fail(where + ": vertex " + std::to_string(k) + " names joint " + std::to_string(joint) + " of a skin of " +
                 std::to_string(d.jointMatrices.size()));
          if (!std::isfinite(weight)) Fail(where + ": a skin weight of vertex " + std::to_string(k) + " is not finite");
          skin[k] += weight * d.jointMatrices[joint];
        }
      any = true;
    }
    if (!any) Fail(where + ": skinned, but without JOINTS_0 and WEIGHTS_0");
    for (size_t k = 0; k < positions.size(); ++k) positions[k] = Vec3(skin[k] * glm::dvec4(positions[k], 1.0));
  }

  // Each morph target's displacement of attribute `name` (a UV set or COLOR_0) times its weight,
  // added to `values` (from the attribute's default, UV (0, 0) or white, when the primitive has
  // none): `components` are the element sizes allowed; a VEC3 colour displaces RGB only.
  template <class T>
  void MorphAttribute(const tinygltf::Primitive& prim, const Deformation& d, const char* name, std::initializer_list<int> components, size_t vertices,
                      std::vector<T>& values, const T& fill, const std::string& where) const {
    for (size_t t = 0; t < std::min(d.weights.size(), prim.targets.size()); ++t) {
      const auto it = prim.targets[t].find(name);
      if (d.weights[t] == 0.0 || it == prim.targets[t].end()) continue;
      const std::string what = "morph target " + std::to_string(t) + " " + name;
      const View v = Access(it->second, what.c_str());
      if (v.count != vertices || std::find(components.begin(), components.end(), v.components) == components.end())
        Fail(where + ": " + what + " does not match POSITION (or is not " + (components.size() == 1 ? "VEC2" : "VEC3 or VEC4") + ")");
      if (values.empty()) values.assign(vertices, fill);
      for (size_t k = 0; k < v.count; ++k)
        for (int c = 0; c < v.components && c < int(fill.length()); ++c) {
          const double x = double(values[k][c]) + d.weights[t] * Component(v, k, c);
          if (!std::isfinite(x)) Fail(where + ": " + what + " takes vertex " + std::to_string(k) + " to a value that is not finite");
          values[k][c] = typename T::value_type(x);
        }
    }
  }

  // Adds the mesh's triangle primitives in `world`'s frame (a skinned one where its joints put
  // it); returns their largest |coordinate|.
  double AddMesh(int meshIndex, const Mat4& world, const Deformation& deformation = {}) {
    const tinygltf::Mesh& mesh = model_.meshes[meshIndex];
    const std::string where = "mesh " + MeshName(meshIndex);
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    double extent = 0.0;
    for (const tinygltf::Primitive& prim : mesh.primitives) {
      const bool strip = prim.mode == TINYGLTF_MODE_TRIANGLE_STRIP, fan = prim.mode == TINYGLTF_MODE_TRIANGLE_FAN;
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1 && !strip && !fan) {
        Warn(where + ": a primitive of mode " + std::to_string(prim.mode) + " (points or lines) is skipped");
        continue;
      }
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) {
        Warn(where + ": a primitive without POSITION is skipped");
        continue;
      }
      const View p = Access(pos->second, "POSITION");
      // Float, or (KHR_mesh_quantization) byte or short, signed or not, normalized or not: the
      // node's transform carries the dequantization, so the values are used as they read.
      if (p.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || p.components != 3)
        Fail(where + ": POSITION is not VEC3 of float, byte or short");
      // Embree asserts on non-finite or huge vertices (and aborts the process): refuse them here.
      std::vector<Vec3> positions(p.count);
      for (size_t k = 0; k < p.count; ++k) positions[k] = {Component(p, k, 0), Component(p, k, 1), Component(p, k, 2)};
      Deform(prim, deformation, positions, where);
      for (size_t k = 0; k < p.count; ++k) {
        if (deformation.jointMatrices.empty()) positions[k] = Vec3(world * glm::dvec4(positions[k], 1.0));
        const double m = std::max({std::abs(positions[k].x), std::abs(positions[k].y), std::abs(positions[k].z)});
        if (!(m <= kMaxCoordinate))
          Fail(where + ", POSITION accessor " + std::to_string(pos->second) + ": vertex " + std::to_string(k) + " is (" +
               std::to_string(Component(p, k, 0)) + ", " + std::to_string(Component(p, k, 1)) + ", " + std::to_string(Component(p, k, 2)) +
               "), which its node's transform (or skin, or morph targets) takes to a coordinate that is not finite or beyond " + kMaxCoordinateText);
        extent = std::max(extent, m);
      }
      std::vector<Vec2> uvs = ReadUvs(prim, "TEXCOORD_0", p.count, where), uvs1 = ReadUvs(prim, "TEXCOORD_1", p.count, where);
      std::vector<glm::vec4> colors = ReadColors(prim, p.count, where);
      MorphAttribute(prim, deformation, "TEXCOORD_0", {2}, p.count, uvs, Vec2{0, 0}, where);
      MorphAttribute(prim, deformation, "TEXCOORD_1", {2}, p.count, uvs1, Vec2{0, 0}, where);
      MorphAttribute(prim, deformation, "COLOR_0", {3, 4}, p.count, colors, glm::vec4(1.0f), where);
      // The vertices in the primitive's order: its indices, or the vertices themselves.
      std::vector<uint32_t> order;
      if (prim.indices >= 0) {
        const View ix = Access(prim.indices, "index");
        const std::string name = where + ", index accessor " + std::to_string(prim.indices);
        if (ix.components != 1 ||
            (ix.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ix.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             ix.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
          Fail(name + ": indices must be unsigned byte, short or int scalars");
        if (!strip && !fan && ix.count % 3) Fail(name + ": " + std::to_string(ix.count) + " indices are not whole triangles (a multiple of 3)");
        order.resize(ix.count);
        for (size_t k = 0; k < ix.count; ++k) {
          const double v = Component(ix, k, 0);
          if (v >= double(p.count)) Fail(name + ": index " + std::to_string(size_t(v)) + " is past the " + std::to_string(p.count) + " vertices");
          order[k] = uint32_t(v);
        }
      } else {
        if (!strip && !fan && p.count % 3)
          Fail(where + ": " + std::to_string(p.count) + " vertices without indices are not whole triangles (a multiple of 3)");
        for (size_t k = 0; k < p.count; ++k) order.push_back(uint32_t(k));
      }
      std::vector<uint32_t> indices = strip || fan ? StripOrFanTriangles(order, fan) : std::move(order);
      if (out_.scene.TriangleCount() + indices.size() / 3 > MaxTriangles() || out_.scene.positions.size() + positions.size() > MaxTriangles() * 3)
        Fail("the scene stores more than " + std::to_string(MaxTriangles()) +
             " triangles, the limit (raise it with --max-triangles or PROBEBAKE_MAX_TRIANGLES)");
      if (mirrored)  // a mirroring transform turns the winding: keep glTF's counter-clockwise front
        for (size_t k = 0; k < indices.size(); k += 3) std::swap(indices[k + 1], indices[k + 2]);
      const int material = prim.material >= 0 && size_t(prim.material) < model_.materials.size() ? prim.material : defaultMaterial_;
      out_.scene.AddMesh(positions, uvs, indices, material, uvs1, colors);
      out_.scene.triangleSource.resize(out_.scene.TriangleCount(), placing_);
    }
    return extent;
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
    // Decoded here, the first time a material reads it (LoadAssetImage kept the file's bytes):
    // normal, occlusion and metal-roughness images are never decoded.
    const std::string name = "image " + std::to_string(source) + (im.uri.empty() ? "" : " ('" + im.uri + "')");
    const bool sixteen = stbi_is_16_bit_from_memory(im.image.data(), int(im.image.size()));
    int w = 0, h = 0, comps = 0;
    std::unique_ptr<void, void (*)(void*)> pixels(
        sixteen ? static_cast<void*>(stbi_load_16_from_memory(im.image.data(), int(im.image.size()), &w, &h, &comps, 0))
                : static_cast<void*>(stbi_load_from_memory(im.image.data(), int(im.image.size()), &w, &h, &comps, 0)),
        stbi_image_free);
    if (!pixels || w <= 0 || h <= 0 || comps < 1 || comps > 4)
      Fail(name + " could not be decoded (" + (stbi_failure_reason() ? stbi_failure_reason() : "unknown error") + ")");
    MaterialTexture t;
    t.width = w;
    t.height = h;
    const size_t texels = size_t(w) * h;
    // Grey (+ alpha) images spread to RGB(A); no alpha reads as 1.
    auto from = [comps](int c) { return comps >= 3 ? c : (c < 3 ? 0 : 1); };
    if (!sixteen && srgb) {  // kept as bytes, decoded on lookup
      const unsigned char* p = static_cast<const unsigned char*>(pixels.get());
      t.srgb8.resize(texels * 4);
      for (size_t k = 0; k < texels; ++k)
        for (int c = 0; c < 4; ++c) t.srgb8[k * 4 + c] = from(c) < comps ? p[k * comps + from(c)] : 255;
    } else {
      t.rgba.resize(texels * 4);
      for (size_t k = 0; k < texels; ++k)
        for (int c = 0; c < 4; ++c) {
          double v = 1.0;
          if (from(c) < comps)
            v = sixteen ? static_cast<const uint16_t*>(pixels.get())[k * comps + from(c)] / 65535.0
                        : static_cast<const unsigned char*>(pixels.get())[k * comps + from(c)] / 255.0;
          t.rgba[k * 4 + c] = c < 3 && srgb ? SrgbToLinear(float(v)) : float(v);
        }
    }
    out_.scene.textures.push_back(std::move(t));
    return textureCache_[key] = int(out_.scene.textures.size()) - 1;
  }

  std::string MaterialName(const tinygltf::Material& m) const {
    const size_t index = size_t(&m - model_.materials.data());
    return "material " + (m.name.empty() ? std::to_string(index) : "'" + m.name + "' (" + std::to_string(index) + ")");
  }

  // A textureInfo written inside an extension (which tinygltf leaves as JSON values).
  tinygltf::TextureInfo TextureInfoOf(const tinygltf::Value& v, const std::string& where) const {
    if (!v.IsObject() || !v.Has("index") || !(v.Get("index").IsInt() || v.Get("index").IsNumber())) Fail(where + ": a texture without an index");
    tinygltf::TextureInfo info;
    info.index = v.Get("index").GetNumberAsInt();
    if (v.Has("texCoord")) info.texCoord = v.Get("texCoord").GetNumberAsInt();
    if (v.Has("extensions") && v.Get("extensions").Has("KHR_texture_transform"))
      info.extensions["KHR_texture_transform"] = v.Get("extensions").Get("KHR_texture_transform");
    return info;
  }

  // A texture as a material reads it (sRGB colour, or linear data): its UV set,
  // KHR_texture_transform (whose texCoord overrides the textureInfo's) and its sampler's wrap modes.
  TextureLookup ReadLookup(const tinygltf::TextureInfo& info, const std::string& where, bool srgb = true) {
    TextureLookup l;
    l.texture = TextureImage(info.index, srgb);
    int texCoord = info.texCoord;
    if (const auto ext = info.extensions.find("KHR_texture_transform"); ext != info.extensions.end()) {
      const tinygltf::Value& t = ext->second;
      auto number = [&](const tinygltf::Value& v, const char* key) {
        const double x = v.IsNumber() ? v.GetNumberAsDouble() : NAN;
        if (!std::isfinite(x)) Fail(where + ": KHR_texture_transform " + key + " is not a finite number");
        return x;
      };
      auto pair = [&](const char* key, Vec2 fallback) {
        if (!t.Has(key)) return fallback;
        const tinygltf::Value& v = t.Get(key);
        if (!v.IsArray() || v.ArrayLen() != 2) Fail(where + ": KHR_texture_transform " + key + " is not two numbers");
        return Vec2{number(v.Get(0), key), number(v.Get(1), key)};
      };
      const double rotation = t.Has("rotation") ? number(t.Get("rotation"), "rotation") : 0.0;
      l.SetTransform(pair("offset", {0, 0}), rotation, pair("scale", {1, 1}));
      if (t.Has("texCoord")) texCoord = int(number(t.Get("texCoord"), "texCoord"));
    }
    if (texCoord == 0 || texCoord == 1) l.texCoord = texCoord;
    else Warn(where + " reads TEXCOORD_" + std::to_string(texCoord) + ", which is not read: TEXCOORD_0 is used");
    const int sampler = model_.textures[info.index].sampler;
    if (sampler >= 0) {
      if (size_t(sampler) >= model_.samplers.size())
        Fail("texture " + std::to_string(info.index) + " uses sampler " + std::to_string(sampler) + ", which does not exist");
      auto wrap = [&](int mode) {
        switch (mode) {
          case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrap::ClampToEdge;
          case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrap::MirroredRepeat;
          case TINYGLTF_TEXTURE_WRAP_REPEAT: return TextureWrap::Repeat;
        }
        Fail("sampler " + std::to_string(sampler) + " has the unknown wrap mode " + std::to_string(mode) + " (known: 10497, 33071, 33648)");
      };
      l.wrapS = wrap(model_.samplers[sampler].wrapS);
      l.wrapT = wrap(model_.samplers[sampler].wrapT);
    }
    return l;
  }

  Material ReadMaterial(const tinygltf::Material& m) {
    Material out;
    out.name = m.name;
    const auto& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      out.baseColor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
      out.baseAlpha = pbr.baseColorFactor[3];
    }
    if (pbr.baseColorTexture.index >= 0) out.baseColorTexture = ReadLookup(pbr.baseColorTexture, MaterialName(m) + " baseColorTexture");
    if (m.emissiveFactor.size() == 3) out.emissive = {m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]};
    const auto strength = m.extensions.find("KHR_materials_emissive_strength");
    if (strength != m.extensions.end() && strength->second.Has("emissiveStrength"))
      out.emissive *= strength->second.Get("emissiveStrength").GetNumberAsDouble();
    if (m.emissiveTexture.index >= 0) out.emissiveTexture = ReadLookup(m.emissiveTexture, MaterialName(m) + " emissiveTexture");
    if (m.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
    else if (m.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
    out.alphaCutoff = m.alphaCutoff;
    out.doubleSided = m.doubleSided;
    if (const auto sg = m.extensions.find("KHR_materials_pbrSpecularGlossiness"); sg != m.extensions.end()) {
      // Specular-glossiness: its diffuse colour is the Lambertian albedo, in place of the base
      // colour (specular and glossiness are not read: the bake is Lambertian).
      const tinygltf::Value& v = sg->second;
      out.baseColor = {1, 1, 1};
      out.baseAlpha = 1.0;
      out.baseColorTexture = {};
      if (v.Has("diffuseFactor")) {
        const tinygltf::Value& f = v.Get("diffuseFactor");
        if (!f.IsArray() || f.ArrayLen() != 4) Fail(MaterialName(m) + ": KHR_materials_pbrSpecularGlossiness diffuseFactor is not four numbers");
        double c[4];
        for (int k = 0; k < 4; ++k) {
          c[k] = f.Get(k).IsNumber() || f.Get(k).IsInt() ? f.Get(k).GetNumberAsDouble() : NAN;
          if (!(c[k] >= 0 && c[k] <= 1))
            Fail(MaterialName(m) + ": KHR_materials_pbrSpecularGlossiness diffuseFactor is not four numbers from 0 to 1");
        }
        out.baseColor = {c[0], c[1], c[2]};
        out.baseAlpha = c[3];
      }
      if (v.Has("diffuseTexture"))
        out.baseColorTexture = ReadLookup(TextureInfoOf(v.Get("diffuseTexture"), MaterialName(m)), MaterialName(m) + " diffuseTexture");
    }
    if (const auto tr = m.extensions.find("KHR_materials_transmission"); tr != m.extensions.end()) {
      // Approximated as alpha: the surface lets through what it transmits, so it becomes BLEND with
      // its alpha times 1 − transmissionFactor × transmissionTexture's R (linear; and BLEND is cut
      // at 0.5: a surface transmitting more than half passes all light, one transmitting less
      // blocks it). KHR_materials_volume's refraction and absorption are not read.
      const tinygltf::Value& v = tr->second;
      const double t = v.Has("transmissionFactor") && (v.Get("transmissionFactor").IsNumber() || v.Get("transmissionFactor").IsInt())
                           ? v.Get("transmissionFactor").GetNumberAsDouble()
                       : v.Has("transmissionFactor") ? NAN
                                                     : 0.0;
      if (!(t >= 0 && t <= 1)) Fail(MaterialName(m) + ": KHR_materials_transmission transmissionFactor is not a number from 0 to 1");
      if (t > 0) {
        if (out.alphaMode == AlphaMode::Opaque) out.alphaMode = AlphaMode::Blend;
        out.transmission = t;
        if (v.Has("transmissionTexture"))
          out.transmissionTexture =
              ReadLookup(TextureInfoOf(v.Get("transmissionTexture"), MaterialName(m)), MaterialName(m) + " transmissionTexture", false);
      }
    }
    if (m.extensions.count("KHR_materials_unlit")) {
      // Unlit: its base colour is what it shows, whatever lights it. As the bake's nits: base
      // colour 1 is 1 nit of emission, and it reflects nothing (its alpha still cuts it out).
      out.emissive = out.baseColor;
      out.emissiveTexture = out.baseColorTexture;
      out.baseColor = {0, 0, 0};
    }
    return out;
  }

  // KHR_lights_punctual's own ranges: intensity and colour not negative, range positive when
  // given (tinygltf reads an absent range as 0, so the raw extension object is asked), and a
  // spot's cone 0 ≤ inner < outer ≤ π/2.
  void CheckLights() const {
    const tinygltf::Value* raw = nullptr;
    if (const auto it = model_.extensions.find("KHR_lights_punctual"); it != model_.extensions.end() && it->second.Has("lights"))
      raw = &it->second.Get("lights");
    for (size_t i = 0; i < model_.lights.size(); ++i) {
      const tinygltf::Light& l = model_.lights[i];
      const std::string name = "KHR_lights_punctual light " + (l.name.empty() ? std::to_string(i) : "'" + l.name + "' (" + std::to_string(i) + ")");
      if (!std::isfinite(l.intensity) || l.intensity < 0) Fail(name + ": intensity " + Number(l.intensity) + " (must be finite, not negative)");
      for (double c : l.color)
        if (!std::isfinite(c) || c < 0) Fail(name + ": color component " + Number(c) + " (must be finite, not negative)");
      const bool rangeGiven = raw && raw->IsArray() && i < raw->ArrayLen() && raw->Get(int(i)).Has("range");
      if (!std::isfinite(l.range) || l.range < 0 || (rangeGiven && l.range <= 0)) Fail(name + ": range " + Number(l.range) + " (must be positive)");
      if (l.type == "spot") {
        const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
        if (!(inner >= 0 && inner < outer && outer <= kPi / 2))
          Fail(name + ": spot cone angles inner " + Number(inner) + ", outer " + Number(outer) + " (must be 0 <= inner < outer <= pi/2)");
      }
    }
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
    const double far = std::max({std::abs(out.position.x), std::abs(out.position.y), std::abs(out.position.z)});
    const bool finite =
        std::isfinite(out.direction.x + out.direction.y + out.direction.z + out.right.x + out.right.y + out.right.z + out.up.x + out.up.y + out.up.z);
    if (!(far <= kMaxCoordinate) || !finite)
      Fail("light '" + out.name + "' is placed by a transform that is degenerate, not finite or beyond " + kMaxCoordinateText);
    out_.scene.lights.push_back(out);
  }

  const std::string& path_;
  const std::string& sceneChoice_;
  const SceneEdits& edits_;
  std::set<std::string> excludedUsed_;  // the exclude names that matched something
  const tinygltf::Model& model_;
  LoadedScene& out_;
  int defaultMaterial_ = 0;
  std::map<std::pair<int, bool>, int> textureCache_;
  std::vector<int> roots_;
  std::vector<int> parent_;    // per node, −1 for a root
  std::vector<int> meshUses_;  // placements per mesh
  struct StoredMesh {
    uint32_t firstTriangle, triangleCount;
    double extent;  // largest |coordinate| of its vertices
  };
  std::map<int, StoredMesh> storedMesh_;                  // reused mesh → where it is stored
  std::map<std::pair<int, int>, int32_t> sourceIndex_;    // (mesh, node) → its Scene::sources entry
  int32_t placing_ = -1;                                  // the source of the placement being added
  mutable std::deque<std::vector<unsigned char>> dense_;  // sparse accessors made dense (stable addresses)
};

// The files a glTF asset names, read through tinygltf's callbacks so that a buffer or image URI
// cannot reach outside the asset's folder (`../../etc/passwd`, `/etc/passwd`, or a symlink out)
// unless --allow-outside-uris says so, and only regular files are read.
struct AssetFolder {
  fs::path folder;      // canonical
  std::string refused;  // the first file refused, and why
};

// The asset's JSON (a GLB's JSON chunk), parsed before tinygltf reads it; null when it does not
// parse, which is left to tinygltf's message.
bool IsGlb(const std::string& bytes) { return bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0; }
size_t GlbJsonLength(const std::string& bytes) {  // the JSON chunk follows the 12-byte header
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return std::min<size_t>(length, bytes.size() - 20);
}
nlohmann::json AssetJson(const std::string& bytes) {
  nlohmann::json j = nlohmann::json::parse(IsGlb(bytes) ? bytes.substr(20, GlbJsonLength(bytes)) : bytes, nullptr, false);
  return j.is_object() ? j : nlohmann::json();
}

// The asset's bytes with its JSON replaced by `j` (a GLB keeps its other chunks).
std::string WithJson(const std::string& bytes, const nlohmann::json& j) {
  std::string text = j.dump();
  if (!IsGlb(bytes)) return text;
  text.resize((text.size() + 3) / 4 * 4, ' ');  // chunks are 4-byte aligned, JSON padded with spaces
  const size_t oldChunk = 20 + (GlbJsonLength(bytes) + 3) / 4 * 4;
  const std::string rest = oldChunk < bytes.size() ? bytes.substr(oldChunk) : "";
  auto le32 = [](size_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
  return bytes.substr(0, 8) + le32(20 + text.size() + rest.size()) + le32(text.size()) + "JSON" + text + rest;
}

// The extensions the loader reads; every other one is ignored (when used) or refused (when required).
constexpr const char* kSupportedExtensions[] = {
    "EXT_mesh_gpu_instancing",         "EXT_meshopt_compression", "KHR_draco_mesh_compression",          "KHR_lights_punctual",
    "KHR_materials_emissive_strength", "KHR_materials_unlit",     "KHR_materials_pbrSpecularGlossiness", "KHR_materials_transmission",
    "KHR_mesh_quantization",           "KHR_texture_transform"};

bool Supported(const std::string& name) {
  for (const char* s : kSupportedExtensions)
    if (name == s) return true;
  return false;
}

// How a read extension is treated: these two with an approximation (README, probebake-probes(1)).
const char* Treatment(const std::string& name) {
  if (!Supported(name)) return "ignored";
  return name == "KHR_materials_unlit" || name == "KHR_materials_transmission" ? "approximated" : "supported";
}

// What a user can do about a required extension the loader does not read.
std::string RequiredExtensionFix(const std::string& name) {
  if (name == "KHR_texture_basisu") return "convert its KTX2 textures to PNG first, e.g. with `gltf-transform ktxdecompress IN OUT`";
  return "export the asset without it";
}

// glTF's extensionsRequired, checked before anything else is read: a required extension the
// loader does not read stops the load (its data would be misread); the extensions used but not
// read are listed in one warning.
void CheckExtensions(const std::string& path, const nlohmann::json& j, LoadedScene& out) {
  std::vector<std::string>& warnings = out.warnings;
  auto names = [&](const char* key) {
    std::vector<std::string> listed;
    if (j.contains(key) && j[key].is_array())
      for (const nlohmann::json& e : j[key])
        if (e.is_string()) listed.push_back(e.get<std::string>());
    return listed;
  };
  for (const std::string& name : names("extensionsRequired"))
    if (!Supported(name))
      throw Error("cannot read '" + path + "': it requires the glTF extension " + name + ", which probebake does not read; " +
                  RequiredExtensionFix(name));
  std::string ignored;
  for (const std::string& name : names("extensionsUsed")) {
    out.extensions.push_back({name, Treatment(name)});
    if (!Supported(name)) ignored += (ignored.empty() ? "" : ", ") + name;
  }
  if (!ignored.empty()) warnings.push_back("'" + path + "': glTF extensions ignored (the bake does not read them): " + ignored);
}

// The same rule, checked on the URIs as written before tinygltf resolves them, so that the
// message names the buffer or image: an absolute URI, or one whose path leaves the folder.
void CheckUrisStayInside(const std::string& path, const fs::path& folder, const nlohmann::json& j) {
  if (AllowOutsideUris() || !j.is_object()) return;
  for (const char* kind : {"buffers", "images"}) {
    if (!j.contains(kind) || !j[kind].is_array()) continue;
    for (size_t i = 0; i < j[kind].size(); ++i) {
      const nlohmann::json& item = j[kind][i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      std::error_code ec;
      const fs::path resolved = fs::weakly_canonical(folder / uri, ec);
      const fs::path inside = ec ? fs::path() : resolved.lexically_relative(folder);
      if (fs::path(uri).is_absolute() || inside.empty() || *inside.begin() == "..")
        throw Error("cannot read '" + path + "': " + std::string(kind).substr(0, std::strlen(kind) - 1) + " " + std::to_string(i) + " names '" + uri +
                    "', outside the asset's folder '" + folder.string() + "' (--allow-outside-uris allows that)");
    }
  }
}

bool ReadAssetFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  AssetFolder& asset = *static_cast<AssetFolder*>(user);
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(path, ec);
  if (!AllowOutsideUris()) {
    const fs::path inside = ec ? fs::path() : real.lexically_relative(asset.folder);
    if (inside.empty() || *inside.begin() == "..") {
      if (asset.refused.empty())
        asset.refused = "it names '" + (ec ? path : real.string()) + "', outside the asset's folder '" + asset.folder.string() +
                        "' (--allow-outside-uris allows that)";
      *err = "outside the asset's folder";
      return false;
    }
  }
  if (!fs::is_regular_file(real, ec)) {
    if (asset.refused.empty()) asset.refused = "it names '" + real.string() + "', which is not a regular file";
    *err = "not a regular file";
    return false;
  }
  return tinygltf::ReadWholeFile(out, err, path, nullptr);
}

// The width and height in a PNG's IHDR or a JPEG's first start-of-frame marker (glTF images are
// one or the other), read before stb_image allocates anything.
bool ImageHeaderSize(const unsigned char* b, size_t n, uint64_t& w, uint64_t& h) {
  auto be16 = [&](size_t at) { return uint64_t(b[at]) << 8 | b[at + 1]; };
  auto be32 = [&](size_t at) { return be16(at) << 16 | be16(at + 2); };
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 24 && std::memcmp(b, kPng, 8) == 0 && std::memcmp(b + 12, "IHDR", 4) == 0) {
    w = be32(16);
    h = be32(20);
    return true;
  }
  if (n < 4 || b[0] != 0xFF || b[1] != 0xD8) return false;
  for (size_t at = 2; at + 4 <= n;) {
    if (b[at] != 0xFF) return false;
    const unsigned marker = b[at + 1];
    if (marker == 0xFF) {
      ++at;
      continue;
    }  // fill byte
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD9)) {
      at += 2;
      continue;
    }  // no length
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame) {
      if (at + 9 > n) return false;
      h = be16(at + 5);
      w = be16(at + 7);
      return true;
    }
    at += 2 + be16(at + 2);
  }
  return false;
}

bool LoadAssetImage(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int reqWidth, int reqHeight,
                    const unsigned char* bytes, int size, void*) {
  uint64_t w = 0, h = 0;
  const std::string name = "image " + std::to_string(index);
  if (size <= 0 || !ImageHeaderSize(bytes, size_t(size), w, h)) {
    *err += name + " is not a PNG or JPEG file (glTF images are one or the other)\n";
    return false;
  }
  if (w == 0 || h == 0 || w * h > MaxPixels()) {
    *err += name + " is " + std::to_string(w) + "x" + std::to_string(h) + ", more than the limit of " + std::to_string(MaxPixels()) +
            " texels (raise it with --max-pixels or PROBEBAKE_MAX_PIXELS)\n";
    return false;
  }
  // Kept encoded: the loader decodes only the images a material it reads names (TextureImage).
  (void)warn, (void)reqWidth, (void)reqHeight;
  image->image.assign(bytes, bytes + size);
  image->width = int(w);
  image->height = int(h);
  image->component = 0;
  image->bits = 0;
  return true;
}

}  // namespace

std::string BoundsText(const Vec3& lo, const Vec3& hi) {
  return "(" + Number(lo.x) + ", " + Number(lo.y) + ", " + Number(lo.z) + ") to (" + Number(hi.x) + ", " + Number(hi.y) + ", " + Number(hi.z) + ")";
}

LoadedScene LoadGltfScene(const std::string& path, const std::string& sceneChoice, const SceneEdits& edits) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("cannot read '" + path + "': no such file");
  const std::string ext = fs::path(path).extension().string();
  if (ext != ".glb" && ext != ".gltf") throw Error("cannot read '" + path + "': unknown extension (known: .gltf .glb)");
  AssetFolder asset{fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec), ""};
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  nlohmann::json json = AssetJson(bytes);
  LoadedScene out;
  CheckExtensions(path, json, out);
  CheckUrisStayInside(path, asset.folder, json);
  tinygltf::TinyGLTF gltf;
  gltf.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &ReadAssetFile, nullptr, &asset});
  gltf.SetImageLoader(&LoadAssetImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    if (PrepareCompressedJson(json)) {  // read from memory, as changed
      bytes = WithJson(bytes, json);
      const std::string folder = fs::path(path).parent_path().string();
      if (bytes.size() > 0xFFFFFFFFu) throw Error("cannot read '" + path + "': larger than 4 GiB");
      ok = ext == ".glb"
               ? gltf.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()), unsigned(bytes.size()), folder)
               : gltf.LoadASCIIFromString(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), folder);
    } else {
      ok = ext == ".glb" ? gltf.LoadBinaryFromFile(&model, &err, &warn, path) : gltf.LoadASCIIFromFile(&model, &err, &warn, path);
    }
  } catch (const std::exception& e) {  // tinygltf's JSON parser throws on numbers such as 1e999
    throw Error("cannot read '" + path + "': " + e.what());
  }
  if (!asset.refused.empty()) throw Error("cannot read '" + path + "': " + asset.refused);
  if (!ok) throw Error("cannot read '" + path + "': " + (err.empty() ? std::string("not a glTF file") : err));
  if (!warn.empty()) out.warnings.push_back("'" + path + "': " + Error::OneLine(warn));
  try {
    DecodeCompressedGeometry(path, model);
    Loader(path, sceneChoice, edits, model, out).Run();
  } catch (const std::bad_alloc&) {
    throw Error("cannot read '" + path + "': out of memory building the scene");
  } catch (const std::length_error& e) {
    throw Error("cannot read '" + path + "': " + e.what());
  }
  return out;
}

}  // namespace probebake

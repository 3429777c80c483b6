#pragma once
// What a probe bake needs of a scene, in world space (glTF frame, metres): triangles with UVs
// (two sets), optional vertex colours and a material each, the materials' base colour, emission
// and alpha, and the punctual lights.
// A mesh placed several times is stored once, in its own space, and placed by instances (Embree
// instances it: its triangles and BVH are not copied); every other triangle is in world space.
// Loaded from glTF by formats/gltf_scene; built directly by the tests.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "probebake/core/math.h"
#include "probebake/scene/material_texture.h"

namespace probebake {

using Mat4 = glm::dmat4;

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

struct Material {
  std::string name;
  Vec3 baseColor{1, 1, 1};  // linear, times the texture's
  double baseAlpha = 1.0;
  TextureLookup baseColorTexture;  // sRGB-decoded
  Vec3 emissive{0, 0, 0};          // nits: emissiveFactor × KHR_materials_emissive_strength
  TextureLookup emissiveTexture;
  AlphaMode alphaMode = AlphaMode::Opaque;
  double alphaCutoff = 0.5;
  // KHR_materials_transmission as alpha: alpha × (1 − transmission × the texture's R).
  double transmission = 0.0;
  TextureLookup transmissionTexture;  // linear
  bool doubleSided = false;
};

enum class LightType : uint8_t { Directional, Point, Spot };

struct Light {
  std::string name;
  LightType type = LightType::Point;
  Vec3 color{1, 1, 1};
  double intensity = 1.0;                                 // candela (point, spot) or lux (directional)
  double range = 0.0;                                     // 0: infinite
  double innerConeAngle = 0.0, outerConeAngle = kPi / 4;  // radians, spot only
  Vec3 position{0, 0, 0};
  Vec3 direction{0, 0, -1};          // where the light shines (the node's −Z), unit
  Vec3 right{1, 0, 0}, up{0, 1, 0};  // the node's +X and +Y: a spot cookie's orientation
};

// One placement of a reused mesh: the triangles [firstTriangle, firstTriangle + triangleCount)
// of the arrays below, which are in the mesh's own space, seen through `toWorld`.
struct MeshInstance {
  uint32_t firstTriangle = 0, triangleCount = 0;
  Mat4 toWorld{1.0};
  int32_t source = -1;  // into Scene::sources: the mesh and node it places (−1: unknown)
  // What turns its normals into the world: the inverse transpose of toWorld's linear part.
  glm::dmat3 NormalToWorld() const { return glm::transpose(glm::inverse(glm::dmat3(toWorld))); }
};

// Where placed triangles come from, for messages a user can act on: the glTF mesh, and the node
// that places it (names may be empty; indices −1 when the scene was not loaded from a file).
struct TriangleSource {
  std::string mesh, node;
  int meshIndex = -1, nodeIndex = -1;
};

struct Scene {
  std::vector<Vec3> positions;    // per vertex
  std::vector<Vec2> uvs;          // per vertex (0, 0 when the mesh has none)
  std::vector<Vec2> uvs1;         // TEXCOORD_1 per vertex, or empty when no mesh has one
  std::vector<glm::vec4> colors;  // COLOR_0 (linear RGBA) per vertex, or empty when no mesh has one
  std::vector<uint32_t> indices;  // three per triangle
  std::vector<int> triangleMaterial;
  std::vector<Material> materials;
  std::vector<MaterialTexture> textures;
  std::vector<Light> lights;
  std::vector<MeshInstance> instances;  // may share triangles; the rest are in world space
  std::vector<TriangleSource> sources;
  std::vector<int32_t> triangleSource;  // per stored triangle, into sources; empty: none known

  size_t TriangleCount() const { return triangleMaterial.size(); }  // stored, each once
  // A stored triangle's unit normal in its own space, on the side glTF calls front (its corners
  // counter-clockwise); +y for a degenerate triangle, which no ray hits.
  Vec3 FrontNormal(uint32_t triangle) const;
  size_t PlacedTriangleCount() const;  // in the world: the world-space ones plus every instance's
  // Adds a triangle list with one material; returns the first triangle's index. `uv1` and
  // `color` may be empty (then (0, 0) and white).
  size_t AddMesh(const std::vector<Vec3>& p, const std::vector<Vec2>& uv, const std::vector<uint32_t>& idx, int material,
                 const std::vector<Vec2>& uv1 = {}, const std::vector<glm::vec4>& color = {});
  // At barycentric (u, v) of stored triangle `t`: its UV set `set`; its material's base colour
  // (linear RGB, not clamped) and alpha: factor × vertex colour × texture; its emission in nits.
  Vec2 Uv(uint32_t t, double u, double v, int set) const;
  glm::dvec4 BaseColor(uint32_t t, double u, double v) const;
  Vec3 Emission(uint32_t t, double u, double v) const;
  void Bounds(Vec3& lo, Vec3& hi) const;  // of the placed triangles
  // The source of what a ray hit (RayHit's instance and triangle), or −1 when not known.
  int32_t SourceOf(int32_t instance, uint32_t triangle) const;
  // Per stored triangle: whether it belongs to some instance's range (and so is not itself placed).
  std::vector<bool> InstancedTriangles() const;
};

}  // namespace probebake

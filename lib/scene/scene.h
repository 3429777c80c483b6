#pragma once
// What a probe bake needs of a scene, in world space (glTF frame, metres): triangles with UVs
// and a material each, the materials' base colour, emission and alpha, and the punctual lights.
// Loaded from glTF by formats/gltf_scene; built directly by the tests.
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"
#include "scene/material_texture.h"

namespace probebake {

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

struct Material {
  std::string name;
  Vec3 baseColor{1, 1, 1};  // linear, times the texture's
  double baseAlpha = 1.0;
  int baseColorTexture = -1;  // index into Scene::textures, sRGB-decoded
  Vec3 emissive{0, 0, 0};     // nits: emissiveFactor × KHR_materials_emissive_strength
  int emissiveTexture = -1;
  AlphaMode alphaMode = AlphaMode::Opaque;
  double alphaCutoff = 0.5;
  bool doubleSided = false;
};

enum class LightType : uint8_t { Directional, Point, Spot };

struct Light {
  std::string name;
  LightType type = LightType::Point;
  Vec3 color{1, 1, 1};
  double intensity = 1.0;  // candela (point, spot) or lux (directional)
  double range = 0.0;      // 0: infinite
  double innerConeAngle = 0.0, outerConeAngle = kPi / 4;  // radians, spot only
  Vec3 position{0, 0, 0};
  Vec3 direction{0, 0, -1};  // where the light shines (the node's −Z), unit
  Vec3 right{1, 0, 0}, up{0, 1, 0};  // the node's +X and +Y: a spot cookie's orientation
};

struct Scene {
  std::vector<Vec3> positions;   // per vertex
  std::vector<Vec2> uvs;         // per vertex (0, 0 when the mesh has none)
  std::vector<uint32_t> indices; // three per triangle
  std::vector<int> triangleMaterial;
  std::vector<Material> materials;
  std::vector<MaterialTexture> textures;
  std::vector<Light> lights;

  size_t TriangleCount() const { return triangleMaterial.size(); }
  // Adds a triangle list with one material; returns the first triangle's index.
  size_t AddMesh(const std::vector<Vec3>& p, const std::vector<Vec2>& uv, const std::vector<uint32_t>& idx, int material);
  void Bounds(Vec3& lo, Vec3& hi) const;
};

}  // namespace probebake

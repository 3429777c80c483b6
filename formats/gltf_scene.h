#pragma once
// glTF 2.0 scenes (.gltf and .glb, through tinygltf) as a probe bake needs them: the default
// scene's node hierarchy as world-space triangles, a mesh used by several nodes stored once and
// instanced (other primitive modes are skipped with a warning), base colour and emission
// (with their sRGB textures and KHR_materials_emissive_strength), alpha mode and double-sidedness,
// and KHR_lights_punctual lights placed by their nodes. Normals, tangents, skins, morph targets,
// cameras and metallic-roughness are not read: the bake is Lambertian.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace probebake {

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;
};

LoadedScene LoadGltfScene(const std::string& path);

}  // namespace probebake

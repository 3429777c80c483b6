#pragma once
// glTF 2.0 scenes (.gltf and .glb, through tinygltf) as a probe bake needs them: one scene's node
// hierarchy as world-space triangles (lists, strips and fans; points and lines are skipped with a
// warning), a mesh used by several nodes stored once and instanced, sparse accessors, base colour
// (times COLOR_0) and emission with their sRGB textures (either UV set, KHR_texture_transform,
// the sampler's wrap modes), KHR_materials_emissive_strength, KHR_materials_unlit (as emission),
// alpha mode and double-sidedness, and KHR_lights_punctual lights placed by their nodes.
// extensionsRequired is checked first: one not read stops the load; extensions used but not read
// are listed in a warning. Normals, tangents, skins, morph targets, cameras and metallic-roughness
// are not read: the bake is Lambertian.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace probebake {

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;
};

// `sceneChoice` names one of the file's scenes by index or name; empty: the file's default scene
// (`scene`), else the first. An unknown one is a UsageError listing the scenes.
LoadedScene LoadGltfScene(const std::string& path, const std::string& sceneChoice = "");

}  // namespace probebake

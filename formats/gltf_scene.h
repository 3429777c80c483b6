#pragma once
// glTF 2.0 scenes (.gltf and .glb, through tinygltf) as a probe bake needs them: one scene's node
// hierarchy as world-space triangles (lists, strips and fans; points and lines are skipped with a
// warning), a mesh used by several nodes or EXT_mesh_gpu_instancing instances stored once and
// instanced, skins at the rest pose their joints' nodes give and morph targets (POSITION, UVs,
// COLOR_0) at their default weights, sparse accessors, KHR_mesh_quantization, Draco and meshopt compression (decoded by
// formats/gltf_compression), base colour (times COLOR_0; spec-gloss's diffuse) and emission with
// their sRGB textures (either UV set, KHR_texture_transform, the sampler's wrap modes),
// KHR_materials_emissive_strength, KHR_materials_unlit (as emission), KHR_materials_transmission
// with its texture (as alpha), alpha mode and double-sidedness, and KHR_lights_punctual lights placed by their nodes.
// extensionsRequired is checked first: one not read stops the load; extensions used but not read
// are listed in a warning. Each placed triangle keeps its mesh and node (Scene::sources) for
// messages. Normals, tangents, cameras and metallic-roughness are not read: the bake is Lambertian.
#include <string>
#include <vector>

#include "probebake/scene/scene.h"

namespace probebake {

// An extension the asset uses, and how the loader treats it: "supported", "approximated" (read,
// with a documented approximation) or "ignored".
struct ExtensionUse {
  std::string name, treatment;
};

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;
  std::vector<ExtensionUse> extensions;  // the file's extensionsUsed, in its order
  size_t meshes = 0;                     // distinct meshes the scene places
  size_t placements = 0;                 // their placements (by nodes and EXT_mesh_gpu_instancing instances)
};

// "(x0, y0, z0) to (x1, y1, z1)": a box's corners, for messages.
std::string BoundsText(const Vec3& lo, const Vec3& hi);

// What the user changes of the scene as loaded: nodes (with their subtrees) and meshes left out
// by name (a name matching nothing is warned about), and every surface made double-sided.
struct SceneEdits {
  std::vector<std::string> exclude;
  bool doubleSided = false;
};

// `sceneChoice` names one of the file's scenes by index or name; empty: the file's default scene
// (`scene`), else the first. An unknown one is a UsageError listing the scenes.
LoadedScene LoadGltfScene(const std::string& path, const std::string& sceneChoice = "", const SceneEdits& edits = {});

}  // namespace probebake

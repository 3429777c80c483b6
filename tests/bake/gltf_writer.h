#pragma once
// Writes a Scene as a glTF 2.0 file with its buffer embedded (base64): one mesh per material,
// KHR_lights_punctual lights on nodes placed and turned to match. Textures are not written. For
// the tests, which load it back through tinygltf, and for the example scene.
#include <string>

#include "scene/scene.h"

namespace probebake::testing {

std::string GltfText(const Scene& scene);
void WriteGltf(const std::string& path, const Scene& scene);

}  // namespace probebake::testing

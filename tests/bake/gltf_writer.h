#pragma once
// Writes a Scene as a glTF 2.0 file with its buffer embedded (base64): one mesh per material,
// KHR_lights_punctual lights on nodes placed and turned to match. Textures are not written. For
// the tests, which load it back through tinygltf, and for the example scene.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "probebake/scene/scene.h"

namespace probebake::testing {

std::string GltfText(const Scene& scene);
void WriteGltf(const std::string& path, const Scene& scene);

// For tests of loader features the writer above does not write: accessors of any type in one
// embedded buffer, written into a glTF JSON the test builds around them.
class GltfBuffer {
 public:
  // An accessor of `values` as `components`-component elements ("SCALAR", "VEC2", "VEC3",
  // "VEC4") of glTF component type `componentType` (5121 ubyte, 5123 ushort, 5125 uint, 5126 float).
  template <typename T>
  int Add(const std::vector<T>& values, int componentType, int components, bool normalized = false) {
    return Add(values.data(), values.size() * sizeof(T), componentType, components, values.size() / components, normalized);
  }
  int Add(const void* bytes, size_t size, int componentType, int components, size_t count, bool normalized);
  // Sets j's buffers, bufferViews and accessors.
  void Into(nlohmann::json& j) const;

 private:
  std::vector<uint8_t> bytes_;
  nlohmann::json views_ = nlohmann::json::array(), accessors_ = nlohmann::json::array();
};

// An 8-bit RGB PNG of `rgb` (rows top first), its image data in stored (uncompressed) deflate
// blocks: what the loader's PNG decoder reads, without an encoder in the unit tests.
std::string Png(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace probebake::testing

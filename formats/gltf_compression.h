#pragma once
// Compressed glTF geometry decoded into plain buffers, before the scene loader reads the model:
// EXT_meshopt_compression buffer views (meshoptimizer's vertex, triangle and index codecs and its
// octahedral, quaternion and exponential filters) and KHR_draco_mesh_compression primitives
// (libdraco). Each decoded view or primitive then reads as an uncompressed one.
#include <string>

#include <nlohmann/json.hpp>

namespace tinygltf {
class Model;
}

namespace probebake {

// What tinygltf 2.7 refuses in compressed assets, changed in the asset's JSON before it reads
// it: a meshopt fallback buffer (one only compressed views use) without a `uri` gets a 4-byte
// stand-in, and a Draco primitive's `indices` (an accessor without a buffer view) is dropped,
// its decoded faces taking its place. Returns whether `j` changed.
bool PrepareCompressedJson(nlohmann::json& j);

// Replaces every EXT_meshopt_compression view and KHR_draco_mesh_compression primitive of
// `model` by its decoded data. Throws probebake::Error naming `path` and what is wrong.
void DecodeCompressedGeometry(const std::string& path, tinygltf::Model& model);

}  // namespace probebake

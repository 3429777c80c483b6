#pragma once
// The files a glTF asset consists of: the .gltf / .glb itself and the external buffers and images
// its URIs name, resolved against its folder. Used to refuse an output that would replace one of
// them (formats/atomic_file.h, ProtectInput); the scene loader does the real, strict parsing.
#include <string>
#include <vector>

namespace probebake {

// Best effort: a file that cannot be read or parsed gives just `path` (loading it will say why).
std::vector<std::string> GltfAssetFiles(const std::string& path);

}  // namespace probebake

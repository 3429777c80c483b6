// One libFuzzer target per reader, chosen at build time by PROBEBAKE_FUZZ_<NAME> (CMakeLists.txt
// here). The readers take paths, so each input is written to a file of the right extension first.
// Besides crashes (ASan/UBSan), the target enforces the error contract: a reader may fail only
// with probebake::Error, on one line, naming the file; anything else traps and becomes a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "probebake/core/error.h"
#include "fuzz_contract.h"
#include "probebake/formats/bake_description.h"
#include "probebake/formats/dds.h"
#include "probebake/formats/gltf_scene.h"
#include "probebake/formats/image_file.h"
#include "probebake/formats/input_limits.h"
#include "probebake/formats/ktx2.h"
#include "probebake/formats/oiio_plugin_api.h"
#include "probebake/formats/part_file.h"
#include "probebake/sphere/sampler_detail.h"

namespace {

#if defined(PROBEBAKE_FUZZ_KTX2)
constexpr const char* kExtension = ".ktx2";
#elif defined(PROBEBAKE_FUZZ_DDS)
constexpr const char* kExtension = ".dds";
#elif defined(PROBEBAKE_FUZZ_EXR)
constexpr const char* kExtension = ".exr";
#elif defined(PROBEBAKE_FUZZ_HDR)
constexpr const char* kExtension = ".hdr";
#elif defined(PROBEBAKE_FUZZ_PNG)
constexpr const char* kExtension = ".png";
#elif defined(PROBEBAKE_FUZZ_GLTF)
constexpr const char* kExtension = ".gltf";
#elif defined(PROBEBAKE_FUZZ_GLB)
constexpr const char* kExtension = ".glb";
#elif defined(PROBEBAKE_FUZZ_BAKE_DESCRIPTION)
constexpr const char* kExtension = ".json";
#elif defined(PROBEBAKE_FUZZ_PART)
constexpr const char* kExtension = ".part";
#else
#error "define one PROBEBAKE_FUZZ_<READER>"
#endif

#if defined(PROBEBAKE_FUZZ_KTX2) || defined(PROBEBAKE_FUZZ_DDS)
// Samples a decoded cube or 2-D map the way the commands do, so that a texture the reader let
// through but the sampler cannot take (non-square cube faces) is found too.
void Sample(const probebake::Texture& tex) {
  probebake::EnvMap map;
  map.layout = tex.faceCount == 6 ? probebake::Layout::Cube : probebake::Layout::LatLong;
  map.faces = tex.levels[0];
  const probebake::EnvSampler sampler(map);
  for (const probebake::Vec3& d : {probebake::Vec3(1, 0, 0), probebake::Vec3(0, -1, 0), probebake::Vec3(0.3, 0.4, -0.8)}) (void)sampler.Bilinear(d);
}
#endif

void Read(const std::string& path) {
#if defined(PROBEBAKE_FUZZ_KTX2)
  Sample(probebake::ReadKtx2(path));
#elif defined(PROBEBAKE_FUZZ_DDS)
  Sample(probebake::ReadDds(path));
#elif defined(PROBEBAKE_FUZZ_EXR)
  (void)probebake::ReadImage(path, {});
#elif defined(PROBEBAKE_FUZZ_HDR) || defined(PROBEBAKE_FUZZ_PNG)
  // The plugin is linked in (no dlopen), called as formats/image_file.cpp calls it.
  probebake::DecodedImage out;
  const std::string why = probebake_oiio_plugin_api()->read(path, {}, out);
  if (!why.empty()) throw probebake::Error("cannot read '" + path + "': " + why);
#elif defined(PROBEBAKE_FUZZ_GLTF) || defined(PROBEBAKE_FUZZ_GLB)
  (void)probebake::LoadGltfScene(path);
#elif defined(PROBEBAKE_FUZZ_BAKE_DESCRIPTION)
  (void)probebake::ReadBakeDescription(path);
#elif defined(PROBEBAKE_FUZZ_PART)
  (void)probebake::ReadPartFile(path);
#endif
}

std::string InputPath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/probebake-fuzz-" + std::to_string(getpid()) + kExtension;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // A smaller cap than the default, so that the fuzzer explores headers rather than spending its
  // time and memory on legitimately large images.
  probebake::SetMaxPixels(uint64_t(1) << 20);
  probebake::SetMaxTriangles(uint64_t(1) << 20);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = InputPath();
  probebake::fuzz::WriteInput(path, data, size);
  probebake::fuzz::KeepsTheErrorContract<probebake::Error>(path, [] { Read(path); });
  return 0;
}

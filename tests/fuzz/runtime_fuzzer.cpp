// The runtime library's readers (runtime/), one libFuzzer target each, chosen at build time:
//   PROBEBAKE_FUZZ_RUNTIME_PROBES  the probe file. An input is NAME.json, one NUL byte, NAME.bin
//                                  (valid JSON holds no NUL, so the first one splits them); both are
//                                  written beside each other and read with ProbeFile::Read.
//   PROBEBAKE_FUZZ_RUNTIME_KTX2    the roughness chain, read with CubeChain::Read, and the same bytes
//                                  as a probe texture of --ktx2 (ProbeTextures::ParseTexture, with
//                                  the grid counts its header claims, when they are small).
// Besides crashes (ASan/UBSan), the target enforces the runtime's contract: a read may fail only
// with runtime::Error, on one line, naming the file; what it accepts samples to finite values.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <probebake/runtime/cube_chain.h>
#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_file.h>
#include <probebake/runtime/probe_textures.h>

#include "fuzz_contract.h"

namespace {

namespace rt = probebake::runtime;

void RequireFinite(const rt::Rgb& v, const char* what) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
    std::fprintf(stderr, "%s is not finite for an accepted file\n", what);
    __builtin_trap();
  }
}

constexpr rt::Vec3 kDirections[] = {{1, 0, 0}, {0, -1, 0}, {0.3, 0.4, -0.8}, {0, 0, 0}};

#if defined(PROBEBAKE_FUZZ_RUNTIME_PROBES)
void Use(const std::string& base) {
  const rt::ProbeFile file = rt::ProbeFile::Read(base + ".json");
  for (size_t s = 0; s < file.Sets().size(); ++s) {
    const rt::ProbeSetInfo& set = file.Sets()[s];
    const rt::Vec3 centre{0.5 * (set.min[0] + set.max[0]), 0.5 * (set.min[1] + set.max[1]), 0.5 * (set.min[2] + set.max[2])};
    for (const rt::Vec3& p : {set.min, set.max, centre, rt::Vec3{1e30, -1e30, 0}}) {
      for (const rt::Vec3& d : kDirections) {
        RequireFinite(file.Radiance(s, p, d), "the radiance");
        RequireFinite(file.Irradiance(s, p, d), "the irradiance");
      }
    }
  }
}
#elif defined(PROBEBAKE_FUZZ_RUNTIME_KTX2)
void UseAsChain(const std::string& base) {
  const rt::CubeChain chain = rt::CubeChain::Read(base + ".ktx2");
  for (const rt::Vec3& d : kDirections)
    for (double r : {0.0, 0.3, 1.0, 7.0}) RequireFinite(chain.Sample(d, r), "the chain's sample");
}

// The header's width, height and depth as the grid's counts (a texture that disagrees with the
// grid is refused before anything else), where they multiply to at most 2^16 probes.
void UseAsProbeTexture(const uint8_t* data, size_t size, const std::string& base) {
  if (size < 32) return;
  uint32_t dims[3];
  std::memcpy(dims, data + 20, 12);
  if (dims[0] == 0 || dims[1] == 0 || dims[2] == 0 || uint64_t(dims[0]) * dims[1] * dims[2] > (uint64_t(1) << 16)) return;
  probebake::fuzz::KeepsTheErrorContract<rt::Error>(base, [&] {
    const std::vector<float> rgba = rt::ProbeTextures::ParseTexture(std::string_view(reinterpret_cast<const char*>(data), size), base + ".ktx2",
                                                                    {int(dims[0]), int(dims[1]), int(dims[2])});
    for (size_t t = 0; t < rgba.size(); t += 4) RequireFinite({rgba[t], rgba[t + 1], rgba[t + 2]}, "a probe texture's texel");
  });
}
#else
#error "define PROBEBAKE_FUZZ_RUNTIME_PROBES or PROBEBAKE_FUZZ_RUNTIME_KTX2"
#endif

std::string BasePath() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/probebake-fuzz-runtime-" + std::to_string(getpid());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string base = BasePath();
#if defined(PROBEBAKE_FUZZ_RUNTIME_PROBES)
  const void* nul = size ? std::memchr(data, 0, size) : nullptr;
  const size_t jsonSize = nul ? size_t(static_cast<const uint8_t*>(nul) - data) : size;
  probebake::fuzz::WriteInput(base + ".json", data, jsonSize);
  probebake::fuzz::WriteInput(base + ".bin", data + jsonSize + (nul ? 1 : 0), size - jsonSize - (nul ? 1 : 0));
#else
  probebake::fuzz::WriteInput(base + ".ktx2", data, size);
  UseAsProbeTexture(data, size, base);
#endif
  probebake::fuzz::KeepsTheErrorContract<rt::Error>(base, [] {
#if defined(PROBEBAKE_FUZZ_RUNTIME_PROBES)
    Use(base);
#else
    UseAsChain(base);
#endif
  });
  return 0;
}

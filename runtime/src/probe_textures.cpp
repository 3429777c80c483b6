#include "probebake/runtime/probe_textures.h"

#include <cmath>
#include <filesystem>

#include "grid_taps.h"
#include "ktx2_file.h"
#include "probebake/runtime/error.h"
#include "quote.h"
#include "read_bytes.h"

namespace probebake::runtime {

std::vector<float> ProbeTextures::ParseTexture(std::string_view bytes, const std::string& name, const std::array<int, 3>& counts) {
  const Ktx2Bytes in(bytes, name);
  const Ktx2Header h = ReadKtx2Header(in);
  if (!h.half) in.Fail("a probe texture is RGBA16F (vkFormat 97)");
  if (h.faces != 1 || h.layers != 0)
    in.Fail("faceCount " + std::to_string(h.faces) + ", layerCount " + std::to_string(h.layers) + ": not a 3-D texture");
  if (h.width != uint32_t(counts[0]) || h.height != uint32_t(counts[1]) || h.depth != uint32_t(counts[2]))
    in.Fail(std::to_string(h.width) + "x" + std::to_string(h.height) + "x" + std::to_string(h.depth) + " texels, the grid has " +
            std::to_string(counts[0]) + "x" + std::to_string(counts[1]) + "x" + std::to_string(counts[2]) + " probes");
  if (h.scheme != 0) in.Fail("supercompression scheme " + std::to_string(h.scheme) + " is not supported");
  if (h.levelCount != 1) in.Fail("levelCount " + std::to_string(h.levelCount) + " (a probe texture has 1)");
  const auto keyValues = ReadKtx2KeyValues(in, h);
  if (const auto o = keyValues.find("KTXorientation"); o == keyValues.end() || o->second != "rdi")
    in.Fail("KTXorientation " + (o == keyValues.end() ? std::string("missing") : Quote(o->second)) + ", not \"rdi\"");
  const uint64_t nx = h.width, ny = h.height;
  auto texels = ReadKtx2Levels(
      in, h, [&](uint32_t) { return nx * ny * h.depth; },
      [&](uint32_t, uint64_t t) {
        return "texel (" + std::to_string(t % nx) + ", " + std::to_string(t / nx % ny) + ", " + std::to_string(t / (nx * ny)) + ")";
      });
  std::vector<float>& rgba = texels[0];
  for (size_t t = 0; t < rgba.size() / 4; ++t)
    if (rgba[4 * t + 3] != 0.0f && rgba[4 * t + 3] != 1.0f)
      in.Fail("texel (" + std::to_string(t % nx) + ", " + std::to_string(t / nx % ny) + ", " + std::to_string(t / (nx * ny)) +
              ") has A = " + std::to_string(rgba[4 * t + 3]) + ", not 1 (valid) or 0 (invalid)");
  return std::move(rgba);
}

ProbeTextures ProbeTextures::Read(const std::string& jsonPath) {
  ProbeTextures t;
  t.file_ = ProbeFile::Read(jsonPath);
  const auto& sets = t.file_.Sets();
  t.texels_.resize(sets.size());
  const std::filesystem::path dir = std::filesystem::path(jsonPath).parent_path();
  for (size_t n = 0; n < t.file_.Textures().size(); ++n) {
    const ProbeTextureInfo& info = t.file_.Textures()[n];
    if (info.file.empty() || info.file.find_first_of("/\\") != std::string::npos || info.file == "." || info.file == "..")
      throw Error("cannot read '" + jsonPath + "': textures[" + std::to_string(n) + "].file " + Quote(info.file) + " is not a file name beside it");
    auto& perSet = t.texels_[info.set];
    perSet.resize(size_t(t.file_.Coeffs()));
    if (!perSet[size_t(info.coefficient)].empty())
      throw Error("cannot read '" + jsonPath + "': textures[" + std::to_string(n) + "] names coefficient " + std::to_string(info.coefficient) +
                  " of set " + std::to_string(info.set) + " a second time");
    const std::string path = (dir / info.file).string();
    const auto& counts = sets[info.set].counts;
    const uint64_t most = uint64_t(counts[0]) * uint64_t(counts[1]) * uint64_t(counts[2]) * 8 + (uint64_t(1) << 16);
    const std::string bytes = ReadFileBytes(path, most);
    if (bytes.size() > most)
      throw Error("cannot read '" + path + "': larger than a texture of the grid's " + std::to_string(sets[info.set].count) + " probes");
    perSet[size_t(info.coefficient)] = ParseTexture(bytes, path, counts);
  }
  for (size_t s = 0; s < sets.size(); ++s) {
    auto& perSet = t.texels_[s];
    if (perSet.empty()) continue;
    for (int c = 0; c < t.file_.Coeffs(); ++c)
      if (perSet[size_t(c)].empty())
        throw Error("cannot read '" + jsonPath + "': no texture of coefficient " + std::to_string(c) + " for set " + std::to_string(s));
    // A says which probes are valid: it must say what the JSON says.
    for (int k = 0; k < sets[s].counts[2]; ++k)
      for (int j = 0; j < sets[s].counts[1]; ++j)
        for (int i = 0; i < sets[s].counts[0]; ++i)
          if (t.Valid(s, i, j, k) != t.file_.Probes()[t.file_.ProbeIndex(s, i, j, k)].valid)
            throw Error("cannot read '" + jsonPath + "': the textures of set " + std::to_string(s) + " mark probe (" + std::to_string(i) + ", " +
                        std::to_string(j) + ", " + std::to_string(k) + ") " + (t.Valid(s, i, j, k) ? "valid" : "invalid") + ", the JSON does not");
  }
  return t;
}

const float* ProbeTextures::Texel(size_t set, int coefficient, int i, int j, int k) const {
  if (!HasSet(set)) throw Error("set " + std::to_string(set) + " has no textures");
  (void)file_.ProbeIndex(set, i, j, k);  // throws outside the grid
  const auto& counts = file_.Sets()[set].counts;
  return texels_[set][size_t(coefficient)].data() + 4 * (size_t(i) + size_t(counts[0]) * (size_t(j) + size_t(counts[1]) * size_t(k)));
}

ShCoeffs ProbeTextures::Stored(size_t set, int i, int j, int k) const {
  ShCoeffs sh;
  sh.count = file_.Coeffs();
  for (int c = 0; c < sh.count; ++c) {
    const float* t = Texel(set, c, i, j, k);
    sh.c[c] = {t[0], t[1], t[2]};
  }
  return sh;
}

bool ProbeTextures::Valid(size_t set, int i, int j, int k) const { return Texel(set, 0, i, j, k)[3] == 1.0f; }

ShCoeffs ProbeTextures::Sample(size_t set, const Vec3& p) const {
  if (!HasSet(set)) throw Error("set " + std::to_string(set) + " has no textures");
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) throw Error("the sample point is not finite");
  const auto taps = GridTaps(file_.Sets()[set], p, [&](int i, int j, int k) { return Valid(set, i, j, k); });
  ShCoeffs stored;
  stored.count = file_.Coeffs();
  for (const GridTap& tap : taps) {
    if (tap.weight == 0) continue;
    for (int c = 0; c < stored.count; ++c) {
      const float* t = Texel(set, c, tap.i, tap.j, tap.k);
      for (int ch = 0; ch < 3; ++ch) stored.c[c][ch] += tap.weight * double(t[ch]);
    }
  }
  return ToRaw(stored, file_.Convention());
}

}  // namespace probebake::runtime

#include "probebake/formats/probe_textures.h"

#include <filesystem>

#include "probebake/formats/atomic_file.h"
#include "probebake/formats/ktx2.h"
#include "probebake/formats/texture.h"

namespace probebake {

std::vector<ProbeTextureFile> ProbeTextureFiles(const std::string& jsonPath, const std::vector<ProbeSet>& sets, int coeffs) {
  const std::filesystem::path p(jsonPath);
  std::vector<ProbeTextureFile> files;
  for (size_t s = 0; s < sets.size(); ++s) {
    if (sets[s].kind != ProbeSet::Kind::Grid) continue;
    const std::string setName = sets[s].name.empty() ? std::to_string(s) : sets[s].name;
    for (int i = 0; i < coeffs; ++i)
      files.push_back({s, i, (p.parent_path() / (p.stem().string() + "_" + setName + "_sh" + std::to_string(i) + ".ktx2")).string()});
  }
  return files;
}

void WriteProbeTextures(const std::vector<ProbeTextureFile>& files, const std::vector<ProbeSet>& sets, const ProbeBakeResult& result,
                        ShConvention convention) {
  for (const ProbeTextureFile& f : files) {
    const ProbeSet& set = sets[f.set];
    const auto& probes = result.sets[f.set];
    Texture t;
    t.format = PixelFormat::Rgba16f;
    t.width = set.counts[0];
    t.height = set.counts[1];
    t.depth = set.counts[2];
    t.levels.emplace_back();
    for (int k = 0; k < set.counts[2]; ++k) {
      Image slice(set.counts[0], set.counts[1]);
      for (int j = 0; j < set.counts[1]; ++j)
        for (int i = 0; i < set.counts[0]; ++i) {
          const BakedProbe& b = probes[size_t(i) + size_t(set.counts[0]) * (size_t(j) + size_t(set.counts[1]) * k)];
          const ShCoeffs stored = ToConvention(b.sh, convention);
          float* texel = slice.Texel(i, j);
          for (int c = 0; c < 3; ++c) texel[c] = float(stored.c[f.coefficient][c]);
          texel[3] = b.valid ? 1.0f : 0.0f;  // lets a shader weight invalid probes out as the runtime does
        }
      t.levels[0].push_back(std::move(slice));
    }
    t.metadata["probebake.probes"] = "coefficient " + std::to_string(f.coefficient) + " of set '" + set.name + "', convention " +
                                     ShConventionName(convention) + "; texel (i, j, k) = probe (i, j, k)";
    AtomicFile out(f.path);
    WriteKtx2(out.TempPath(), t);
    out.Commit();
  }
}

}  // namespace probebake

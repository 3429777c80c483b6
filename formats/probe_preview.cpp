#include "probebake/formats/probe_preview.h"

#include <algorithm>

#include "probebake/core/error.h"
#include "probebake/formats/texture_file.h"
#include "probebake/sh/coeffs.h"

namespace probebake {
namespace {

struct Cell {
  const BakedProbe* probe;
  int column, row;
};

}  // namespace

std::string WriteProbePreview(const std::string& path, const std::vector<ProbeSet>& sets, const ProbeBakeResult& result, int size) {
  // Lay out each set as a block of cells: a grid's middle y layer as nx × nz, a point list as a row.
  std::vector<Cell> cells;
  int width = 0, height = 0;
  for (size_t s = 0; s < sets.size(); ++s) {
    const ProbeSet& set = sets[s];
    int cols, rows;
    if (set.kind == ProbeSet::Kind::Grid) {
      cols = set.counts[0];
      rows = set.counts[2];
      const int j = set.counts[1] / 2;
      for (int k = 0; k < rows; ++k)
        for (int i = 0; i < cols; ++i)
          cells.push_back({&result.sets[s][size_t(i) + size_t(set.counts[0]) * (size_t(j) + size_t(set.counts[1]) * k)], i, height + k});
    } else {
      cols = int(set.Count());
      rows = 1;
      for (int i = 0; i < cols; ++i) cells.push_back({&result.sets[s][i], i, height});
    }
    width = std::max(width, cols);
    height += rows + (s + 1 < sets.size() ? 1 : 0);  // a blank row between sets
  }
  if (size_t(width) * size * size_t(height) * size > (size_t(1) << 26))
    throw Error("cannot write '" + path + "': the preview would exceed 64 megapixels");
  // Exposure: the 90th percentile of the probes' upward irradiance maps to 0.7, so a bright lamp
  // does not wash the picture out (the files hold the true values).
  std::vector<double> up;
  for (const Cell& c : cells) {
    const ShRgb v = EvaluateSh(RadianceToIrradiance(c.probe->sh), {0, 1, 0});
    up.push_back(std::max(0.0, 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]) / kPi);
  }
  std::sort(up.begin(), up.end());
  const double p90 = up.empty() ? 1.0 : up[std::min(up.size() - 1, up.size() * 9 / 10)];
  const double exposure = p90 > 0 ? 0.7 / p90 : 1.0;
  Image image(width * size, height * size);
  for (size_t t = 0; t < image.TexelCount(); ++t) image.Data()[4 * t + 3] = 0.0f;
  for (const Cell& c : cells) {
    const ShCoeffs e = RadianceToIrradiance(c.probe->sh);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        // Seen from above: image right is +X, image down is +Z.
        const double a = 2.0 * (x + 0.5) / size - 1.0, b = 2.0 * (y + 0.5) / size - 1.0, r2 = a * a + b * b;
        if (r2 > 0.9) continue;
        const Vec3 n{a, std::sqrt(std::max(0.0, 1.0 - r2)), b};
        const ShRgb v = EvaluateSh(e, n);
        float* t = image.Texel(c.column * size + x, c.row * size + y);
        const bool cross = !c.probe->valid && (std::abs(a - b) < 0.08 || std::abs(a + b) < 0.08);
        for (int ch = 0; ch < 3; ++ch) t[ch] = cross ? (ch == 0 ? 1.0f : 0.0f) : float(std::max(0.0, exposure * v[ch] / kPi));
        t[3] = 1.0f;
      }
  }
  ImageWriteOptions options;
  options.alpha = true;
  WriteTextureFile(path, SingleImageTexture(std::move(image)), options);
  return path;
}

}  // namespace probebake

// The texel-hierarchy convolution (lib/prefilter/lobe_convolution.h) converges to the exact sum
// over every texel as its tolerance goes to 0, for every lobe and for a face edge that is not a
// power of two (uneven quadrants).
#include <gtest/gtest.h>

#include <cstdio>

#include "probebake/formats/env_map_file.h"
#include "probebake/image/sanitize.h"
#include "probebake/prefilter/chain_error.h"
#include "probebake/prefilter/lobe_convolution.h"
#include "probebake/prefilter/prefilter.h"
#include "probebake/resample/resample.h"
#include "test_support.h"

namespace probebake {
namespace {

TEST(LobeConvolution, ConvergesToTheExactSumAsTheToleranceShrinks) {
  const EnvMap base = Resample(testing::ReadSanitizedMap(testing::SourcePath("examples/courtyard.exr")), Layout::Cube, 24,
                               24);  // quadrants of 12, 6, 3, then 2 and 1
  const CubeTexelTree tree(base);
  for (LobeModel model : {LobeModel::Ggx, LobeModel::Phong, LobeModel::BlinnPhong}) {
    PrefilterOptions o;
    o.model = model;
    const auto reference = PrefilterChainReference(base, o);  // 3 levels: 24², 12², 6²
    ASSERT_EQ(reference.size(), 3u);
    for (size_t k = 1; k < reference.size(); ++k) {
      const double alpha = GgxAlpha(LevelRoughness(int(k), 3));
      const int size = reference[k].Width();
      const double loose = RelativeRmsDifference(tree.Convolve(model, alpha, size, 0.05), reference[k]);
      const double tight = RelativeRmsDifference(tree.Convolve(model, alpha, size, 1e-6), reference[k]);
      std::printf("[figure] %s level %zu: relative RMS %.2e at tolerance 0.05, %.2e at 1e-6\n", LobeModelName(model), k, loose, tight);
      // Float storage of the nodes and the output; but Phong at r = 1 (exponent 0) is a step at the
      // horizon, where texel centres on the horizon itself (n·d = 0 but for rounding) fall either way.
      const bool step = model == LobeModel::Phong && k == 2;
      EXPECT_LT(tight, step ? 1e-3 : 1e-5) << LobeModelName(model) << " level " << k;
      EXPECT_LT(tight, loose) << LobeModelName(model) << " level " << k;
      EXPECT_LT(loose, 0.05) << LobeModelName(model) << " level " << k;
    }
  }
}

}  // namespace
}  // namespace probebake

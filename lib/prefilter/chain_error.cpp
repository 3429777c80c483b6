#include "probebake/prefilter/chain_error.h"

#include <cmath>

#include "probebake/core/error.h"
#include "probebake/prefilter/prefilter.h"

namespace probebake {

double RelativeRmsDifference(const EnvMap& got, const EnvMap& want, int referenceStride) {
  PROBEBAKE_CHECK(got.layout == want.layout && got.Width() == want.Width() && got.Height() == want.Height() && got.FaceCount() == want.FaceCount(),
                  "relative RMS: the maps differ in shape");
  const SolidAngleTable omega(want.layout, want.Width(), want.Height());
  double num = 0, den = 0;
  for (int f = 0; f < want.FaceCount(); ++f)
    for (int j = 0; j < want.Height(); ++j)
      for (int i = 0; i < want.Width(); ++i) {
        if (!OnReferenceGrid(want.Width(), referenceStride, i, j)) continue;
        const float *a = got.faces[f].Texel(i, j), *b = want.faces[f].Texel(i, j);
        const double w = omega.At(f, i, j);
        for (int c = 0; c < 3; ++c) {
          num += w * (double(a[c]) - b[c]) * (double(a[c]) - b[c]);
          den += w * double(b[c]) * b[c];
        }
      }
  return den > 0 ? std::sqrt(num / den) : (num > 0 ? INFINITY : 0.0);
}

}  // namespace probebake

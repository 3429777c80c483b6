#include "formats/half_float.h"

#include <Imath/half.h>
#include <immintrin.h>

namespace probebake {
namespace {

__attribute__((target("f16c"))) void FloatsToHalvesF16c(const float* in, size_t count, uint16_t* out) {
  size_t k = 0;
  for (; k + 8 <= count; k += 8)
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), _mm256_cvtps_ph(_mm256_loadu_ps(in + k), _MM_FROUND_TO_NEAREST_INT));
  for (; k < count; ++k) out[k] = Imath::half(in[k]).bits();
}

}  // namespace

bool HalvesUseF16c() {
  static const bool has = __builtin_cpu_supports("f16c");
  return has;
}

void FloatsToHalves(const float* in, size_t count, uint16_t* out) {
  if (HalvesUseF16c()) return FloatsToHalvesF16c(in, count, out);
  for (size_t k = 0; k < count; ++k) out[k] = Imath::half(in[k]).bits();
}

}  // namespace probebake

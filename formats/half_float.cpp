#include "formats/half_float.h"

#include <Imath/half.h>
#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace probebake {
namespace {

__attribute__((target("f16c"))) void FloatsToHalvesF16c(const float* in, size_t count, uint16_t* out) {
  size_t k = 0;
  for (; k + 8 <= count; k += 8)
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), _mm256_cvtps_ph(_mm256_loadu_ps(in + k), _MM_FROUND_TO_NEAREST_INT));
  for (; k < count; ++k) out[k] = Imath::half(in[k]).bits();
}

std::atomic<size_t> gHalfClamped{0};

}  // namespace

bool HalvesUseF16c() {
  static const bool has = __builtin_cpu_supports("f16c");
  return has;
}

void FloatsToHalves(const float* in, size_t count, uint16_t* out) {
  if (HalvesUseF16c()) return FloatsToHalvesF16c(in, count, out);
  for (size_t k = 0; k < count; ++k) out[k] = Imath::half(in[k]).bits();
}

void FloatsToHalvesClamped(const float* in, size_t count, uint16_t* out) {
  float chunk[1024];
  size_t clamped = 0;
  for (size_t done = 0; done < count;) {
    const size_t n = std::min<size_t>(1024, count - done);
    for (size_t k = 0; k < n; ++k) {
      const float v = in[done + k];
      const bool over = std::isfinite(v) && std::abs(v) > kHalfMax;
      clamped += over;
      chunk[k] = over ? std::copysign(kHalfMax, v) : v;
    }
    FloatsToHalves(chunk, n, out + done);
    done += n;
  }
  if (clamped) gHalfClamped += clamped;
}

size_t TakeHalfClampCount() { return gHalfClamped.exchange(0); }

}  // namespace probebake

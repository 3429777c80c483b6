#include "probebake/formats/half_float.h"

#include <Imath/half.h>
#include <cpuid.h>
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

// CPUID rather than __builtin_cpu_supports("f16c"), which clang 14 does not know: F16C (leaf 1,
// ECX bit 29) and the OS saving the YMM registers it uses (OSXSAVE, bit 27, and XCR0 bits 1-2).
static bool CpuHasF16c() {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return false;
  if (!(ecx & (1u << 29)) || !(ecx & (1u << 27))) return false;
  unsigned xcr0_low = 0, xcr0_high = 0;
  __asm__("xgetbv" : "=a"(xcr0_low), "=d"(xcr0_high) : "c"(0));
  return (xcr0_low & 0x6) == 0x6;
}

bool HalvesUseF16c() {
  static const bool has = CpuHasF16c();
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

#pragma once
// float → IEEE 754 half, rounded to nearest even, exactly as Imath::half converts, for the
// texture writers. Where the CPU has F16C (the x86-64 baseline does not, so it is chosen at run
// time) eight values convert per instruction; converting a 256² cube took 2.4 ms through Imath,
// a third of writing its KTX2. Both paths give the same bits for every non-NaN float
// (tests/formats/half_float_test.cpp); NaN stays NaN (inputs are sanitised before writing).
#include <cstddef>
#include <cstdint>

namespace probebake {

void FloatsToHalves(const float* in, size_t count, uint16_t* out);

// What every half-float writer (EXR half, RGBA16F / RG16F KTX2 and DDS) stores: as FloatsToHalves,
// but a finite value beyond the largest half (65504) is stored as ±65504 instead of Inf, and
// counted. The count is process-wide, for the command's one warning (TakeHalfClampCount).
constexpr float kHalfMax = 65504.0f;
void FloatsToHalvesClamped(const float* in, size_t count, uint16_t* out);
size_t TakeHalfClampCount();  // values clamped since the last call
bool HalvesUseF16c();         // whether this CPU takes the F16C path

}  // namespace probebake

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
bool HalvesUseF16c();  // whether this CPU takes the F16C path

}  // namespace probebake

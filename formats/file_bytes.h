#pragma once
// Whole-file reads (the size checks before decoding are in formats/input_limits.h).
#include <cstdint>
#include <string>
#include <vector>

namespace probebake {

std::vector<uint8_t> ReadFileBytes(const std::string& path);

}  // namespace probebake

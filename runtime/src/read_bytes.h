#pragma once
// Reads a whole file, refusing one larger than `maxBytes` before reading it.
#include <cstdint>
#include <string>

namespace probebake::runtime {

std::string ReadFileBytes(const std::string& path, uint64_t maxBytes);

}  // namespace probebake::runtime

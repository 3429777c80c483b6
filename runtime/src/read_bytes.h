#pragma once
// Reads a file, but no more than maxBytes + 1 bytes of it: a caller that finds more than maxBytes
// knows the file is too large without having read (or allocated) all of it.
#include <cstdint>
#include <string>

namespace probebake::runtime {

std::string ReadFileBytes(const std::string& path, uint64_t maxBytes);

}  // namespace probebake::runtime

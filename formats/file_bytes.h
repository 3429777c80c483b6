#pragma once
// Whole-file reads and the up-front size check that keeps a hostile header from making us
// allocate more than the machine has.
#include <cstdint>
#include <string>
#include <vector>

namespace probebake {

std::vector<uint8_t> ReadFileBytes(const std::string& path);

// Throws "cannot read 'PATH': decoded image would need N GiB (W×H×faces×levels), more than the
// M GiB this machine has" before anything is allocated.
void CheckDecodedSize(const std::string& path, uint64_t width, uint64_t height, uint64_t images);

}  // namespace probebake

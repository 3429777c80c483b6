#pragma once
// DDS with the DX10 extended header, uncompressed, written and read by hand (OIIO 2.4 reads
// only 8-bit legacy DDS). Cubes set both DDSCAPS2_CUBEMAP with all six face bits and the DX10
// TEXTURECUBE flag, arraySize = number of cubes (1); data is face-major, each face followed by
// its mips, rows top to bottom. Metadata goes to a JSON sidecar elsewhere: DDS has no place for it.
// Checked by ../shared/tools/texcheck/dds_check.mjs and the npm package parse-dds.
#include <string>

#include "probebake/formats/texture.h"

namespace probebake {

void WriteDds(const std::string& path, const Texture& texture);
Texture ReadDds(const std::string& path);
bool LooksLikeDds(const std::string& path);

}  // namespace probebake

#pragma once
// KTX 2.0 (Khronos), uncompressed, written and read by hand: Debian 12 has no libktx.
// What we write: 80-byte header, one 24-byte index entry per level (entry 0 = largest), the
// Data Format Descriptor KTX-Software's vk2dfd gives for the format, key/value data sorted by
// key (KTXorientation "rd", KTXwriter, then ours), and the levels stored smallest first, each
// aligned to lcm(texel size, 4). Inside a level: face → row → texel ("rd": rows top to bottom).
// Checked by ../shared/tools/texcheck/ktx2_check.mjs and the npm package ktx-parse.
#include <string>

#include "probebake/formats/texture.h"

namespace probebake {

void WriteKtx2(const std::string& path, const Texture& texture);
Texture ReadKtx2(const std::string& path);
bool LooksLikeKtx2(const std::string& path);  // by the 12-byte identifier

}  // namespace probebake

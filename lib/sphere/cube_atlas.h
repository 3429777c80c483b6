#pragma once
// Cube atlases: one image holding all six faces, CONVENTIONS.md "Atlases" (as cmft and AMD
// CubeMapGen lay them out). Cell = one face, each face in its stored orientation unless noted.
//   hcross 4×3: row 0 ". +Y . .", row 1 "−X +Z +X −Z", row 2 ". −Y . ."
//   vcross 3×4: rows 0–2 as hcross without its last column, row 3 ". −Z ." rotated 180°
//   hstrip 6×1, vstrip 1×6: faces in index order (+X −X +Y −Y +Z −Z)
#include <array>
#include <optional>

#include "probebake/image/image.h"

namespace probebake {

enum class CubeAtlas : uint8_t { HCross, VCross, HStrip, VStrip };

using CubeFaces = std::array<Image, 6>;

// Recognises an atlas from its aspect ratio (4:3, 3:4, 6:1, 1:6 with whole square cells).
std::optional<CubeAtlas> RecogniseCubeAtlas(int width, int height);
// Cells of the atlas as (columns, rows).
void CubeAtlasCells(CubeAtlas atlas, int& columns, int& rows);

CubeFaces UnpackCubeAtlas(const Image& atlas, CubeAtlas kind);
// Cells without a face are black with alpha 0.
Image PackCubeAtlas(const CubeFaces& faces, CubeAtlas kind);

}  // namespace probebake

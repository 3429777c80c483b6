#include "probebake/sphere/cube_atlas.h"

#include "probebake/core/error.h"

namespace probebake {
namespace {

struct Cell {
  int column, row;
  bool rotate180;
};

// Where face f (index order +X −X +Y −Y +Z −Z) sits in each atlas.
Cell FaceCell(CubeAtlas kind, int face) {
  static const Cell kHCross[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {3, 1, false}};
  static const Cell kVCross[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false}, {1, 2, false}, {1, 1, false}, {1, 3, true}};
  switch (kind) {
    case CubeAtlas::HCross: return kHCross[face];
    case CubeAtlas::VCross: return kVCross[face];
    case CubeAtlas::HStrip: return {face, 0, false};
    case CubeAtlas::VStrip: return {0, face, false};
  }
  return {0, 0, false};
}

}  // namespace

void CubeAtlasCells(CubeAtlas atlas, int& columns, int& rows) {
  // {columns, rows} in CubeAtlas order: HCross, VCross, HStrip, VStrip.
  static constexpr int kCells[4][2] = {{4, 3}, {3, 4}, {6, 1}, {1, 6}};
  static_assert(int(CubeAtlas::VStrip) == 3);
  columns = kCells[int(atlas)][0];
  rows = kCells[int(atlas)][1];
}

std::optional<CubeAtlas> RecogniseCubeAtlas(int width, int height) {
  for (CubeAtlas kind : {CubeAtlas::HCross, CubeAtlas::VCross, CubeAtlas::HStrip, CubeAtlas::VStrip}) {
    int c, r;
    CubeAtlasCells(kind, c, r);
    if (width % c == 0 && height % r == 0 && width / c == height / r && width / c > 0) return kind;
  }
  return std::nullopt;
}

CubeFaces UnpackCubeAtlas(const Image& atlas, CubeAtlas kind) {
  int c, r;
  CubeAtlasCells(kind, c, r);
  const int n = atlas.Width() / c;
  PROBEBAKE_CHECK(n > 0 && atlas.Width() == n * c && atlas.Height() == n * r,
                  "image is " + std::to_string(atlas.Width()) + "x" + std::to_string(atlas.Height()) + ", not a cube atlas of square cells");
  CubeFaces faces;
  for (int f = 0; f < 6; ++f) {
    const Cell cell = FaceCell(kind, f);
    faces[f] = atlas.Crop(cell.column * n, cell.row * n, n, n, cell.rotate180);
  }
  return faces;
}

Image PackCubeAtlas(const CubeFaces& faces, CubeAtlas kind) {
  int c, r;
  CubeAtlasCells(kind, c, r);
  const int n = faces[0].Width();
  Image atlas(n * c, n * r);
  for (size_t i = 3; i < atlas.TexelCount() * 4; i += 4) atlas.Data()[i] = 0.0f;
  for (int f = 0; f < 6; ++f) {
    const Cell cell = FaceCell(kind, f);
    atlas.Paste(faces[f], cell.column * n, cell.row * n, cell.rotate180);
  }
  return atlas;
}

}  // namespace probebake

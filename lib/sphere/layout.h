#pragma once
// The sphere layouts and the table of their traits: what every algorithm asks of a layout (its
// names, faces, shape, whether it is a disc) and its four mappings, so that a new layout is one
// file of formulas (latlong.h, cube.h, ...) and one row in layout.cpp's table.
#include <cstdint>
#include <optional>
#include <string>

#include "probebake/core/math.h"

namespace probebake {

enum class Layout : uint8_t { LatLong, MirrorBall, Angular, Octahedral, Cube };

// A point of a map in continuous pixel coordinates: texel (i, j) of `face` covers
// [i, i+1) × [j, j+1), its centre is at (i + 0.5, j + 0.5), row 0 is the top of the stored image.
struct TexelPoint {
  int face = 0;
  double x = 0, y = 0;
};

struct LayoutTraits {  // NOLINT(clang-analyzer-optin.performance.Padding): one row a layout, fields in reading order
  Layout layout;
  const char* name;        // "latlong", ...: what flags and messages say
  const char* aliases[2];  // other spellings ParseLayout accepts (nullptr: none)
  int faces;               // images per map: 6 for the cube (index order +X −X +Y −Y +Z −Z), else 1
  int aspect;              // width = aspect × height for a map of the natural shape (lat-long 2:1)
  bool square;             // width must equal height (every layout but lat-long)
  bool disc;               // a disc in a square: texels whose centre lies outside are not part of the map
  bool wrapsAround;        // the left and right columns are neighbours (lat-long's seam)
  bool straightEdges;      // texel edges are great-circle arcs (gnomonic: cube, octahedral)
  bool rowSolidAngle;      // a texel's solid angle depends on its row only
  bool scaleFreeLookup;    // `toTexel` accepts a direction of any length
  bool unitRays;           // `toRay` returns unit vectors (the cube returns the point on its face)
  // Texel point → direction, of unit length when `unitRays`.
  Vec3 (*toRay)(int width, int height, const TexelPoint& p);
  TexelPoint (*toTexel)(int width, int height, const Vec3& d);
  double (*texelSolidAngle)(int width, int height, int i, int j);  // exact; the same on every face
  double (*jacobian)(int width, int height, const TexelPoint& p);  // dω per unit pixel area
  // A disc layout's G(r²) of sphere/disc.h (the exact solid angle of any polygon); else nullptr.
  double (*discPotential)(double r2);
};

// Every layout's traits, indexed by the enum (layout.cpp).
extern const LayoutTraits kLayoutTraits[];
extern const int kLayoutCount;
inline const LayoutTraits& Traits(Layout layout) { return kLayoutTraits[int(layout)]; }

inline const char* LayoutName(Layout layout) { return Traits(layout).name; }  // "latlong", "mirrorball", ...
std::optional<Layout> ParseLayout(const std::string& name);                   // a name or an alias
inline bool IsDiscLayout(Layout layout) { return Traits(layout).disc; }       // mirror ball and angular map
// Whether DirectionToTexelPoint of this layout accepts a direction of any length.
inline bool IsScaleFreeLookup(Layout layout) { return Traits(layout).scaleFreeLookup; }
// The width and height of a map of the layout whose height (or cube face edge) is `size`.
inline void LayoutDimensions(Layout layout, int size, int& width, int& height) {
  width = Traits(layout).aspect * size;
  height = size;
}

}  // namespace probebake

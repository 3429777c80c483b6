#pragma once
// Analytic test scenes built in code: quads and boxes with a material each.
#include "probebake/scene/scene.h"

namespace probebake::testing {

// A material with the given albedo and emission; returns its index.
int AddMaterial(Scene& scene, const Vec3& albedo, const Vec3& emission = {0, 0, 0}, bool doubleSided = false);
// A quad a, b, c, d (counter-clockwise seen from its front), UVs (0,0) (1,0) (1,1) (0,1).
void AddQuad(Scene& scene, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int material);
// An axis-aligned box; `inward` puts the front faces inside (a room), else outside (an object).
void AddBox(Scene& scene, const Vec3& lo, const Vec3& hi, int material, bool inward);

}  // namespace probebake::testing

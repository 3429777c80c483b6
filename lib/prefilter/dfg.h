#pragma once
// The split-sum DFG table (Karis 2013): for n·v and perceptual roughness r, the scale A and bias B
// of F0 in ∫ f_spec (n·l) dω = F0·A + B, with GGX D, Schlick's Fresnel and the height-correlated
// Smith visibility V (as Filament and the glTF sample viewer use):
//   A = ∫ D V (1 − (1 − v·h)^5) (n·l) dω,   B = ∫ D V (1 − v·h)^5 (n·l) dω.
// By GGX importance sampling of h with a Hammersley set.
#include "probebake/core/math.h"

namespace probebake {

Vec2 DfgTerms(double nv, double roughness, int samples);

// V of the height-correlated Smith term for GGX: 0.5 / (n·l √(n·v²(1 − α²) + α²) + n·v √(n·l²(1 − α²) + α²)).
double SmithVisibility(double nv, double nl, double alpha);

}  // namespace probebake

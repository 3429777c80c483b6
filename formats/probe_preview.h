#pragma once
// A picture of a bake for a person: every probe of the middle layer (along +Y) of each grid, and
// every probe of a point list in a row, drawn as a small sphere seen from above (+Y) and shaded
// with the irradiance its coefficients give, E(n)/π (the radiance of a white Lambertian ball).
// Invalid probes are crossed out. Exposed so that the 90th percentile of the upward irradiance
// is 0.7. Written like any image (PNG is sRGB-encoded, alpha outside).
#include <string>
#include <vector>

#include "probebake/transport/probe_bake.h"

namespace probebake {

// Returns the path written.
std::string WriteProbePreview(const std::string& path, const std::vector<ProbeSet>& sets, const ProbeBakeResult& result, int sphereSize = 48);

}  // namespace probebake

#pragma once
// Which meshes put probes inside geometry (issue 12). A probe whose rays hit back faces more often
// than the threshold is invalid; when more than half of its back-face hits come from one mesh as
// one node places it (BakedProbe::backFaceSource), that mesh is named, with the fixes a user can
// make: the usual cause is a single-sided shell around the probes (a sky cylinder, a backdrop),
// which absorbs from behind and hides the sky.
#include <string>
#include <vector>

#include "probebake/transport/probe_bake.h"
#include "probebake/scene/scene.h"

namespace probebake {

struct InsideGeometryCulprit {
  int32_t index = -1;     // into the scene's sources
  TriangleSource source;  // its names (empty when not known)
  size_t probes = 0;      // invalid probes with most of their back-face hits on it
};

// The culprits of the invalid probes of `result`, most probes first (then by source index).
// `sources` are the scene's (Scene::sources), or those the part files name.
std::vector<InsideGeometryCulprit> InsideGeometryCulprits(const ProbeBakeResult& result, const std::vector<TriangleSource>& sources);

// "mesh 'SkyCylinder' (3), placed by node 'Sky' (7)"
std::string SourceText(const TriangleSource& source);

// One line naming the culprit, how many of the `invalid` probes it holds, and the fix:
// --exclude its node's name (else its mesh's), or --double-sided.
std::string CulpritWarning(const InsideGeometryCulprit& culprit, size_t invalid);

}  // namespace probebake

// Naming the meshes that put probes inside geometry (issue 12): the majority vote over a probe's
// back-face hits, the tally over invalid probes, and the warning's wording for named and unnamed
// meshes.
#include <gtest/gtest.h>

#include "probebake/transport/integrator.h"
#include "probebake/formats/inside_geometry.h"

namespace probebake {
namespace {

std::vector<ProbeRayResult> Hits(std::initializer_list<int32_t> backFaceSources, int frontHits) {
  std::vector<ProbeRayResult> out(static_cast<size_t>(frontHits));
  for (int32_t s : backFaceSources) {
    ProbeRayResult r;
    r.backFace = true;
    r.backFaceSource = s;
    out.push_back(r);
  }
  return out;
}

TEST(InsideGeometry, AProbesCulpritHoldsMoreThanHalfOfItsBackFaceHits) {
  EXPECT_EQ(MajorityBackFaceSource(Hits({2, 2, 1}, 10)), 2) << "front hits do not vote";
  EXPECT_EQ(MajorityBackFaceSource(Hits({1, 2, 2, 1}, 0)), -1) << "half is not a majority";
  EXPECT_EQ(MajorityBackFaceSource(Hits({3, 1, 2, 3, 3}, 0)), 3);
  EXPECT_EQ(MajorityBackFaceSource(Hits({}, 5)), -1) << "no back face";
  EXPECT_EQ(MajorityBackFaceSource(Hits({-1, -1, 4}, 0)), -1) << "unknown sources name nothing";
}

TEST(InsideGeometry, CulpritsAreTalliedOverInvalidProbesMostFirstAndNamedWithTheirFix) {
  ProbeBakeResult result;
  auto probe = [](bool valid, int32_t source) {
    BakedProbe p;
    p.valid = valid;
    p.backFaceSource = source;
    return p;
  };
  result.sets = {{probe(false, 1), probe(false, 0), probe(true, 0), probe(false, 1)}, {probe(false, 1), probe(false, -1)}};
  const std::vector<TriangleSource> sources = {{"", "", 4, 9}, {"SkyCylinder", "Sky", 0, 3}};
  const auto culprits = InsideGeometryCulprits(result, sources);
  ASSERT_EQ(culprits.size(), 2u);
  EXPECT_EQ(culprits[0].index, 1);
  EXPECT_EQ(culprits[0].probes, 3u);
  EXPECT_EQ(culprits[1].probes, 1u) << "the valid probe on source 0 is not counted";
  EXPECT_EQ(CulpritWarning(culprits[0], 5),
            "3 of the 5 probes inside geometry have most (over half) of their back-face hits on mesh 'SkyCylinder' (0), placed by node "
            "'Sky' (3): if it is a single-sided surface around them (a sky dome, a backdrop), leave it out with --exclude Sky (the "
            "description's \"exclude\"), or make every surface double-sided with --double-sided");
  const std::string unnamed = CulpritWarning(culprits[1], 5);
  EXPECT_NE(unnamed.find("on mesh 4, placed by node 9: "), std::string::npos) << unnamed;
  EXPECT_NE(unnamed.find("leave it out by giving its node a name and --exclude that name"), std::string::npos) << unnamed;
  // A mesh-only name is the one to exclude; a source no part named is still counted.
  EXPECT_NE(CulpritWarning({0, {"Dome", "", 2, 5}, 1}, 1).find("--exclude Dome "), std::string::npos);
  EXPECT_EQ(InsideGeometryCulprits(result, {}).size(), 2u);
  EXPECT_NE(CulpritWarning(InsideGeometryCulprits(result, {})[0], 5).find("on an unnamed mesh"), std::string::npos);
}

}  // namespace
}  // namespace probebake

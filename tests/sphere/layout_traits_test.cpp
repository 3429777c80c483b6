// The layout traits table (sphere/layout.h) against what each layout's own formulas do: a row that
// claims a property its mappings do not have fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "probebake/core/error.h"
#include "probebake/sphere/env_map.h"
#include "probebake/sphere/layout.h"

namespace probebake {
namespace {

constexpr Layout kAll[] = {Layout::LatLong, Layout::MirrorBall, Layout::Angular, Layout::Octahedral, Layout::Cube};

TEST(LayoutTraits, RowsAreInEnumOrderAndEveryLayoutHasOne) {
  ASSERT_EQ(kLayoutCount, int(std::size(kAll)));
  for (Layout l : kAll) EXPECT_EQ(Traits(l).layout, l) << LayoutName(l);
}

TEST(LayoutTraits, NamesAndAliasesParseBackToTheirLayout) {
  for (Layout l : kAll) {
    EXPECT_EQ(ParseLayout(Traits(l).name), l);
    for (const char* alias : Traits(l).aliases)
      if (alias) {
        EXPECT_EQ(ParseLayout(alias), l) << alias;
      }
  }
  EXPECT_EQ(ParseLayout("equirect"), Layout::LatLong);
  EXPECT_FALSE(ParseLayout("hcross"));  // a storage of formats/, not a layout
  EXPECT_FALSE(ParseLayout(""));
}

TEST(LayoutTraits, ShapeAndFacesAreWhatMakeEnvMapBuilds) {
  for (Layout l : kAll) {
    const LayoutTraits& t = Traits(l);
    int w, h;
    LayoutDimensions(l, 8, w, h);
    EXPECT_EQ(h, 8);
    EXPECT_EQ(w, t.aspect * 8);
    EXPECT_EQ(t.square, t.aspect == 1) << t.name;
    const EnvMap map = MakeEnvMap(l, w, h);
    EXPECT_EQ(map.FaceCount(), t.faces) << t.name;
    if (t.square) {
      EXPECT_THROW(MakeEnvMap(l, 8, 4), Error) << t.name;
    }
  }
}

TEST(LayoutTraits, MappingFlagsHoldAtRandomPoints) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Layout l : kAll) {
    const LayoutTraits& t = Traits(l);
    int w, h;
    LayoutDimensions(l, 16, w, h);
    for (int k = 0; k < 200; ++k) {
      const TexelPoint p{int(unit(rng) * t.faces) % t.faces, 0.05 + 0.9 * unit(rng) * w, 0.05 + 0.9 * unit(rng) * h};
      if (t.disc && std::hypot(2.0 * p.x / w - 1.0, 2.0 * p.y / h - 1.0) > 0.95) continue;
      const Vec3 ray = t.toRay(w, h, p);
      if (t.unitRays) {
        EXPECT_NEAR(glm::length(ray), 1.0, 1e-12) << t.name;
      }
      const Vec3 d = glm::normalize(ray);
      const TexelPoint back = t.toTexel(w, h, d);
      EXPECT_EQ(back.face, p.face) << t.name;
      EXPECT_NEAR(back.x, p.x, 1e-6) << t.name;
      EXPECT_NEAR(back.y, p.y, 1e-6) << t.name;
      if (t.scaleFreeLookup) {
        const TexelPoint scaled = t.toTexel(w, h, 3.5 * d);
        EXPECT_NEAR(scaled.x, back.x, 1e-9) << t.name;
        EXPECT_NEAR(scaled.y, back.y, 1e-9) << t.name;
      }
    }
  }
}

TEST(LayoutTraits, SolidAngleFlagsAndDiscsHold) {
  for (Layout l : kAll) {
    const LayoutTraits& t = Traits(l);
    int w, h;
    LayoutDimensions(l, 8, w, h);
    double total = 0.0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const double omega = t.texelSolidAngle(w, h, i, j);
        total += t.faces * omega;
        if (t.rowSolidAngle) {
          EXPECT_EQ(omega, t.texelSolidAngle(w, h, 0, j)) << t.name;
        }
      }
    EXPECT_NEAR(total, 4.0 * kPi, 1e-9) << t.name;
    // A disc's corner texel lies outside the disc; no other layout has texels outside its domain.
    EXPECT_EQ(TexelInDomain(l, w, h, 0, 0), !t.disc) << t.name;
    EXPECT_EQ(t.discPotential != nullptr, t.disc) << t.name;
  }
}

}  // namespace
}  // namespace probebake

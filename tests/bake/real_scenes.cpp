#include "real_scenes.h"

#include "probebake/core/random.h"
#include "scene_builders.h"

namespace probebake::testing {
namespace {

Vec3 Tinted(Rng& rng, double lo, double hi) {
  const double a = lo + (hi - lo) * rng.Uniform();
  return {a * (0.9 + 0.2 * rng.Uniform()), a * (0.9 + 0.2 * rng.Uniform()), a * (0.9 + 0.2 * rng.Uniform())};
}

// A horizontal rectangle at height y split into nx × nz quads, facing up.
void AddGround(Scene& scene, double x0, double x1, double z0, double z1, double y, int nx, int nz, int material) {
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      const double a = x0 + (x1 - x0) * i / nx, b = x0 + (x1 - x0) * (i + 1) / nx;
      const double c = z0 + (z1 - z0) * k / nz, d = z0 + (z1 - z0) * (k + 1) / nz;
      AddQuad(scene, {a, y, d}, {b, y, d}, {b, y, c}, {a, y, c}, material);
    }
}

}  // namespace

Scene CityBlock() {
  Scene scene;
  Rng rng(0xc17ull);
  AddGround(scene, -80, 80, -80, 80, 0.0, 32, 32, AddMaterial(scene, {0.12, 0.12, 0.13}));
  // A 7 × 7 lattice of 22 m plots; the middle 3 × 3 is a square, and four more plots are open.
  auto open = [](int i, int k) {
    return (i >= 2 && i <= 4 && k >= 2 && k <= 4) || (i == 0 && k == 6) || (i == 6 && k == 0) || (i == 5 && k == 6) || (i == 1 && k == 0);
  };
  for (int i = 0; i < 7; ++i)
    for (int k = 0; k < 7; ++k) {
      if (open(i, k)) continue;
      const double cx = -66 + 22.0 * i, cz = -66 + 22.0 * k;
      double wx = 6 + 8 * rng.Uniform(), wz = 6 + 8 * rng.Uniform();
      double y = 0.0;
      const double height = 3 + 21 * rng.Uniform() * rng.Uniform();
      const int blocks = 1 + int(rng.Uniform() * 3);
      const double ox = (rng.Uniform() - 0.5) * (16 - wx), oz = (rng.Uniform() - 0.5) * (16 - wz);
      for (int b = 0; b < blocks; ++b) {
        const double h = b + 1 == blocks ? height - y : (height - y) * (0.3 + 0.4 * rng.Uniform());
        AddBox(scene, {cx + ox - wx / 2, y, cz + oz - wz / 2}, {cx + ox + wx / 2, y + h, cz + oz + wz / 2},
               AddMaterial(scene, Tinted(rng, 0.15, 0.7)), false);
        y += h;
        wx *= 0.6 + 0.3 * rng.Uniform();
        wz *= 0.6 + 0.3 * rng.Uniform();
      }
      // A low annexe beside most buildings.
      if (rng.Uniform() < 0.7) {
        const double ax = cx + ox + (rng.Uniform() < 0.5 ? -1 : 1) * (wx / 2 + 1.5), az = cz + oz;
        AddBox(scene, {ax - 1.5, 0, az - 2}, {ax + 1.5, 2.5 + 2 * rng.Uniform(), az + 2}, AddMaterial(scene, Tinted(rng, 0.2, 0.6)), false);
      }
    }
  return scene;
}

std::vector<Vec3> CityProbes() { return {{0, 1.5, 0}, {12, 6, -10}, {-20, 2, 18}, {0.5, 1.5, -33}, {-33, 3, 0.5}, {25, 10, 25}}; }

Scene WindowedFlat() {
  Scene scene;
  Rng rng(0xf1a7ull);
  const int plaster = AddMaterial(scene, {0.75, 0.72, 0.68}), floor = AddMaterial(scene, {0.35, 0.25, 0.18});
  const int ground = AddMaterial(scene, {0.2, 0.22, 0.15}), neighbour = AddMaterial(scene, {0.45, 0.4, 0.38});
  const double t = 0.2, h = 2.8;
  AddGround(scene, -40, 40, -40, 40, -0.01, 8, 8, ground);
  AddBox(scene, {-t, -t, -t}, {7 + t, 0, 5 + t}, floor, false);       // floor slab
  AddBox(scene, {-t, h, -t}, {7 + t, h + t, 5 + t}, plaster, false);  // ceiling slab
  AddBox(scene, {-t, 0, -t}, {7 + t, h, 0}, plaster, false);          // −Z wall
  AddBox(scene, {7, 0, 0}, {7 + t, h, 5}, plaster, false);            // +X wall
  // +Z wall with a glazed opening (no glass) from x 1.5 to 5.5, y 0.5 to 2.4.
  AddBox(scene, {-t, 0, 5}, {1.5, h, 5 + t}, plaster, false);
  AddBox(scene, {5.5, 0, 5}, {7 + t, h, 5 + t}, plaster, false);
  AddBox(scene, {1.5, 0, 5}, {5.5, 0.5, 5 + t}, plaster, false);
  AddBox(scene, {1.5, 2.4, 5}, {5.5, h, 5 + t}, plaster, false);
  // −X wall with a doorway from z 1.2 to 2.2, up to 2.1.
  AddBox(scene, {-t, 0, 0}, {0, h, 1.2}, plaster, false);
  AddBox(scene, {-t, 0, 2.2}, {0, h, 5}, plaster, false);
  AddBox(scene, {-t, 2.1, 1.2}, {0, h, 2.2}, plaster, false);
  // A partition from the −Z wall, 2.2 m long, making an alcove at the back.
  AddBox(scene, {4.6, 0, 0}, {4.7, h, 2.2}, plaster, false);
  // Furniture, albedos drawn at random.
  auto piece = [&](const Vec3& lo, const Vec3& hi) { AddBox(scene, lo, hi, AddMaterial(scene, Tinted(rng, 0.1, 0.8)), false); };
  piece({0.3, 0, 3.4}, {1.2, 0.45, 4.6});    // sofa seat
  piece({0.3, 0.45, 3.4}, {0.6, 0.9, 4.6});  // sofa back
  piece({1.8, 0.7, 1.5}, {3.0, 0.76, 2.5});  // table top
  for (double x : {1.85, 2.9})
    for (double z : {1.55, 2.4}) piece({x, 0, z}, {x + 0.05, 0.7, z + 0.05});
  piece({3.6, 0, 0.05}, {4.5, 2.0, 0.5});  // shelves
  piece({6.3, 0, 0.3}, {6.95, 2.2, 2.0});  // wardrobe
  piece({5.0, 0, 0.2}, {6.2, 0.5, 2.0});   // bed
  // A neighbouring building across the yard, in front of the opening.
  AddBox(scene, {-6, 0, 16}, {10, 12, 24}, neighbour, false);
  return scene;
}

std::vector<Vec3> FlatProbes() { return {{3.5, 1.4, 3.0}, {1.0, 1.6, 1.0}, {3.0, 2.3, 4.2}, {5.8, 1.2, 3.5}, {5.6, 1.8, 1.0}, {0.8, 0.6, 2.0}}; }

}  // namespace probebake::testing

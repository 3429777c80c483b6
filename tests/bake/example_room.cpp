#include "example_room.h"

#include "scene_builders.h"

namespace probebake::testing {

Scene ExampleRoom() {
  Scene s;
  auto material = [&](const char* name, const Vec3& albedo, const Vec3& emission = {0, 0, 0}) {
    const int m = AddMaterial(s, albedo, emission);
    s.materials[m].name = name;
    return m;
  };
  const int white = material("white", {0.75, 0.75, 0.72}), red = material("red", {0.65, 0.08, 0.06}), green = material("green", {0.12, 0.55, 0.10}),
            grey = material("grey", {0.45, 0.45, 0.45}), lamp = material("lamp", {0.8, 0.8, 0.8}, {40, 36, 30});
  const double x0 = -2, x1 = 2, y0 = 0, y1 = 3, z0 = -2.5, z1 = 2.5;
  // Floor, ceiling, and the walls at −X (red), −Z, +Z (green): front faces inside.
  AddQuad(s, {x0, y0, z1}, {x1, y0, z1}, {x1, y0, z0}, {x0, y0, z0}, white);
  AddQuad(s, {x0, y1, z0}, {x1, y1, z0}, {x1, y1, z1}, {x0, y1, z1}, white);
  AddQuad(s, {x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}, {x0, y0, z1}, red);
  AddQuad(s, {x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}, white);
  AddQuad(s, {x1, y0, z1}, {x0, y0, z1}, {x0, y1, z1}, {x1, y1, z1}, green);
  // The +X wall around a window y ∈ [1, 2.2], z ∈ [−0.8, 0.8].
  const double wy0 = 1.0, wy1 = 2.2, wz0 = -0.8, wz1 = 0.8;
  auto wall = [&](double ya, double yb, double za, double zb) { AddQuad(s, {x1, ya, za}, {x1, ya, zb}, {x1, yb, zb}, {x1, yb, za}, white); };
  wall(y0, wy0, z0, z1);
  wall(wy1, y1, z0, z1);
  wall(wy0, wy1, z0, wz0);
  wall(wy0, wy1, wz1, z1);
  // Two blocks (faces outside) and the lamp panel just under the ceiling, facing down.
  AddBox(s, {-1.2, 0, -1.6}, {-0.2, 1.6, -0.6}, grey, false);
  AddBox(s, {0.4, 0, 0.6}, {1.2, 0.7, 1.4}, grey, false);
  AddQuad(s, {-0.5, 2.98, -0.5}, {0.5, 2.98, -0.5}, {0.5, 2.98, 0.5}, {-0.5, 2.98, 0.5}, lamp);
  Light spot;
  spot.name = "spot";
  spot.type = LightType::Spot;
  spot.color = {1.0, 0.85, 0.6};
  spot.intensity = 60;
  spot.position = {-0.7, 2.9, -1.1};
  spot.direction = {0, -1, 0};
  spot.right = {1, 0, 0};
  spot.up = {0, 0, -1};
  spot.innerConeAngle = 0.35;
  spot.outerConeAngle = 0.55;
  s.lights.push_back(spot);
  return s;
}

}  // namespace probebake::testing

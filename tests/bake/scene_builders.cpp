#include "scene_builders.h"

namespace probebake::testing {

int AddMaterial(Scene& scene, const Vec3& albedo, const Vec3& emission, bool doubleSided) {
  Material m;
  m.baseColor = albedo;
  m.emissive = emission;
  m.doubleSided = doubleSided;
  scene.materials.push_back(m);
  return int(scene.materials.size()) - 1;
}

void AddQuad(Scene& scene, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int material) {
  scene.AddMesh({a, b, c, d}, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 1, 2, 0, 2, 3}, material);
}

void AddBox(Scene& scene, const Vec3& lo, const Vec3& hi, int material, bool inward) {
  const Vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                     {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  // Faces counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}};
  for (const auto& f : faces) {
    if (inward) AddQuad(scene, p[f[3]], p[f[2]], p[f[1]], p[f[0]], material);
    else AddQuad(scene, p[f[0]], p[f[1]], p[f[2]], p[f[3]], material);
  }
}

}  // namespace probebake::testing

#include "scene/scene.h"

#include <algorithm>
#include <limits>

namespace probebake {

size_t Scene::AddMesh(const std::vector<Vec3>& p, const std::vector<Vec2>& uv, const std::vector<uint32_t>& idx, int material) {
  const uint32_t base = uint32_t(positions.size());
  const size_t first = TriangleCount();
  positions.insert(positions.end(), p.begin(), p.end());
  for (size_t k = 0; k < p.size(); ++k) uvs.push_back(k < uv.size() ? uv[k] : Vec2{0, 0});
  for (uint32_t i : idx) indices.push_back(base + i);
  triangleMaterial.insert(triangleMaterial.end(), idx.size() / 3, material);
  return first;
}

void Scene::Bounds(Vec3& lo, Vec3& hi) const {
  lo = Vec3(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const Vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

}  // namespace probebake

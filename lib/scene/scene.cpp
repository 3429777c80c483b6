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

std::vector<bool> Scene::InstancedTriangles() const {
  std::vector<bool> in(TriangleCount(), false);
  for (const MeshInstance& m : instances)
    for (uint32_t t = m.firstTriangle; t < m.firstTriangle + m.triangleCount; ++t) in[t] = true;
  return in;
}

Vec3 Scene::FrontNormal(uint32_t t) const {
  const Vec3& a = positions[indices[3 * size_t(t)]];
  const Vec3& b = positions[indices[3 * size_t(t) + 1]];
  const Vec3& c = positions[indices[3 * size_t(t) + 2]];
  const Vec3 n = glm::cross(b - a, c - a);
  const double len = glm::length(n);
  return len > 0.0 ? n / len : Vec3{0, 1, 0};
}

size_t Scene::PlacedTriangleCount() const {
  const std::vector<bool> in = InstancedTriangles();
  size_t n = size_t(std::count(in.begin(), in.end(), false));
  for (const MeshInstance& m : instances) n += m.triangleCount;
  return n;
}

void Scene::Bounds(Vec3& lo, Vec3& hi) const {
  lo = Vec3(std::numeric_limits<double>::infinity());
  hi = -lo;
  auto add = [&](const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  const std::vector<bool> in = InstancedTriangles();
  for (size_t t = 0; t < TriangleCount(); ++t)
    if (!in[t])
      for (int k = 0; k < 3; ++k) add(positions[indices[3 * t + k]]);
  for (const MeshInstance& m : instances)
    for (uint32_t t = m.firstTriangle; t < m.firstTriangle + m.triangleCount; ++t)
      for (int k = 0; k < 3; ++k) add(Vec3(m.toWorld * glm::dvec4(positions[indices[3 * t + k]], 1.0)));
}

}  // namespace probebake

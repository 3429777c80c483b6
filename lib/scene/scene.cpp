#include "probebake/scene/scene.h"

#include <algorithm>
#include <limits>

namespace probebake {

namespace {

// Appends `n` per-vertex values to an optional attribute `into` (empty while no mesh has it) that
// already covers `before` vertices: `from` when given, else `fill`.
template <class T>
void AppendOptional(std::vector<T>& into, size_t before, const std::vector<T>& from, size_t n, const T& fill) {
  if (from.empty() && into.empty()) return;
  into.resize(before, fill);
  for (size_t k = 0; k < n; ++k) into.push_back(k < from.size() ? from[k] : fill);
}

}  // namespace

size_t Scene::AddMesh(const std::vector<Vec3>& p, const std::vector<Vec2>& uv, const std::vector<uint32_t>& idx, int material,
                      const std::vector<Vec2>& uv1, const std::vector<glm::vec4>& color) {
  const uint32_t base = uint32_t(positions.size());
  const size_t first = TriangleCount();
  positions.insert(positions.end(), p.begin(), p.end());
  for (size_t k = 0; k < p.size(); ++k) uvs.push_back(k < uv.size() ? uv[k] : Vec2{0, 0});
  AppendOptional(uvs1, base, uv1, p.size(), Vec2{0, 0});
  AppendOptional(colors, base, color, p.size(), glm::vec4(1.0f));
  for (uint32_t i : idx) indices.push_back(base + i);
  triangleMaterial.insert(triangleMaterial.end(), idx.size() / 3, material);
  return first;
}

Vec2 Scene::Uv(uint32_t t, double u, double v, int set) const {
  const std::vector<Vec2>& from = set == 1 ? uvs1 : uvs;
  if (from.empty()) return {0, 0};
  const uint32_t* i = &indices[3 * size_t(t)];
  return (1.0 - u - v) * from[i[0]] + u * from[i[1]] + v * from[i[2]];
}

glm::dvec4 Scene::BaseColor(uint32_t t, double u, double v) const {
  const Material& m = materials[triangleMaterial[t]];
  glm::dvec4 c(m.baseColor, m.baseAlpha);
  if (!colors.empty()) {
    const uint32_t* i = &indices[3 * size_t(t)];
    c *= (1.0 - u - v) * glm::dvec4(colors[i[0]]) + u * glm::dvec4(colors[i[1]]) + v * glm::dvec4(colors[i[2]]);
  }
  if (const TextureLookup& l = m.baseColorTexture; l.Present()) {
    float texel[4];
    textures[l.texture].Sample(l.Transform(Uv(t, u, v, l.texCoord)), texel, l.wrapS, l.wrapT);
    c *= glm::dvec4(texel[0], texel[1], texel[2], texel[3]);
  }
  if (m.transmission > 0.0) {
    double transmitted = m.transmission;
    if (const TextureLookup& l = m.transmissionTexture; l.Present()) {
      float texel[4];
      textures[l.texture].Sample(l.Transform(Uv(t, u, v, l.texCoord)), texel, l.wrapS, l.wrapT);
      transmitted *= texel[0];
    }
    c.w *= 1.0 - transmitted;
  }
  return c;
}

Vec3 Scene::Emission(uint32_t t, double u, double v) const {
  const Material& m = materials[triangleMaterial[t]];
  Vec3 e = m.emissive;
  if (const TextureLookup& l = m.emissiveTexture; l.Present()) {
    float texel[4];
    textures[l.texture].Sample(l.Transform(Uv(t, u, v, l.texCoord)), texel, l.wrapS, l.wrapT);
    e *= Vec3(texel[0], texel[1], texel[2]);
  }
  return e;
}

int32_t Scene::SourceOf(int32_t instance, uint32_t triangle) const {
  if (instance >= 0) return size_t(instance) < instances.size() ? instances[size_t(instance)].source : -1;
  return triangle < triangleSource.size() ? triangleSource[triangle] : -1;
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

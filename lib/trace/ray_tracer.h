#pragma once
// Ray casting against a Scene with Embree 3: one device; one triangle geometry of the scene's
// world-space triangles, and for each reused mesh one scene of its own placed by Embree instances
// (one BVH per mesh, however often it is placed); robust traversal (watertight, so back-face counts
// are exact at shared edges), and an alpha-test filter for MASK and BLEND materials. Embree's
// errors are turned into probebake::Error at the call that caused them.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>

#include "probebake/scene/scene.h"

namespace probebake {

struct RecordedRay;  // ray_tracer_detail.h
class RayBatch;      // ray_tracer_detail.h: rays in Embree's packet layout

// One ray of a batch, from tnear 0.
struct RayQuery {
  Vec3 origin, direction;
  double tfar = INFINITY;
};

struct RayHit {
  bool hit = false;
  double t = 0;
  int32_t instance = -1;  // the Scene::instances entry hit, or −1 for a world-space triangle
  uint32_t triangle = 0;  // the stored triangle (Scene's arrays)
  double u = 0, v = 0;    // barycentric: p = (1 − u − v) p0 + u p1 + v p2
};

class RayTracer {
 public:
  explicit RayTracer(const Scene& scene);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  RayHit Intersect(const Vec3& origin, const Vec3& direction, double tnear, double tfar) const;
  bool Occluded(const Vec3& origin, const Vec3& direction, double tnear, double tfar) const;
  // Many rays at once, in Embree's 16-ray packets: the same answers as one ray at a time, but rays
  // that run alike (shadow rays toward one light) share their traversal, and Embree's code and the
  // scene stay in cache between rays. Hit(batch, k) / batch.Blocked(k) answer ray k.
  void Intersect(RayBatch& batch) const;
  void Occluded(RayBatch& batch) const;
  RayHit Hit(const RayBatch& batch, size_t k) const;
  // The same for a list of rays: hits[k] / blocked[k] answer rays[k].
  void Intersect(std::span<const RayQuery> rays, std::span<RayHit> hits) const;
  void Occluded(std::span<const RayQuery> rays, std::span<uint8_t> blocked) const;

  const Scene& GetScene() const { return scene_; }
  // Geometric normal in the world (unit, the front face as glTF defines it: counter-clockwise,
  // or clockwise under a mirroring placement) at a hit.
  Vec3 GeometricNormal(int instance, uint32_t triangle) const {
    return instance < 0 ? normals_[triangle] : glm::normalize(instanceNormal_[size_t(instance)] * normals_[triangle]);
  }
  Vec3 GeometricNormal(const RayHit& hit) const { return GeometricNormal(hit.instance, hit.triangle); }
  // The scene's base-colour alpha at a point of a triangle.
  double Alpha(uint32_t triangle, double u, double v) const;

  struct Embree;  // the device and scene handles, opaque here

 private:
  friend struct RayTracerHooks;     // ray_tracer_detail.h: the benchmarks' ray recording
  static void CheckPacketLayout();  // compile-time checks only
  // The stored triangle, instance and barycentrics of Embree's answer for one ray.
  RayHit ToHit(unsigned geomID, unsigned instID, unsigned primID, float t, float u, float v) const;

  const Scene& scene_;
  std::unique_ptr<Embree> embree_;
  std::vector<RecordedRay>* record_ = nullptr;
  std::vector<Vec3> normals_;               // per stored triangle, in its own space
  std::vector<glm::dmat3> instanceNormal_;  // per instance: the inverse transpose of its transform
};

}  // namespace probebake

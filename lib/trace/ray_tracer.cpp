#include "probebake/trace/ray_tracer.h"
#include "probebake/trace/ray_tracer_detail.h"

#include <embree3/rtcore.h>

#include <cstddef>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <string>

#include "probebake/core/error.h"

namespace probebake {

struct RayTracer::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<RTCScene> meshScenes;  // one per reused mesh, placed by instances
  std::mutex errorMutex;
  std::string error;  // the first error Embree reported

  // What a triangle geometry's primitive IDs are, for the alpha filter and the hit: stored
  // triangle = firstTriangle + primID, or flatTriangles[primID] for the world-space geometry.
  struct Geometry {
    const RayTracer* tracer;
    uint32_t firstTriangle;
    const std::vector<uint32_t>* flatTriangles;
    uint32_t Triangle(uint32_t prim) const { return flatTriangles ? (*flatTriangles)[prim] : firstTriangle + prim; }
  };
  std::deque<Geometry> geometries;            // stable addresses: Embree holds pointers to them
  std::vector<uint32_t> flatTriangles;        // world-space geometry: primID → stored triangle
  std::vector<int32_t> instanceOfGeom;        // top-level geomID → Scene::instances index, or −1
  std::vector<uint32_t> meshFirstOfInstance;  // per instance: its mesh's first stored triangle

  void Check(const char* what) {
    std::lock_guard<std::mutex> lock(errorMutex);
    if (!error.empty()) throw Error(std::string("Embree: ") + what + ": " + error);
  }
};

namespace {

void OnEmbreeError(void* user, RTCError code, const char* message) {
  auto* e = static_cast<RayTracer::Embree*>(user);
  std::lock_guard<std::mutex> lock(e->errorMutex);
  if (e->error.empty()) e->error = std::string(message ? message : "unknown error") + " (code " + std::to_string(int(code)) + ")";
}

// Rejects hits where the material's alpha is below its cutoff: MASK by its alphaCutoff, BLEND
// (which a probe bake cannot blend) as MASK at 0.5.
void AlphaFilter(const RTCFilterFunctionNArguments* args) {
  const auto* g = static_cast<const RayTracer::Embree::Geometry*>(args->geometryUserPtr);
  const Scene& scene = g->tracer->GetScene();
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] == 0) continue;
    const uint32_t t = g->Triangle(RTCHitN_primID(args->hit, args->N, k));
    const Material& m = scene.materials[scene.triangleMaterial[t]];
    if (m.alphaMode == AlphaMode::Opaque) continue;
    const double cutoff = m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : 0.5;
    if (g->tracer->Alpha(t, RTCHitN_u(args->hit, args->N, k), RTCHitN_v(args->hit, args->N, k)) < cutoff) args->valid[k] = 0;
  }
}

}  // namespace

RayTracer::RayTracer(const Scene& scene) : scene_(scene), embree_(std::make_unique<Embree>()) {
  PROBEBAKE_CHECK(scene.PlacedTriangleCount() > 0, "the scene has no triangles");
  embree_->device = rtcNewDevice("threads=0");  // traversal only: the bake's own threads call it
  if (!embree_->device) throw Error("Embree: cannot create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(embree_->device, OnEmbreeError, embree_.get());
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneFlags(embree_->scene, RTC_SCENE_FLAG_ROBUST);
  bool alphaTested = false;
  for (const Material& m : scene.materials) alphaTested |= m.alphaMode != AlphaMode::Opaque;

  // A triangle geometry of the given stored triangles, with the span of vertices they index
  // copied as floats (in world space, or in the reused mesh's own). A mesh's vertices are one
  // span (Scene::AddMesh appends them), so this copies little more than is used, in O(n).
  auto triangles = [&](RTCScene into, const std::vector<uint32_t>& list, const Embree::Geometry& info) {
    uint32_t lo = std::numeric_limits<uint32_t>::max(), hi = 0;
    for (uint32_t t : list)
      for (int k = 0; k < 3; ++k) {
        lo = std::min(lo, scene.indices[3 * size_t(t) + k]);
        hi = std::max(hi, scene.indices[3 * size_t(t) + k]);
      }
    const size_t vertices = size_t(hi) - lo + 1;
    RTCGeometry geom = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices));
    auto* ix = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), list.size()));
    embree_->Check("allocating the scene's buffers");
    for (size_t k = 0; k < vertices; ++k)
      for (int c = 0; c < 3; ++c) v[3 * k + c] = float(scene.positions[lo + k][c]);
    for (size_t k = 0; k < list.size(); ++k)
      for (int c = 0; c < 3; ++c) ix[3 * k + c] = scene.indices[3 * size_t(list[k]) + c] - lo;
    embree_->geometries.push_back(info);
    if (alphaTested) {
      rtcSetGeometryUserData(geom, &embree_->geometries.back());
      rtcSetGeometryIntersectFilterFunction(geom, AlphaFilter);
      rtcSetGeometryOccludedFilterFunction(geom, AlphaFilter);
    }
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(into, geom);
    rtcReleaseGeometry(geom);
    return id;
  };

  // The world-space triangles: geometry 0 of the top-level scene.
  const std::vector<bool> instanced = scene.InstancedTriangles();
  for (uint32_t t = 0; t < scene.TriangleCount(); ++t)
    if (!instanced[t]) embree_->flatTriangles.push_back(t);
  if (!embree_->flatTriangles.empty()) {
    const unsigned id = triangles(embree_->scene, embree_->flatTriangles, {this, 0, &embree_->flatTriangles});
    embree_->instanceOfGeom.resize(id + 1, -1);
  }
  // Each reused mesh once, in its own scene; each placement an instance of it.
  std::map<std::pair<uint32_t, uint32_t>, RTCScene> meshScene;
  for (size_t k = 0; k < scene.instances.size(); ++k) {
    const MeshInstance& m = scene.instances[k];
    auto it = meshScene.find({m.firstTriangle, m.triangleCount});
    if (it == meshScene.end()) {
      RTCScene child = rtcNewScene(embree_->device);
      rtcSetSceneFlags(child, RTC_SCENE_FLAG_ROBUST);
      std::vector<uint32_t> list(m.triangleCount);
      for (uint32_t t = 0; t < m.triangleCount; ++t) list[t] = m.firstTriangle + t;
      triangles(child, list, {this, m.firstTriangle, nullptr});
      rtcCommitScene(child);
      embree_->meshScenes.push_back(child);
      it = meshScene.emplace(std::make_pair(m.firstTriangle, m.triangleCount), child).first;
    }
    RTCGeometry inst = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, it->second);
    float xfm[12];  // 3×4, column-major
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) xfm[3 * c + r] = float(m.toWorld[c][r]);
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(inst);
    const unsigned id = rtcAttachGeometry(embree_->scene, inst);
    rtcReleaseGeometry(inst);
    embree_->instanceOfGeom.resize(std::max<size_t>(embree_->instanceOfGeom.size(), id + 1), -1);
    embree_->instanceOfGeom[id] = int32_t(k);
    embree_->meshFirstOfInstance.push_back(m.firstTriangle);
    instanceNormal_.push_back(m.NormalToWorld());
  }
  rtcCommitScene(embree_->scene);
  embree_->Check("building the scene");
  normals_.resize(scene.TriangleCount());
  for (uint32_t t = 0; t < scene.TriangleCount(); ++t) normals_[t] = scene.FrontNormal(t);
}

RayTracer::~RayTracer() {
  if (embree_->scene) rtcReleaseScene(embree_->scene);
  for (RTCScene child : embree_->meshScenes) rtcReleaseScene(child);
  if (embree_->device) rtcReleaseDevice(embree_->device);
}

RTCScene RayTracerHooks::NativeScene(const RayTracer& tracer) { return tracer.embree_->scene; }

namespace {

float FloatFar(double tfar) { return tfar > 3e38 ? std::numeric_limits<float>::infinity() : float(tfar); }

}  // namespace

// RayBatch's packets are RTCRayHit16s: checked here, where RayTracer (its friend) sees both.
void RayTracer::CheckPacketLayout() {
  using Packet = RayBatch::Packet;
  // Two asserts, not one `&&`: misc-redundant-expression reads two constant-true sides as the same.
  static_assert(sizeof(Packet) == sizeof(RTCRayHit16));
  static_assert(alignof(Packet) == alignof(RTCRayHit16));
  static_assert(RTC_MAX_INSTANCE_LEVEL_COUNT == 1);
#define PROBEBAKE_SAME_OFFSET(ours, theirs) static_assert(offsetof(Packet, ours) == offsetof(RTCRayHit16, theirs))
  PROBEBAKE_SAME_OFFSET(orgX, ray.org_x);
  PROBEBAKE_SAME_OFFSET(tnear, ray.tnear);
  PROBEBAKE_SAME_OFFSET(dirX, ray.dir_x);
  PROBEBAKE_SAME_OFFSET(time, ray.time);
  PROBEBAKE_SAME_OFFSET(tfar, ray.tfar);
  PROBEBAKE_SAME_OFFSET(mask, ray.mask);
  PROBEBAKE_SAME_OFFSET(flags, ray.flags);
  PROBEBAKE_SAME_OFFSET(ngX, hit.Ng_x);
  PROBEBAKE_SAME_OFFSET(u, hit.u);
  PROBEBAKE_SAME_OFFSET(v, hit.v);
  PROBEBAKE_SAME_OFFSET(primID, hit.primID);
  PROBEBAKE_SAME_OFFSET(geomID, hit.geomID);
  PROBEBAKE_SAME_OFFSET(instID, hit.instID);
#undef PROBEBAKE_SAME_OFFSET
  static_assert(RayBatch::kNoGeometry == RTC_INVALID_GEOMETRY_ID);
}

RayHit RayTracer::ToHit(unsigned geomID, unsigned instID, unsigned primID, float t, float u, float v) const {
  RayHit hit;
  if (geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.hit = true;
  hit.t = t;
  if (instID != RTC_INVALID_GEOMETRY_ID) {
    hit.instance = embree_->instanceOfGeom[instID];
    hit.triangle = embree_->meshFirstOfInstance[size_t(hit.instance)] + primID;
  } else {
    hit.triangle = embree_->flatTriangles[primID];
  }
  hit.u = u;
  hit.v = v;
  return hit;
}

RayHit RayTracer::Intersect(const Vec3& o, const Vec3& d, double tnear, double tfar) const {
  if (record_) record_->push_back({o, d, tfar, false});
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = float(o.x);
  rh.ray.org_y = float(o.y);
  rh.ray.org_z = float(o.z);
  rh.ray.dir_x = float(d.x);
  rh.ray.dir_y = float(d.y);
  rh.ray.dir_z = float(d.z);
  rh.ray.tnear = float(tnear);
  rh.ray.tfar = FloatFar(tfar);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &rh);
  return ToHit(rh.hit.geomID, rh.hit.instID[0], rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v);
}

bool RayTracer::Occluded(const Vec3& o, const Vec3& d, double tnear, double tfar) const {
  if (record_) record_->push_back({o, d, tfar, true});
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = float(o.x);
  ray.org_y = float(o.y);
  ray.org_z = float(o.z);
  ray.dir_x = float(d.x);
  ray.dir_y = float(d.y);
  ray.dir_z = float(d.z);
  ray.tnear = float(tnear);
  ray.tfar = FloatFar(tfar);
  ray.mask = 0xFFFFFFFFu;
  ray.flags = 0;
  ray.time = 0;
  rtcOccluded1(embree_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to −inf when something blocks the ray
}

namespace {

// Packets with fewer live rays than this go to Embree one ray at a time: a 16-ray packet with one
// live lane traverses slower than that ray alone (a capture's single path; a wave's last). Up to
// 4 or 8 measured the same as 1 in the example bake and the dense-room benchmark.
constexpr size_t kFewestForPacket = 2;

template <typename Packet>  // RayBatch::Packet, deduced (the name is RayBatch's own)
RTCRay LaneRay(const Packet& p, size_t k) {
  return {p.orgX[k], p.orgY[k], p.orgZ[k], p.tnear[k], p.dirX[k], p.dirY[k], p.dirZ[k], p.time[k], p.tfar[k], p.mask[k], p.id[k], p.flags[k]};
}

}  // namespace

void RayTracer::Intersect(RayBatch& batch) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) int valid[RayBatch::kWidth];
  for (size_t first = 0; first < batch.Size(); first += RayBatch::kWidth) {
    RayBatch::Packet& p = batch.packets_[first / RayBatch::kWidth];
    const size_t live = std::min<size_t>(RayBatch::kWidth, batch.Size() - first);
    if (record_)
      for (size_t k = 0; k < live; ++k) record_->push_back({{p.orgX[k], p.orgY[k], p.orgZ[k]}, {p.dirX[k], p.dirY[k], p.dirZ[k]}, p.tfar[k], false});
    if (live < kFewestForPacket) {
      for (size_t k = 0; k < live; ++k) {
        RTCRayHit one;
        one.ray = LaneRay(p, k);
        one.hit.geomID = one.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(embree_->scene, &context, &one);
        p.tfar[k] = one.ray.tfar;
        p.u[k] = one.hit.u;
        p.v[k] = one.hit.v;
        p.primID[k] = one.hit.primID;
        p.geomID[k] = one.hit.geomID;
        p.instID[k] = one.hit.instID[0];
      }
      continue;
    }
    for (size_t k = 0; k < RayBatch::kWidth; ++k) valid[k] = k < live ? -1 : 0;
    rtcIntersect16(valid, embree_->scene, &context, reinterpret_cast<RTCRayHit16*>(&p));
  }
}

void RayTracer::Occluded(RayBatch& batch) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) int valid[RayBatch::kWidth];
  for (size_t first = 0; first < batch.Size(); first += RayBatch::kWidth) {
    RayBatch::Packet& p = batch.packets_[first / RayBatch::kWidth];
    const size_t live = std::min<size_t>(RayBatch::kWidth, batch.Size() - first);
    if (record_)
      for (size_t k = 0; k < live; ++k) record_->push_back({{p.orgX[k], p.orgY[k], p.orgZ[k]}, {p.dirX[k], p.dirY[k], p.dirZ[k]}, p.tfar[k], true});
    if (live < kFewestForPacket) {
      for (size_t k = 0; k < live; ++k) {
        RTCRay one = LaneRay(p, k);
        rtcOccluded1(embree_->scene, &context, &one);
        p.tfar[k] = one.tfar;
      }
      continue;
    }
    for (size_t k = 0; k < RayBatch::kWidth; ++k) valid[k] = k < live ? -1 : 0;
    rtcOccluded16(valid, embree_->scene, &context, reinterpret_cast<RTCRay16*>(&p));
  }
}

RayHit RayTracer::Hit(const RayBatch& batch, size_t k) const {
  const RayBatch::Packet& p = batch.packets_[k / RayBatch::kWidth];
  const size_t lane = k % RayBatch::kWidth;
  return ToHit(p.geomID[lane], p.instID[lane], p.primID[lane], p.tfar[lane], p.u[lane], p.v[lane]);
}

void RayTracer::Intersect(std::span<const RayQuery> rays, std::span<RayHit> hits) const {
  PROBEBAKE_CHECK(hits.size() == rays.size(), "one hit per ray");
  RayBatch batch;
  for (const RayQuery& q : rays) batch.Add(q.origin, q.direction, q.tfar);
  Intersect(batch);
  for (size_t k = 0; k < rays.size(); ++k) hits[k] = Hit(batch, k);
}

void RayTracer::Occluded(std::span<const RayQuery> rays, std::span<uint8_t> blocked) const {
  PROBEBAKE_CHECK(blocked.size() == rays.size(), "one answer per ray");
  RayBatch batch;
  for (const RayQuery& q : rays) batch.Add(q.origin, q.direction, q.tfar);
  Occluded(batch);
  for (size_t k = 0; k < rays.size(); ++k) blocked[k] = batch.Blocked(k);
}

double RayTracer::Alpha(uint32_t t, double u, double v) const { return scene_.BaseColor(t, u, v).w; }

}  // namespace probebake

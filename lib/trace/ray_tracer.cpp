#include "trace/ray_tracer.h"

#include <embree3/rtcore.h>

#include <limits>
#include <mutex>
#include <string>

#include "core/error.h"

namespace probebake {

struct RayTracer::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::mutex errorMutex;
  std::string error;  // the first error Embree reported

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
  const auto* tracer = static_cast<const RayTracer*>(args->geometryUserPtr);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] == 0) continue;
    const uint32_t prim = RTCHitN_primID(args->hit, args->N, k);
    const Material& m = tracer->GetScene().materials[tracer->GetScene().triangleMaterial[prim]];
    if (m.alphaMode == AlphaMode::Opaque) continue;
    const double cutoff = m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : 0.5;
    if (tracer->Alpha(prim, RTCHitN_u(args->hit, args->N, k), RTCHitN_v(args->hit, args->N, k)) < cutoff) args->valid[k] = 0;
  }
}

}  // namespace

RayTracer::RayTracer(const Scene& scene) : scene_(scene), embree_(std::make_unique<Embree>()) {
  PROBEBAKE_CHECK(scene.TriangleCount() > 0, "the scene has no triangles");
  embree_->device = rtcNewDevice("threads=0");  // traversal only: the bake's own threads call it
  if (!embree_->device) throw Error("Embree: cannot create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(embree_->device, OnEmbreeError, embree_.get());
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneFlags(embree_->scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geom = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        scene.positions.size()));
  auto* ix = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t),
                                                            scene.TriangleCount()));
  embree_->Check("allocating the scene's buffers");
  for (size_t k = 0; k < scene.positions.size(); ++k)
    for (int c = 0; c < 3; ++c) v[3 * k + c] = float(scene.positions[k][c]);
  std::copy(scene.indices.begin(), scene.indices.end(), ix);
  bool alphaTested = false;
  for (const Material& m : scene.materials) alphaTested |= m.alphaMode != AlphaMode::Opaque;
  if (alphaTested) {
    rtcSetGeometryUserData(geom, const_cast<RayTracer*>(this));
    rtcSetGeometryIntersectFilterFunction(geom, AlphaFilter);
    rtcSetGeometryOccludedFilterFunction(geom, AlphaFilter);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(embree_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(embree_->scene);
  embree_->Check("building the scene");
  normals_.resize(scene.TriangleCount());
  for (size_t t = 0; t < scene.TriangleCount(); ++t) {
    const Vec3& a = scene.positions[scene.indices[3 * t]];
    const Vec3& b = scene.positions[scene.indices[3 * t + 1]];
    const Vec3& c = scene.positions[scene.indices[3 * t + 2]];
    const Vec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    normals_[t] = len > 0.0 ? n / len : Vec3{0, 1, 0};  // a degenerate triangle is never hit
  }
}

RayTracer::~RayTracer() {
  if (embree_->scene) rtcReleaseScene(embree_->scene);
  if (embree_->device) rtcReleaseDevice(embree_->device);
}

RTCScene RayTracer::NativeScene() const { return embree_->scene; }

RayHit RayTracer::Intersect(const Vec3& o, const Vec3& d, double tnear, double tfar) const {
  if (record_) record_->push_back({o, d, tfar, false});
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = float(o.x); rh.ray.org_y = float(o.y); rh.ray.org_z = float(o.z);
  rh.ray.dir_x = float(d.x); rh.ray.dir_y = float(d.y); rh.ray.dir_z = float(d.z);
  rh.ray.tnear = float(tnear);
  rh.ray.tfar = tfar > 3e38 ? std::numeric_limits<float>::infinity() : float(tfar);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &rh);
  RayHit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.hit = true;
  hit.t = rh.ray.tfar;
  hit.triangle = rh.hit.primID;
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  return hit;
}

bool RayTracer::Occluded(const Vec3& o, const Vec3& d, double tnear, double tfar) const {
  if (record_) record_->push_back({o, d, tfar, true});
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = float(o.x); ray.org_y = float(o.y); ray.org_z = float(o.z);
  ray.dir_x = float(d.x); ray.dir_y = float(d.y); ray.dir_z = float(d.z);
  ray.tnear = float(tnear);
  ray.tfar = tfar > 3e38 ? std::numeric_limits<float>::infinity() : float(tfar);
  ray.mask = 0xFFFFFFFFu;
  ray.flags = 0;
  ray.time = 0;
  rtcOccluded1(embree_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to −inf when something blocks the ray
}

Vec2 RayTracer::HitUv(const RayHit& h) const {
  const Vec2& a = scene_.uvs[scene_.indices[3 * h.triangle]];
  const Vec2& b = scene_.uvs[scene_.indices[3 * h.triangle + 1]];
  const Vec2& c = scene_.uvs[scene_.indices[3 * h.triangle + 2]];
  return (1.0 - h.u - h.v) * a + h.u * b + h.v * c;
}

double RayTracer::Alpha(uint32_t t, double u, double v) const {
  const Material& m = scene_.materials[scene_.triangleMaterial[t]];
  double alpha = m.baseAlpha;
  if (m.baseColorTexture >= 0) {
    RayHit h;
    h.triangle = t;
    h.u = u;
    h.v = v;
    float texel[4];
    scene_.textures[m.baseColorTexture].Sample(HitUv(h), texel);
    alpha *= texel[3];
  }
  return alpha;
}

}  // namespace probebake

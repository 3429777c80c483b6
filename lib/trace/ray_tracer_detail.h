#pragma once
// The tracer's private half, not installed: Embree's 16-ray packet layout (RayBatch) for the
// light transport's batches, and the benchmarks' hooks (the rays the baker cast, Embree's scene
// handle). Included by lib/trace, lib/transport's .cpp files and tests/bench only.
#include <cmath>
#include <cstdint>
#include <vector>

#include "probebake/trace/ray_tracer.h"

// Embree's scene handle, as rtcore_scene.h declares it.
typedef struct RTCSceneTy* RTCScene;

namespace probebake {

// A ray as the baker cast it, for replaying the same rays through bare Embree (the benchmark).
struct RecordedRay {
  Vec3 origin, direction;
  double tfar;
  bool occlusion;
};

// Rays gathered straight into Embree's 16-ray packet layout (RTCRayHit16: ray_tracer.cpp checks
// the two agree), so that a batch goes to Embree with no copy and its answers are read in place.
class RayBatch {
 public:
  static constexpr int kWidth = 16;  // AVX-512's; Embree splits packets on narrower machines
  void Clear() { size_ = 0; }
  size_t Size() const { return size_; }
  void Add(const Vec3& origin, const Vec3& direction, double tfar) { AddIf(true, origin, direction, tfar); }
  // Writes the ray either way but keeps it only if `keep`: no branch for callers whose test
  // goes either way at random.
  void AddIf(bool keep, const Vec3& origin, const Vec3& direction, double tfar) {
    if (size_ == packets_.size() * kWidth) packets_.emplace_back();
    Packet& p = packets_[size_ / kWidth];
    const size_t k = size_ % kWidth;
    p.orgX[k] = float(origin.x);
    p.orgY[k] = float(origin.y);
    p.orgZ[k] = float(origin.z);
    p.dirX[k] = float(direction.x);
    p.dirY[k] = float(direction.y);
    p.dirZ[k] = float(direction.z);
    p.tnear[k] = 0.0f;
    p.tfar[k] = tfar > 3e38 ? INFINITY : float(tfar);
    p.time[k] = 0.0f;
    p.mask[k] = 0xFFFFFFFFu;
    p.flags[k] = 0;
    p.id[k] = 0;
    p.geomID[k] = kNoGeometry;
    p.instID[k] = kNoGeometry;
    size_ += keep;
  }
  // After RayTracer::Occluded: whether ray k is blocked.
  bool Blocked(size_t k) const { return packets_[k / kWidth].tfar[k % kWidth] < 0.0f; }

 private:
  friend class RayTracer;
  static constexpr uint32_t kNoGeometry = 0xFFFFFFFFu;  // RTC_INVALID_GEOMETRY_ID
  struct alignas(64) Packet {
    float orgX[kWidth], orgY[kWidth], orgZ[kWidth], tnear[kWidth];
    float dirX[kWidth], dirY[kWidth], dirZ[kWidth], time[kWidth];
    float tfar[kWidth];
    uint32_t mask[kWidth], id[kWidth], flags[kWidth];
    float ngX[kWidth], ngY[kWidth], ngZ[kWidth];
    float u[kWidth], v[kWidth];
    uint32_t primID[kWidth], geomID[kWidth], instID[kWidth];
  };
  std::vector<Packet> packets_;  // grows, never shrinks: a wave's batches are reused
  size_t size_ = 0;
};

// Benchmarks only (tests/bench/probe_bench.cpp: the same rays through bare Embree).
struct RayTracerHooks {
  // Every ray cast through `tracer` from now on is appended to `rays` (single-threaded use).
  static void Record(RayTracer& tracer, std::vector<RecordedRay>* rays) { tracer.record_ = rays; }
  static RTCScene NativeScene(const RayTracer& tracer);
};

}  // namespace probebake

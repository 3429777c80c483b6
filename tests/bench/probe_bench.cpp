// The probe bake's speed on the example room: rays per second of the whole baker, and of bare
// Embree (rtcIntersect1 / rtcOccluded1 on pre-built rays) replaying the very rays the baker cast.
// The ratio is how much the baker adds on top of traversal. One thread, as ../shared/NOTES.md
// measures Embree; `--benchmark_filter=Probe`.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/global_control.h>

#include <limits>

#include "bake/probe_bake.h"
#include "formats/bake_description.h"
#include "formats/env_map_file.h"
#include "formats/gltf_scene.h"
#include "image/sanitize.h"

namespace probebake {
namespace {

struct ExampleBake {
  LoadedScene scene = LoadGltfScene(PROBEBAKE_SOURCE_DIR "/examples/room.gltf");
  BakeDescription description = ReadBakeDescription(PROBEBAKE_SOURCE_DIR "/examples/room_bake.json");
  Environment environment;
  RayTracer tracer{scene.scene};
  BakeWorld world;

  ExampleBake() {
    LoadedEnvMap sky = ReadEnvMap(description.environmentMap, {});
    std::vector<std::string> warnings;
    SanitizeTexels(sky.map.faces, description.environmentMap, NanPolicy::Zero, warnings);
    environment = Environment(std::move(sky.map), description.environmentIntensity, description.environmentRotation, description.ambient);
    world.tracer = &tracer;
    world.environment = &environment;
    world.bounces = description.bounces;
    for (const Light& l : scene.scene.lights) world.lights.push_back({l, {}, nullptr});
    description.probe.rays = 256;
  }
};

ExampleBake& Example() {
  static ExampleBake e;
  return e;
}

void BM_ProbeBakeExampleRoom(benchmark::State& state) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  ExampleBake& e = Example();
  uint64_t rays = 0;
  for (auto _ : state) rays += BakeProbes(e.world, e.description.sets, e.description.probe).rays;
  state.counters["rays_per_s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ProbeBakeExampleRoom)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ProbeBareEmbreeSameRays(benchmark::State& state) {
  ExampleBake& e = Example();
  std::vector<RecordedRay> recorded;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    e.tracer.Record(&recorded);
    BakeProbes(e.world, e.description.sets, e.description.probe);
    e.tracer.Record(nullptr);
  }
  std::vector<RTCRayHit> rays(recorded.size());
  for (size_t k = 0; k < recorded.size(); ++k) {
    RTCRayHit& r = rays[k];
    const RecordedRay& q = recorded[k];
    r.ray.org_x = float(q.origin.x); r.ray.org_y = float(q.origin.y); r.ray.org_z = float(q.origin.z);
    r.ray.dir_x = float(q.direction.x); r.ray.dir_y = float(q.direction.y); r.ray.dir_z = float(q.direction.z);
    r.ray.tnear = 0.0f;
    r.ray.tfar = std::isinf(q.tfar) ? std::numeric_limits<float>::infinity() : float(q.tfar);
    r.ray.mask = 0xFFFFFFFFu;
    r.ray.flags = 0;
    r.ray.time = 0;
    r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  }
  const RTCScene scene = e.tracer.NativeScene();
  for (auto _ : state) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t k = 0; k < rays.size(); ++k) {
      RTCRayHit r = rays[k];
      if (recorded[k].occlusion) rtcOccluded1(scene, &context, &r.ray);
      else rtcIntersect1(scene, &context, &r);
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["rays_per_s"] = benchmark::Counter(double(rays.size()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["rays"] = double(rays.size());
}
BENCHMARK(BM_ProbeBareEmbreeSameRays)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace probebake

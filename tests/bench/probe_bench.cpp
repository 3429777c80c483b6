// The probe bake's speed on the example room: rays per second of the whole baker, and of bare
// Embree (rtcIntersect1 / rtcOccluded1 on pre-built rays) replaying the very rays the baker cast.
// The ratio is how much the baker adds on top of traversal; BM_ProbeBakeAgainstBareEmbree measures
// it in pairs, which this VM's drifting speed needs. One thread, as ../shared/NOTES.md measures
// Embree; `--benchmark_filter=Probe`.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>

#include "probebake/transport/probe_bake.h"
#include "probebake/trace/ray_tracer_detail.h"
#include "probebake/formats/bake_description.h"
#include "probebake/formats/env_map_file.h"
#include "probebake/formats/gltf_scene.h"
#include "probebake/image/sanitize.h"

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

// The rays of one bake as bare Embree calls: recorded in the order the baker casts them (wave by
// wave), or path by path (a bake with one path per wave casts the very same rays). Whichever
// order Embree takes faster is the baseline: the baker should not look better because its order
// slows the replay.
std::vector<RecordedRay> RecordBakeRays(size_t wavePaths) {
  ExampleBake& e = Example();
  std::vector<RecordedRay> recorded;
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  BakeWorld world = e.world;
  world.wavePaths = wavePaths;
  RayTracerHooks::Record(e.tracer, &recorded);
  BakeProbes(world, e.description.sets, e.description.probe);
  RayTracerHooks::Record(e.tracer, nullptr);
  return recorded;
}

template <typename Packet>
void SetRay(Packet& r, int k, const RecordedRay& q) {
  r.org_x[k] = float(q.origin.x);
  r.org_y[k] = float(q.origin.y);
  r.org_z[k] = float(q.origin.z);
  r.dir_x[k] = float(q.direction.x);
  r.dir_y[k] = float(q.direction.y);
  r.dir_z[k] = float(q.direction.z);
  r.tnear[k] = 0.0f;
  r.tfar[k] = std::isinf(q.tfar) ? std::numeric_limits<float>::infinity() : float(q.tfar);
  r.mask[k] = 0xFFFFFFFFu;
  r.flags[k] = 0;
  r.time[k] = 0;
}

// Recorded rays as Embree's one-ray structures, ready to replay.
struct SingleRays {
  std::vector<RecordedRay> recorded;
  std::vector<RTCRayHit> rays;

  explicit SingleRays(std::vector<RecordedRay> r) : recorded(std::move(r)), rays(recorded.size()) {
    for (size_t k = 0; k < recorded.size(); ++k) {
      RTCRayHit& h = rays[k];
      h.ray.org_x = float(recorded[k].origin.x);
      h.ray.org_y = float(recorded[k].origin.y);
      h.ray.org_z = float(recorded[k].origin.z);
      h.ray.dir_x = float(recorded[k].direction.x);
      h.ray.dir_y = float(recorded[k].direction.y);
      h.ray.dir_z = float(recorded[k].direction.z);
      h.ray.tnear = 0.0f;
      h.ray.tfar = std::isinf(recorded[k].tfar) ? std::numeric_limits<float>::infinity() : float(recorded[k].tfar);
      h.ray.mask = 0xFFFFFFFFu;
      h.ray.flags = 0;
      h.ray.time = 0;
      h.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      h.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
  }
  // rtcIntersect1 / rtcOccluded1, one ray at a time, in the recorded order.
  void Replay(RTCScene scene) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t k = 0; k < rays.size(); ++k) {
      RTCRayHit r = rays[k];
      if (recorded[k].occlusion) rtcOccluded1(scene, &context, &r.ray);
      else rtcIntersect1(scene, &context, &r);
      benchmark::DoNotOptimize(r);
    }
  }
};

// Arg 0: the baker's order, 1: path by path.
void BM_ProbeBareEmbreeSameRays(benchmark::State& state) {
  ExampleBake& e = Example();
  const SingleRays rays(RecordBakeRays(state.range(0) == 0 ? e.world.wavePaths : 1));
  for (auto _ : state) rays.Replay(RayTracerHooks::NativeScene(e.tracer));
  state.counters["rays_per_s"] = benchmark::Counter(double(rays.rays.size()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["rays"] = double(rays.rays.size());
}
BENCHMARK(BM_ProbeBareEmbreeSameRays)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The figure, baker rays/s over bare Embree rays/s on the same rays, measured so that this
// VM's drifting speed (±30% between runs a minute apart) cancels: each iteration times one bake
// and right after it both bare replays, and `ratio` is the median over iterations of bare time
// (the faster order) over bake time. `bake_ms` and `bare_ms` are the medians of each.
void BM_ProbeBakeAgainstBareEmbree(benchmark::State& state) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  ExampleBake& e = Example();
  const SingleRays waveOrder(RecordBakeRays(e.world.wavePaths)), pathOrder(RecordBakeRays(1));
  std::vector<double> ratios, bakes, bares;
  auto seconds = [](auto since) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count(); };
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(BakeProbes(e.world, e.description.sets, e.description.probe).rays);
    const double bake = seconds(t);
    t = std::chrono::steady_clock::now();
    waveOrder.Replay(RayTracerHooks::NativeScene(e.tracer));
    const double wave = seconds(t);
    t = std::chrono::steady_clock::now();
    pathOrder.Replay(RayTracerHooks::NativeScene(e.tracer));
    const double bare = std::min(wave, seconds(t));
    ratios.push_back(bare / bake);
    bakes.push_back(bake * 1e3);
    bares.push_back(bare * 1e3);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  state.counters["ratio"] = median(ratios);
  state.counters["bake_ms"] = median(bakes);
  state.counters["bare_ms"] = median(bares);
}
BENCHMARK(BM_ProbeBakeAgainstBareEmbree)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

// The same rays in the baker's order as 16-ray packets, about as the baker casts them (runs of up
// to 16 intersection or occlusion rays; the baker also cuts a packet where its batch ends): what
// Embree alone takes for the baker's traversal. Not the baseline, which is one ray at a time.
void BM_ProbeBareEmbreePackets(benchmark::State& state) {
  ExampleBake& e = Example();
  const std::vector<RecordedRay> recorded = RecordBakeRays(e.world.wavePaths);
  const RTCScene scene = RayTracerHooks::NativeScene(e.tracer);
  for (auto _ : state) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t first = 0; first < recorded.size();) {
      const bool occlusion = recorded[first].occlusion;
      int n = 0;
      while (n < 16 && first + n < recorded.size() && recorded[first + n].occlusion == occlusion) ++n;
      alignas(64) RTCRayHit16 p;
      alignas(64) int valid[16];
      for (int k = 0; k < 16; ++k) {
        valid[k] = k < n ? -1 : 0;
        SetRay(p.ray, k, recorded[first + std::min(k, n - 1)]);
        p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      if (occlusion) rtcOccluded16(valid, scene, &context, &p.ray);
      else rtcIntersect16(valid, scene, &context, &p);
      benchmark::DoNotOptimize(p);
      first += size_t(n);
    }
  }
  state.counters["rays_per_s"] = benchmark::Counter(double(recorded.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ProbeBareEmbreePackets)->Unit(benchmark::kMillisecond)->UseRealTime();

// Waves against paths one at a time where traversal dominates: the example room with a bumpy
// sphere of 360k triangles in it (the room alone has 44). Arg: paths per wave (1 casts the same
// rays path by path, through rtcIntersect1 for the probe and bounce rays).
struct DenseBake {
  LoadedScene scene = LoadGltfScene(PROBEBAKE_SOURCE_DIR "/examples/room.gltf");
  BakeDescription description = ReadBakeDescription(PROBEBAKE_SOURCE_DIR "/examples/room_bake.json");
  Environment environment{Vec3{2.0, 2.5, 3.0}, {0, 0, 0}};
  std::unique_ptr<RayTracer> tracer;
  BakeWorld world;

  DenseBake() {
    const int rows = 300, columns = 600;
    std::vector<Vec3> p;
    std::vector<Vec2> uv;
    std::vector<uint32_t> idx;
    for (int j = 0; j <= rows; ++j)
      for (int i = 0; i <= columns; ++i) {
        const double theta = kPi * j / rows, phi = kTwoPi * i / columns;
        const double r = 0.5 + 0.03 * std::sin(20 * theta) * std::sin(20 * phi);
        p.push_back(Vec3{-0.3, 1.4, 0.6} + r * Vec3{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
        uv.push_back({0, 0});
      }
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        const uint32_t a = uint32_t(j * (columns + 1) + i), b = a + 1, c = a + uint32_t(columns + 1), d = c + 1;
        idx.insert(idx.end(), {a, c, b, b, c, d});  // outward
      }
    scene.scene.AddMesh(p, uv, idx, 0);
    tracer = std::make_unique<RayTracer>(scene.scene);
    world.tracer = tracer.get();
    world.environment = &environment;
    world.bounces = description.bounces;
    for (const Light& l : scene.scene.lights) world.lights.push_back({l, {}, nullptr});
    description.probe.rays = 256;
  }
};

void BM_ProbeBakeDenseRoom(benchmark::State& state) {
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  static DenseBake e;
  BakeWorld world = e.world;
  world.wavePaths = size_t(state.range(0));
  uint64_t rays = 0;
  for (auto _ : state) rays += BakeProbes(world, e.description.sets, e.description.probe).rays;
  state.counters["rays_per_s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ProbeBakeDenseRoom)->Arg(1)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace probebake

// A scene, its sky and lights, baked at a list of points: what most probe-bake tests set up.
#pragma once

#include <vector>

#include "probebake/transport/probe_bake.h"
#include "probebake/trace/ray_tracer.h"

namespace probebake::testing {

struct PointBake {
  Scene scene;
  Environment environment;
  std::vector<BakeLight> lights;
  int bounces = 2;

  std::vector<BakedProbe> Bake(const std::vector<Vec3>& points, ProbeBakeSettings settings = {}) const {
    const RayTracer tracer(scene);
    BakeWorld w;
    w.tracer = &tracer;
    w.lights = lights;
    w.environment = &environment;
    w.bounces = bounces;
    w.epsilon = 1e-5;
    return BakeProbes(w, {ProbeSet::Points(points)}, settings).sets[0];
  }
};

}  // namespace probebake::testing

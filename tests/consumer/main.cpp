// Uses the installed library as a whole (probebake::probebake): the cube's texel solid angles sum
// to 4π, a KTX2 writes and reads, and the baker loads a glTF scene and traces a ray through it with
// Embree.  consumer [OUT.ktx2 ROOM.gltf]
#include <cmath>
#include <cstdio>

#include <probebake/formats/gltf_scene.h>
#include <probebake/formats/ktx2.h>
#include <probebake/sphere/env_map.h>
#include <probebake/trace/ray_tracer.h>

int main(int argc, char** argv) {
  using namespace probebake;
  double sum = 0;
  const SolidAngleTable omega(Layout::Cube, 64, 64);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i) sum += omega.At(f, i, j);
  if (std::abs(sum - kFourPi) > 1e-9) return 1;
  if (argc > 2) {
    Texture t;
    t.width = t.height = 4;
    t.faceCount = 6;
    t.levels = {std::vector<Image>(6, Image(4, 4))};
    WriteKtx2(argv[1], t);
    if (ReadKtx2(argv[1]).faceCount != 6) return 1;
    const LoadedScene room = LoadGltfScene(argv[2]);
    const RayTracer tracer(room.scene);
    // From inside the closed room every ray hits a wall.
    if (!tracer.Intersect({0, 1.5, 0}, {0, 1, 0}, 0, INFINITY).hit) return 1;
  }
  std::printf("consumer ok: 4pi = %.12f\n", sum);
  return 0;
}

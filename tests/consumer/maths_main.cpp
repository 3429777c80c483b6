// Uses only the installed maths and formats (probebake::maths, probebake::formats: no Embree, no
// tinygltf): reads a lat-long EXR, resamples it to a cube, projects it to SH, writes the cube as
// a KTX2 and reads it back.  maths_consumer IN.exr OUT.ktx2
#include <cmath>
#include <cstdio>

#include <probebake/core/error.h>
#include <probebake/formats/env_map_file.h>
#include <probebake/formats/ktx2.h>
#include <probebake/resample/resample.h>
#include <probebake/sh/projection.h>

int main(int argc, char** argv) {
  using namespace probebake;
  if (argc != 3) {
    std::fprintf(stderr, "usage: maths_consumer IN.exr OUT.ktx2\n");
    return 2;
  }
  try {
    const LoadedEnvMap in = ReadEnvMap(argv[1]);
    const EnvMap cube = Resample(in.map, Layout::Cube, 16, 16);
    const ShCoeffs sh = ProjectEnvMap(cube, 9);
    EnvWriteOptions options;
    options.storage = EnvStorage::Cube;
    WriteEnvMap(argv[2], cube, options);
    if (ReadKtx2(argv[2]).faceCount != 6 || !(sh.c[0][1] > 0) || !std::isfinite(sh.c[8][1])) return 1;
    std::printf("maths consumer ok: L00 = %.6g\n", sh.c[0][1]);
  } catch (const Error& error) {
    std::fprintf(stderr, "maths_consumer: %s\n", error.what());
    return 1;
  }
  return 0;
}

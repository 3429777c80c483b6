// Uses only the installed runtime library (probebake::runtime, C++17, nothing else linked): reads a
// probe file and a roughness chain the installed probebake wrote, samples and evaluates them.
#include <probebake/runtime/cube_chain.h>
#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_file.h>

#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
  namespace rt = probebake::runtime;
  if (argc != 3) {
    std::fprintf(stderr, "usage: runtime_consumer PROBES.json CHAIN.ktx2\n");
    return 2;
  }
  try {
    const rt::ProbeFile probes = rt::ProbeFile::Read(argv[1]);
    const rt::Rgb e = probes.Irradiance(0, {0, 1.5, 0}, {0, 1, 0});
    const rt::CubeChain chain = rt::CubeChain::Read(argv[2]);
    const rt::Rgb l = chain.Sample({0, 1, 0}, 0.5);
    if (!(e[0] > 0) || !std::isfinite(l[0]) || probes.ProbeCount() == 0 || chain.Levels() < 2) return 1;
    std::printf("runtime consumer ok: %zu probes, E(up) = %.4g lux, %d chain levels\n", probes.ProbeCount(), e[1], chain.Levels());
  } catch (const rt::Error& error) {
    std::fprintf(stderr, "runtime_consumer: %s\n", error.what());
    return 1;
  }
  return 0;
}

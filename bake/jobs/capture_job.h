#pragma once
// `probebake capture`: a reflection probe of a glTF scene at a point, written as a cube (KTX2 /
// DDS, or any layout `convert` writes), and with a prefilter output its roughness chain too.
#include <string>
#include <vector>

#include "probebake/formats/bake_description.h"
#include "bake/jobs/prefilter_job.h"

namespace probebake {

struct CaptureSpec {
  std::string scenePath, output, prefilterOutput;
  BakeDescription bake;
  Vec3 at{0, 0, 0};
  int size = 128, samples = 64;
  std::optional<EnvStorage> to;  // default: cube for .ktx2/.dds, else lat-long
  PrefilterOptions prefilter;
};

struct CaptureReport {
  std::vector<std::string> written, warnings;
  double seconds = 0;
};

CaptureReport RunCapture(const CaptureSpec& spec);

}  // namespace probebake

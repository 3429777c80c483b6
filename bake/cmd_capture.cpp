// probebake capture SCENE --at x,y,z -o OUT: a reflection probe of a glTF scene.
#include <nlohmann/json.hpp>

#include <iostream>

#include "bake/command.h"
#include "bake/enum_flags.h"
#include "bake/forward.h"
#include "bake/scene_flags.h"
#include "probebake/core/error.h"
#include "probebake/formats/bake_description.h"
#ifndef PROBEBAKE_FORWARD_BAKE
#include "bake/jobs/capture_job.h"
#endif

namespace probebake::cli {
namespace {

struct CaptureFlags {
  std::string scene, output, at, to, prefilter, model = "ggx";
  int size = 128, samples = 64, prefilterSamples = 0;
  SceneLightFlags lighting;
  CommonFlags common;
};

#ifndef PROBEBAKE_FORWARD_BAKE
int RunCaptureCommand(const CaptureFlags& f) {
  const auto threadLimit = LimitThreads(f.common.threads);
  CaptureSpec spec;
  spec.scenePath = f.scene;
  spec.output = f.output;
  spec.prefilterOutput = f.prefilter;
  spec.bake = DescriptionWithFlags(f.lighting);
  spec.at = ParseVec3(f.at, "--at");
  CheckPosition(spec.at, "--at " + f.at);
  spec.size = f.size;
  spec.samples = f.samples;
  spec.to = OptionalLayoutFlag("--to", f.to);
  spec.prefilter.model = ModelFlag(f.model);
  spec.prefilter.samples = f.prefilterSamples;
  const CaptureReport r = RunCapture(spec);
  for (const std::string& w : r.warnings) Warn("capture", w, f.common);
  WarnHalfClamps("capture", f.common);
  if (f.common.json) {
    nlohmann::json j;
    j["written"] = r.written;
    j["seconds"] = r.seconds;
    std::cout << j.dump() << "\n";
  } else if (!f.common.quiet) {
    for (const std::string& file : r.written) std::cout << file << "\n";
    if (f.common.verbose) std::cerr << "probebake capture: " << r.seconds << " s\n";
  }
  return 0;
}

#endif

}  // namespace

Command RegisterCapture(CLI::App& app) {
  auto f = std::make_shared<CaptureFlags>();
  CLI::App* sub = app.add_subcommand("capture", "Render a reflection probe of a glTF scene at a point into a cube");
  sub->add_option("scene", f->scene, "The glTF scene (.gltf or .glb)")->required();
  sub->add_option("--at", f->at, "The probe's position x,y,z")->required();
  sub->add_option("-o,--output", f->output, "The capture: .ktx2/.dds cube, or an image in --to's layout")->required();
  sub->add_option("--to", f->to, "Output layout (default: cube for .ktx2/.dds, else latlong)");
  sub->add_option("--size", f->size, "Cube face edge")->capture_default_str()->check(Within(limits::kCaptureSize));
  sub->add_option("--samples", f->samples, "Rays per texel")->capture_default_str()->check(Within(limits::kCaptureSamples));
  sub->add_option("--prefilter", f->prefilter, "Also write the capture's roughness chain (as probebake prefilter writes it)");
  sub->add_option("--model", f->model, "Lobe of the chain: ggx, phong, blinn")->capture_default_str();
  sub->add_option("--prefilter-samples", f->prefilterSamples,
                  "Lobe samples per texel of the chain's importance sampler (0: the convolution, as prefilter does)")
      ->capture_default_str()
      ->check(Within(limits::kPrefilterSamples));
  AddSceneLightFlags(*sub, f->lighting);
  AddCommonFlags(*sub, f->common, true);
#ifdef PROBEBAKE_FORWARD_BAKE
  return {sub, [f] {
            (void)f;
            return RunInBaker();
          }};  // f must outlive parsing: CLI11 writes into it
#else
  return {sub, [f] { return RunCaptureCommand(*f); }};
#endif
}

}  // namespace probebake::cli

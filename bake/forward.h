#pragma once
// The `probes` and `capture` commands run in a second executable, probebake-bake, the only one
// that links Embree and tinygltf: loading them costs ~8 ms at every process start (measured),
// which `convert`, `info` and `sh`, run once per asset by build pipelines, must not pay. The
// light `probebake` parses and checks the command line, then replaces itself with probebake-bake
// (same arguments, same process: exit status and Ctrl-C behave as if it had run the bake itself).
namespace probebake::cli {

void RememberArguments(int argc, char** argv);
// Does not return on success; throws probebake::Error when probebake-bake cannot be run.
int RunInBaker();

}  // namespace probebake::cli

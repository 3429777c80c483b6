#pragma once
// `--shard K/N | auto | auto/N`: which share of a split job this process runs (lib/core/shard.h).
// `auto` takes the share from the scheduler that started the process:
//   Slurm job arrays: SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT;
//   Kubernetes Indexed Jobs: JOB_COMPLETION_INDEX, of N given as `auto/N` (the Job's completions),
//   since Kubernetes does not put the count in the environment.
#include <CLI/CLI.hpp>

#include <string>

#include "probebake/core/shard.h"

namespace probebake::cli {

// Throws UsageError naming --shard and what is wrong.
Shard ParseShard(const std::string& text);

// Adds --shard to a command.
void AddShardFlag(CLI::App& sub, std::string& text, const std::string& what);

}  // namespace probebake::cli

#include "bake/shard_flag.h"

#include <algorithm>
#include <cstdlib>

#include "probebake/core/error.h"

namespace probebake::cli {
namespace {

constexpr int kMostShards = 1 << 20;
constexpr long kNone = -1;  // not given, or not a whole number

long Integer(const std::string& text) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return kNone;
  return std::stol(text);
}

long Environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? Integer(value) : kNone;
}

Shard Checked(long index, long count, const std::string& text, const std::string& from) {
  if (count < 1 || count > kMostShards)
    throw UsageError("--shard " + text + ": the number of shards" + from + " must be from 1 to " + std::to_string(kMostShards));
  if (index < 0 || index >= count)
    throw UsageError("--shard " + text + ": shard " + std::to_string(index) + from + " is not one of 0 to " + std::to_string(count - 1));
  return {int(index), int(count)};
}

Shard FromScheduler(const std::string& text, long count) {
  if (const long task = Environment("SLURM_ARRAY_TASK_ID"); task != kNone) {
    const long first = std::max(Environment("SLURM_ARRAY_TASK_MIN"), 0L);
    const long tasks = count != kNone ? count : Environment("SLURM_ARRAY_TASK_COUNT");
    if (tasks == kNone) throw UsageError("--shard " + text + ": SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not; give --shard auto/N");
    return Checked(task - first, tasks, text, " (from SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN)");
  }
  if (const long index = Environment("JOB_COMPLETION_INDEX"); index != kNone) {
    if (count == kNone) throw UsageError("--shard " + text + ": in a Kubernetes Indexed Job give the Job's completions as --shard auto/N");
    return Checked(index, count, text, " (from JOB_COMPLETION_INDEX)");
  }
  throw UsageError("--shard " + text + ": neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set (give --shard K/N)");
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  const std::string first = text.substr(0, slash);
  const long count = slash == std::string::npos ? kNone : Integer(text.substr(slash + 1));
  if (slash != std::string::npos && count == kNone) throw UsageError("--shard " + text + ": N in K/N must be a whole number");
  if (first == "auto") return FromScheduler(text, count);
  const long index = Integer(first);
  if (index == kNone || count == kNone) throw UsageError("--shard " + text + ": give K/N (shard K of N, from 0), auto or auto/N");
  return Checked(index, count, text, "");
}

void AddShardFlag(CLI::App& sub, std::string& text, const std::string& what) {
  sub.add_option("--shard", text,
                 "Run only shard K of N (K/N, from 0; auto or auto/N from Slurm's or Kubernetes' environment) of " + what +
                     " and write a part file for 'probebake merge'");
}

}  // namespace probebake::cli

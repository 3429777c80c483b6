#pragma once
// What the shard tests share: running every shard of a job as a separate process, as GNU parallel
// or a scheduler would, and naming the parts on a merge command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "test_support.h"

namespace probebake::testing {

// Runs `probebake ARGS --shard k/n -o DIR/TAG.k.part` for k = 0 … n−1; returns the parts in a
// shuffled order (merge must not depend on it).
inline std::vector<std::string> RunShards(const std::string& args, int n, const TempDir& dir, const std::string& tag) {
  std::vector<std::string> parts;
  for (int k = 0; k < n; ++k) {
    const std::string part = dir / (tag + "." + std::to_string(k) + ".part");
    const auto r = RunProbebake(args + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " -o " + Quote(part));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    parts.push_back(part);
  }
  std::shuffle(parts.begin(), parts.end(), std::mt19937(n));
  return parts;
}

// " 'a' 'b' …", to follow "merge" on a command line.
inline std::string JoinedPaths(const std::vector<std::string>& paths) {
  std::string text;
  for (const std::string& p : paths) text.append(" ").append(Quote(p));  // not " " + Quote(p): a g++ 12 -Wrestrict false positive
  return text;
}

}  // namespace probebake::testing

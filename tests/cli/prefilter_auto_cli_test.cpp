// `probebake prefilter --size auto --levels auto`: the choice reported on stderr and in --json,
// and kept in the KTX2's key/value data.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace probebake {
namespace {

using testing::Quote;
using testing::RunProbebake;
using testing::TempDir;

TEST(CliPrefilterAuto, ReportsAndKeepsTheChoice) {
  TempDir dir;
  const std::string in = Quote(testing::SourcePath("examples/courtyard.exr"));
  // The map's own face is 256; levels are chosen at the size chosen (kept small here: a chain per count).
  const auto r = RunProbebake("prefilter " + in + " --size auto --levels auto --error 0.5 --json -o " + Quote(dir / "c.ktx2"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("--size auto:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--levels auto:"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const int size = j["size"], levels = j["levels"];
  EXPECT_EQ(size & (size - 1), 0) << size;
  EXPECT_LE(size, j["auto_size"]["resolution"].get<int>());
  EXPECT_LE(j["auto_size"]["error"].get<double>(), 0.5);
  EXPECT_LE(j["auto_levels"]["error"].get<double>(), 0.5);
  EXPECT_LT(size, 256);  // at 50% some coarser face will do
  EXPECT_GE(levels, 2);
  const std::string ktx = testing::FileText(dir / "c.ktx2");
  EXPECT_NE(ktx.find("probebake.auto_size"), std::string::npos);
  EXPECT_NE(ktx.find("probebake.auto_levels"), std::string::npos);
  // A tighter target never picks a smaller face.
  const auto tight = RunProbebake("prefilter " + in + " --size auto --levels 2 --error 0.05 --json -o " + Quote(dir / "d.ktx2"));
  ASSERT_EQ(tight.exitCode, 0) << tight.err;
  EXPECT_GE(nlohmann::json::parse(tight.out)["size"].get<int>(), size);
  EXPECT_EQ(RunProbebake("prefilter " + in + " --size big -o " + Quote(dir / "e.ktx2")).exitCode, 2);
  EXPECT_EQ(RunProbebake("prefilter " + in + " --error 0.1 -o " + Quote(dir / "e.ktx2")).exitCode, 2);
}

}  // namespace
}  // namespace probebake

// The runtime readers' fuzz findings (tests/fuzz/regressions/runtime_*), replayed with the normal
// build: each must read, or fail with runtime::Error on one line naming the file.
#include <gtest/gtest.h>

#include <probebake/runtime/cube_chain.h>
#include <probebake/runtime/error.h>
#include <probebake/runtime/probe_file.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
namespace rt = probebake::runtime;

TEST(RuntimeFuzzFindings, FailCleanly) {
  int replayed = 0;
  for (const char* target : {"runtime_probes", "runtime_ktx2"}) {
    const fs::path dir = testing::SourcePath(std::string("tests/fuzz/regressions/") + target);
    if (!fs::exists(dir)) continue;
    for (const auto& input : fs::directory_iterator(dir)) {
      SCOPED_TRACE(input.path().string());
      testing::TempDir tmp;
      const std::string bytes = testing::FileText(input.path());
      std::string name;
      if (std::string(target) == "runtime_probes") {  // NAME.json, a NUL byte, NAME.bin
        const size_t nul = bytes.find('\0');
        name = tmp / "finding.json";
        std::ofstream(name, std::ios::binary) << bytes.substr(0, nul);
        std::ofstream(tmp / "finding.bin", std::ios::binary) << (nul == std::string::npos ? "" : bytes.substr(nul + 1));
      } else {
        name = tmp / "finding.ktx2";
        std::ofstream(name, std::ios::binary) << bytes;
      }
      try {
        if (std::string(target) == "runtime_probes") (void)rt::ProbeFile::Read(name);
        else (void)rt::CubeChain::Read(name);
      } catch (const rt::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(tmp.Path().string() + "/finding."), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_EQ(what.find('\r'), std::string::npos) << what;
      }
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0);  // at least the committed roughness_value_with_line_breaks.ktx2
}

}  // namespace
}  // namespace probebake

// The output path in-process: a batch's files appear only when it commits and vanish with it
// otherwise, inputs are refused, a replaced file keeps its permissions, and messages name outputs.
#include "probebake/formats/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "probebake/core/error.h"
#include "test_support.h"

namespace probebake {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

void Fill(const AtomicFile& f, const std::string& text) { std::ofstream(f.TempPath()) << text; }

size_t EntryCount(const TempDir& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.Path())) ++n;
  return n;
}

TEST(AtomicFile, ABatchRenamesItsFilesOnlyWhenItCommits) {
  TempDir dir;
  const std::string a = dir / "a.txt", b = dir / "b.txt";
  {
    OutputBatch batch;
    AtomicFile fa(a), fb(b);
    Fill(fa, "a");
    Fill(fb, "b");
    fa.Commit();
    fb.Commit();
    EXPECT_EQ(fa.FinalPath(), a);
    EXPECT_FALSE(fs::exists(a)) << "handed to the batch, not renamed yet";
    batch.Commit();
    EXPECT_TRUE(fs::exists(a));
    EXPECT_TRUE(fs::exists(b));
  }
  EXPECT_EQ(EntryCount(dir), 2u);
  {
    OutputBatch batch;
    AtomicFile fa(a);
    Fill(fa, "new");
    fa.Commit();
  }  // never committed: a run that failed after writing
  std::ifstream in(a);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "a");
  EXPECT_EQ(EntryCount(dir), 2u) << "no temporary left";
}

TEST(AtomicFile, RefusesAnInputAndKeepsTheReplacedFilesPermissions) {
  TempDir dir;
  const std::string in = dir / "in.txt", out = dir / "out.txt";
  std::ofstream(in) << "input";
  ProtectInput(in);
  EXPECT_THROW(AtomicFile{in}, UsageError);
  std::ofstream(out) << "old";
  chmod(out.c_str(), 0640);
  AtomicFile f(out);
  Fill(f, "new");
  f.Commit();
  struct stat st;
  ASSERT_EQ(stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  // A new file: 0666 less the umask, not mkstemps' 0600.
  const std::string fresh = dir / "fresh.txt";
  AtomicFile g(fresh);
  Fill(g, "new");
  g.Commit();
  const mode_t mask = umask(022);
  umask(mask);
  ASSERT_EQ(stat(fresh.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666u & ~mask);
}

TEST(AtomicFile, MessagesNameTheOutputNotTheTemporary) {
  TempDir dir;
  const std::string out = dir / "sky.exr";
  AtomicFile f(out);
  EXPECT_NE(f.TempPath(), out);
  EXPECT_EQ(NameOutputsNotTemporaries("cannot write '" + f.TempPath() + "': No space left on device"),
            "cannot write '" + out + "': No space left on device");
}

}  // namespace
}  // namespace probebake

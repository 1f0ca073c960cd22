// Issue 19, item 3: one writer per output directory, and no empty one.
// common/output_directory locks DIR/.malt.lock with flock; a second holder
// (another open file description, as another process has) is refused and
// told who holds it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "files_scratch.hpp"
#include "output_directory.hpp"

namespace {
using namespace hostile;

TEST(FilesOutputDirectory, ASecondWriterIsRefusedAndToldWhoHoldsIt) {
  const std::string scratch = scratch_dir("lock");
  const std::string dir = scratch + "/run";
  malt::OutputDirectory first, second;
  std::string error;
  ASSERT_TRUE(first.open(dir, "malt-sim run", error)) << error;
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_FALSE(second.open(dir, "malt-sim run", error));
  EXPECT_TRUE(second.in_use());
  EXPECT_NE(error.find(dir + ": the output directory is in use by pid " + std::to_string(::getpid()) +
                       ", malt-sim run"),
            std::string::npos)
      << error;
  EXPECT_FALSE(second.open(dir + "/", "malt replay", error)) << "a trailing slash is the same directory";
  fs::remove_all(scratch);
}

TEST(FilesOutputDirectory, TheLockIsFreeAgainOnceItsHolderIsGone) {
  const std::string dir = scratch_dir("lock_release");
  std::string error;
  {
    malt::OutputDirectory first;
    ASSERT_TRUE(first.open(dir, "first", error)) << error;
  }
  malt::OutputDirectory again;
  EXPECT_TRUE(again.open(dir, "again", error)) << error;
  EXPECT_FALSE(again.in_use());
  EXPECT_EQ(again.file("run.lcm"), dir + "/run.lcm");
  fs::remove_all(dir);
}

TEST(FilesOutputDirectory, AnEmptyNameIsRefused) {
  malt::OutputDirectory d;
  std::string error;
  EXPECT_FALSE(d.open("", "malt-sim run", error));
  EXPECT_FALSE(d.in_use());
  EXPECT_NE(error.find("empty output directory name"), std::string::npos) << error;
}

TEST(FilesOutputDirectory, ALockFileThatIsNotAFileIsRefusedWithoutAWait) {
  const std::string dir = scratch_dir("lock_fifo");
  ASSERT_EQ(::mkfifo((dir + "/" + malt::kOutputLockName).c_str(), 0600), 0);
  malt::OutputDirectory d;
  std::string error;
  EXPECT_FALSE(d.open(dir, "malt-sim run", error));
  EXPECT_NE(error.find("is a FIFO, not a regular file"), std::string::npos) << error;
  fs::remove_all(dir);
}

TEST(FilesOutputDirectory, AFileInTheDirectorysPlaceIsAnError) {
  const std::string dir = scratch_dir("lock_blocked");
  put(dir + "/taken", "x");
  malt::OutputDirectory d;
  std::string error;
  EXPECT_FALSE(d.open(dir + "/taken", "malt-sim run", error));
  EXPECT_NE(error.find(dir + "/taken"), std::string::npos) << error;
  fs::remove_all(dir);
}

TEST(FilesOutputDirectory, ARelativeNameIsTakenAgainstTheWorkingDirectory) {
  const std::string cwd = fs::current_path().string();
  EXPECT_EQ(malt::absolute_directory("out/sim/./tiny/"), cwd + "/out/sim/tiny");
  EXPECT_EQ(malt::absolute_directory("/abs/x"), "/abs/x");
  EXPECT_EQ(malt::absolute_directory(""), "");
}

}  // namespace

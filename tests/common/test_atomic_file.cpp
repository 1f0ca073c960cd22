// The atomic file writer: the new content appears whole under the real name
// or not at all, no temp file is left behind, and failures name the path and
// the operating system's reason.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "atomic_file.hpp"

namespace {
namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, empty directory per test.
std::string scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("malt_atomic_file_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

TEST(AtomicFile, WritesTheContentAndLeavesNoTemp) {
  const std::string dir = scratch_dir("writes");
  const std::string path = dir + "/out.txt";
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(path, std::string_view("hello\n"), error)) << error;
  EXPECT_EQ(slurp(path), "hello\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, ContentLargerThanTheBufferArrivesWhole) {
  const std::string dir = scratch_dir("large");
  const std::string path = dir + "/big.bin";
  std::string content;
  for (int i = 0; i < 300000; ++i) content.push_back(static_cast<char>(i * 7 + i / 256));
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(
      path, [&](std::ostream& out, std::string&) {
        for (std::size_t at = 0; at < content.size(); at += 1000) out << content.substr(at, 1000);
        return true;
      },
      error))
      << error;
  EXPECT_EQ(slurp(path), content);
  fs::remove_all(dir);
}

TEST(AtomicFile, OldContentStaysUntilCommitThenIsReplacedWhole) {
  const std::string dir = scratch_dir("replace");
  const std::string path = dir + "/state.txt";
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(path, std::string_view("old"), error)) << error;
  malt::AtomicFile file;
  ASSERT_TRUE(file.open(path, error)) << error;
  file.out() << "new content, longer than the old";
  file.out().flush();
  EXPECT_EQ(slurp(path), "old");  // a reader meanwhile sees the old file whole
  EXPECT_TRUE(fs::exists(path + ".tmp"));
  ASSERT_TRUE(file.commit(error)) << error;
  EXPECT_EQ(slurp(path), "new content, longer than the old");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  fs::remove_all(dir);
}

TEST(AtomicFile, AnAbandonedWriteLeavesTheOldFileAndNoTemp) {
  const std::string dir = scratch_dir("abandon");
  const std::string path = dir + "/state.txt";
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(path, std::string_view("old"), error)) << error;
  {
    malt::AtomicFile file;
    ASSERT_TRUE(file.open(path, error)) << error;
    file.out() << "half";
  }  // destroyed without commit: a failed or interrupted writer
  EXPECT_EQ(slurp(path), "old");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_FALSE(malt::write_file_atomically(
      path, [](std::ostream& out, std::string& why) {
        out << "partial";
        why = "the body gave up";
        return false;
      },
      error));
  EXPECT_EQ(error, "the body gave up");
  EXPECT_EQ(slurp(path), "old");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  fs::remove_all(dir);
}

// A write that the OS refuses (here: over the file-size limit, EFBIG, as a
// full disk gives ENOSPC) fails the commit with its reason; the old file stays.
TEST(AtomicFile, AFailedWriteIsReportedWithTheOsReason) {
  const std::string dir = scratch_dir("efbig");
  const std::string path = dir + "/state.txt";
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(path, std::string_view("old"), error)) << error;
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  rlimit small = before;
  small.rlim_cur = 4096;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const bool ok = malt::write_file_atomically(path, std::string(200000, 'x'), error);
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(ok);
  EXPECT_NE(error.find(path + ".tmp: write failed: File too large"), std::string::npos) << error;
  EXPECT_EQ(slurp(path), "old");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  fs::remove_all(dir);
}

TEST(AtomicFile, AMissingDirectoryIsAnErrorNamingThePathAndTheReason) {
  const std::string dir = scratch_dir("missing");
  const std::string path = dir + "/no/such/dir/out.txt";
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(path, std::string_view("x"), error));
  EXPECT_NE(error.find(path + ".tmp"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir + "/no"));  // writing never creates directories by itself
  fs::remove_all(dir);
}

TEST(AtomicFile, AFileInPlaceOfTheDirectoryIsAnError) {
  const std::string dir = scratch_dir("notdir");
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(dir + "/plain", std::string_view("x"), error)) << error;
  EXPECT_FALSE(malt::write_file_atomically(dir + "/plain/out.txt", std::string_view("x"), error));
  EXPECT_NE(error.find(dir + "/plain/out.txt.tmp"), std::string::npos) << error;
  EXPECT_NE(error.find("Not a directory"), std::string::npos) << error;
  fs::remove_all(dir);
}

TEST(AtomicFile, AReadOnlyDirectoryIsAnError) {
  const std::string dir = scratch_dir("readonly");
  ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
  if (::access(dir.c_str(), W_OK) == 0) {  // root writes anyway
    ::chmod(dir.c_str(), 0755);
    fs::remove_all(dir);
    GTEST_SKIP() << "this user can write into a read-only directory";
  }
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(dir + "/out.txt", std::string_view("x"), error));
  EXPECT_NE(error.find(dir + "/out.txt.tmp"), std::string::npos) << error;
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  ::chmod(dir.c_str(), 0755);
  fs::remove_all(dir);
}

TEST(EnsureDirectory, CreatesEveryMissingParentAndAcceptsAnExistingOne) {
  const std::string dir = scratch_dir("mkdirs");
  const std::string deep = dir + "/a/b/c";
  std::string error;
  ASSERT_TRUE(malt::ensure_directory(deep, error)) << error;
  EXPECT_TRUE(fs::is_directory(deep));
  EXPECT_TRUE(malt::ensure_directory(deep, error)) << error;
  EXPECT_TRUE(malt::ensure_directory(deep + "/", error)) << error;
  EXPECT_TRUE(malt::ensure_directory("", error)) << error;  // the current directory
  ASSERT_TRUE(malt::write_file_atomically(deep + "/f.txt", std::string_view("ok"), error)) << error;
  EXPECT_EQ(slurp(deep + "/f.txt"), "ok");
  fs::remove_all(dir);
}

TEST(EnsureDirectory, AFileInTheWayIsAnErrorNamingTheDirectory) {
  const std::string dir = scratch_dir("blocked");
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(dir + "/taken", std::string_view("x"), error)) << error;
  EXPECT_FALSE(malt::ensure_directory(dir + "/taken", error));
  EXPECT_NE(error.find(dir + "/taken"), std::string::npos) << error;
  EXPECT_FALSE(malt::ensure_directory(dir + "/taken/below", error));
  EXPECT_NE(error.find(dir + "/taken/below"), std::string::npos) << error;
  fs::remove_all(dir);
}

}  // namespace

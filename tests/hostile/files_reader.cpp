// Issue 19, item 5: a directory is not an empty file. The one check every
// reader makes (common/input_file) takes a regular file, or a FIFO where
// the reader reads once, and refuses the rest before reading a byte.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <future>
#include <string>

#include "files_scratch.hpp"
#include "input_file.hpp"

namespace {
using namespace hostile;
using malt::InputKind;

TEST(FilesReader, ADirectoryIsRefusedByName) {
  const std::string dir = scratch_dir("reader_dir");
  std::string error, text;
  for (InputKind kind : {InputKind::regular_file, InputKind::file_or_fifo}) {
    EXPECT_FALSE(malt::read_input_file(dir, "scene file", kind, text, error));
    EXPECT_NE(error.find(dir + ": cannot read the scene file: it is a directory"), std::string::npos) << error;
    EXPECT_FALSE(malt::check_input_file(dir, "scene file", kind, error));
  }
  fs::remove_all(dir);
}

TEST(FilesReader, ACharacterDeviceIsRefused) {
  std::string error, text;
  EXPECT_FALSE(malt::read_input_file("/dev/null", "node configuration", InputKind::file_or_fifo, text, error));
  EXPECT_NE(error.find("/dev/null: cannot read the node configuration: it is a character device"), std::string::npos)
      << error;
  // /dev/zero would never end: refused before the first read.
  EXPECT_FALSE(malt::read_input_file("/dev/zero", "scene file", InputKind::file_or_fifo, text, error));
}

TEST(FilesReader, AMissingFileNamesTheReason) {
  std::string error;
  EXPECT_FALSE(malt::check_input_file("/nonexistent/x.toml", "scene file", InputKind::file_or_fifo, error));
  EXPECT_NE(error.find("/nonexistent/x.toml: cannot read the scene file: No such file or directory"),
            std::string::npos)
      << error;
  EXPECT_FALSE(malt::check_input_file("", "scene file", InputKind::file_or_fifo, error));
  EXPECT_NE(error.find("no scene file named"), std::string::npos) << error;
}

TEST(FilesReader, AnUnreadableFileIsRefused) {
  const std::string dir = scratch_dir("reader_unreadable");
  const std::string path = dir + "/secret.toml";
  put(path, "x = 1\n");
  ::chmod(path.c_str(), 0);
  if (::access(path.c_str(), R_OK) == 0) {  // root reads anyway
    fs::remove_all(dir);
    GTEST_SKIP() << "this user can read a file without read permission";
  }
  std::string error;
  EXPECT_FALSE(malt::check_input_file(path, "scene file", InputKind::file_or_fifo, error));
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  fs::remove_all(dir);
}

TEST(FilesReader, ARegularFileIsReadWhole) {
  const std::string dir = scratch_dir("reader_file");
  const std::string path = dir + "/big.bin";
  const std::string content(300000, 'c');
  put(path, content);
  std::string error, text;
  ASSERT_TRUE(malt::read_input_file(path, "checkpoint", InputKind::regular_file, text, error)) << error;
  EXPECT_EQ(text, content);
  fs::remove_all(dir);
}

// A FIFO where documented (read once), and only there.
TEST(FilesReader, AFifoIsReadWhereAllowedAndRefusedElsewhere) {
  const std::string dir = scratch_dir("reader_fifo");
  const std::string path = dir + "/pipe";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  std::string error, text;
  EXPECT_FALSE(malt::check_input_file(path, "checkpoint", InputKind::regular_file, error));
  EXPECT_NE(error.find("it is a FIFO, not a regular file"), std::string::npos) << error;
  auto writer = std::async(std::launch::async, [&] { put(path, "[scene]\nname = \"piped\"\n"); });
  ASSERT_TRUE(malt::read_input_file(path, "scene file", InputKind::file_or_fifo, text, error)) << error;
  writer.get();
  EXPECT_EQ(text, "[scene]\nname = \"piped\"\n");
  fs::remove_all(dir);
}

}  // namespace

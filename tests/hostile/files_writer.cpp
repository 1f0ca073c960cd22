// Issue 19, item 1: only regular files are replaced. The single writer
// (common/atomic_file) refuses a directory, socket or dangling link at the
// output path, writes a FIFO or character device in place instead of
// renaming over it, reports every failure with the path and the OS's
// reason, and never leaves PATH.tmp behind, not even past ulimit -f.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <csignal>
#include <cstring>
#include <future>
#include <string>

#include "atomic_file.hpp"
#include "files_scratch.hpp"

namespace {
using namespace hostile;

TEST(FilesWriter, ADirectoryAtThePathIsRefusedAndKept) {
  const std::string dir = scratch_dir("dir_at_path");
  const std::string path = dir + "/out.csv";
  fs::create_directory(path);
  put(path + "/inside", "kept");
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(path, std::string_view("x"), error));
  EXPECT_NE(error.find(path + ": is a directory, not a regular file; refusing to replace it"), std::string::npos)
      << error;
  EXPECT_EQ(kind_of(path), S_IFDIR);
  EXPECT_EQ(slurp(path + "/inside"), "kept");
  EXPECT_EQ(temp_files_in(dir), "");
  fs::remove_all(dir);
}

TEST(FilesWriter, ASocketAtThePathIsRefused) {
  const std::string dir = scratch_dir("socket_at_path");
  const std::string path = dir + "/s";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof addr.sun_path) << "scratch path too long for a socket";
  std::strcpy(addr.sun_path, path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0) << std::strerror(errno);
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(path, std::string_view("x"), error));
  EXPECT_NE(error.find("is a socket"), std::string::npos) << error;
  EXPECT_EQ(kind_of(path), S_IFSOCK);
  ::close(fd);
  fs::remove_all(dir);
}

// A FIFO is written in place: the reader gets the bytes, the FIFO stays.
TEST(FilesWriter, AFifoIsWrittenInPlaceNotRenamedOver) {
  const std::string dir = scratch_dir("fifo");
  const std::string path = dir + "/pipe";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  auto reader = std::async(std::launch::async, [&] { return slurp(path); });
  // The writer may open before the reader thread does: retry the ENXIO.
  std::string error;
  bool ok = false;
  for (int attempt = 0; attempt < 500 && !ok; ++attempt) {
    ok = malt::write_file_atomically(path, std::string_view("depth,force\n"), error);
    if (!ok) ::usleep(10000);
  }
  EXPECT_TRUE(ok) << error;
  EXPECT_EQ(reader.get(), "depth,force\n");
  EXPECT_EQ(kind_of(path), S_IFIFO);
  EXPECT_EQ(temp_files_in(dir), "");
  fs::remove_all(dir);
}

TEST(FilesWriter, AFifoThatNobodyReadsIsAnErrorNotAWait) {
  const std::string dir = scratch_dir("fifo_no_reader");
  const std::string path = dir + "/pipe";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(path, std::string_view("x"), error));
  EXPECT_NE(error.find(path + ": a FIFO that no process is reading"), std::string::npos) << error;
  EXPECT_EQ(kind_of(path), S_IFIFO);
  fs::remove_all(dir);
}

// `malt predict --csv /dev/null` used to rename its temp file over the
// device. Here on a copy of /dev/null (mknod), so that a regression
// replaces the copy only.
TEST(FilesWriter, ACharacterDeviceIsWrittenInPlace) {
  const std::string dir = scratch_dir("null");
  const std::string null = device_copy(dir, "null", 1, 3);
  if (null.empty()) {
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot make a device node here (needs root and a mount without nodev)";
  }
  std::string error;
  EXPECT_TRUE(malt::write_file_atomically(null, std::string(100000, 'x'), error)) << error;
  EXPECT_EQ(kind_of(null), S_IFCHR);
  EXPECT_EQ(temp_files_in(dir), "");
  fs::remove_all(dir);
}

// /dev/full fails every write with ENOSPC: the error names the device and
// the reason, and the device is still a device.
TEST(FilesWriter, AFullDeviceIsReportedWithENOSPC) {
  const std::string dir = scratch_dir("full");
  std::string full = device_copy(dir, "full", 1, 7);
  if (full.empty()) {
    // Without root /dev cannot be written into, so the real device is safe
    // from a writer that would rename over it.
    if (::geteuid() == 0) {
      fs::remove_all(dir);
      GTEST_SKIP() << "root, but no device node can be made here; /dev/full itself is not risked";
    }
    full = "/dev/full";
  }
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(full, std::string(1000, 'x'), error));
  EXPECT_NE(error.find(full + ": write failed: No space left on device"), std::string::npos) << error;
  EXPECT_EQ(kind_of(full), S_IFCHR);
  fs::remove_all(dir);
}

TEST(FilesWriter, ALinkToNothingIsRefused) {
  const std::string dir = scratch_dir("dangling");
  const std::string path = dir + "/out.csv";
  fs::create_symlink(dir + "/nowhere", path);
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(path, std::string_view("x"), error));
  EXPECT_NE(error.find("symbolic link to nothing"), std::string::npos) << error;
  EXPECT_EQ(kind_of(path), S_IFLNK);
  EXPECT_FALSE(fs::exists(dir + "/nowhere"));
  fs::remove_all(dir);
}

// A link to /dev/null is the device's case, not the link's: written in place.
TEST(FilesWriter, ALinkToADeviceIsWrittenInPlace) {
  const std::string dir = scratch_dir("link_to_device");
  const std::string null = device_copy(dir, "null", 1, 3);
  if (null.empty()) {
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot make a device node here (needs root and a mount without nodev)";
  }
  const std::string path = dir + "/out.csv";
  fs::create_symlink(null, path);
  std::string error;
  EXPECT_TRUE(malt::write_file_atomically(path, std::string_view("x"), error)) << error;
  EXPECT_EQ(kind_of(path), S_IFLNK);
  EXPECT_EQ(kind_of(null), S_IFCHR);
  fs::remove_all(dir);
}

TEST(FilesWriter, ALinkToAFileReplacesTheFileAndKeepsTheLink) {
  const std::string dir = scratch_dir("link_to_file");
  fs::create_directory(dir + "/real");
  put(dir + "/real/results.csv", "old");
  const std::string path = dir + "/results.csv";
  fs::create_symlink("real/results.csv", path);
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(path, std::string_view("new"), error)) << error;
  EXPECT_EQ(kind_of(path), S_IFLNK);
  EXPECT_EQ(slurp(dir + "/real/results.csv"), "new");
  EXPECT_EQ(temp_files_in(dir), "");
  EXPECT_EQ(temp_files_in(dir + "/real"), "");
  fs::remove_all(dir);
}

// Whatever sits at PATH.tmp is not blindly opened: a FIFO there would block
// the open for ever, a directory would fail obscurely.
TEST(FilesWriter, SomethingOtherThanAFileAtTheTempPathIsRefused) {
  const std::string dir = scratch_dir("tmp_in_the_way");
  const std::string path = dir + "/bus.log";
  put(path, "old");
  ASSERT_EQ(::mkfifo((path + ".tmp").c_str(), 0600), 0);
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically(path, std::string_view("new"), error));
  EXPECT_NE(error.find(path + ".tmp: is a FIFO, not a regular file"), std::string::npos) << error;
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(kind_of(path + ".tmp"), S_IFIFO);  // not ours to remove
  fs::remove_all(dir);
}

TEST(FilesWriter, AStaleTempFileFromACrashIsReusedAndRemoved) {
  const std::string dir = scratch_dir("stale_tmp");
  const std::string path = dir + "/run.lcm";
  put(path + ".tmp", "half of a crashed write");
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(path, std::string_view("whole"), error)) << error;
  EXPECT_EQ(slurp(path), "whole");
  EXPECT_EQ(temp_files_in(dir), "");
  fs::remove_all(dir);
}

// Past the file-size limit (ulimit -f) the kernel raises SIGXFSZ, which
// used to kill the program mid-write and leave PATH.tmp (replay's
// bus.log.tmp, synth's runs.lcm.tmp, validate's validation.md.tmp). The
// writer ignores the signal: the write fails with EFBIG, which is reported
// and cleaned up. In a child process, with SIGXFSZ at its default action.
TEST(FilesWriter, AWritePastTheFileSizeLimitIsReportedAndLeavesNoTemp) {
  const std::string dir = scratch_dir("efbig");
  const std::string path = dir + "/bus.log";
  put(path, "old");
  EXPECT_EXIT(
      {
        std::signal(SIGXFSZ, SIG_DFL);
        rlimit small{};
        ::getrlimit(RLIMIT_FSIZE, &small);
        small.rlim_cur = 4096;
        ::setrlimit(RLIMIT_FSIZE, &small);
        std::string error;
        const bool ok = malt::write_file_atomically(path, std::string(200000, 'x'), error);
        const bool reported = error.find(path + ".tmp: write failed: File too large") != std::string::npos;
        std::fprintf(stderr, "%s\n", error.c_str());
        std::exit(!ok && reported && slurp(path) == "old" && !fs::exists(path + ".tmp") ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "File too large");
  fs::remove_all(dir);
}

// A real full disk: a 64 KiB tmpfs (root only; skipped elsewhere).
TEST(FilesWriter, AFullDiskIsReportedWithENOSPCAndLeavesNoTemp) {
  const std::string dir = scratch_dir("enospc");
  const std::string mnt = dir + "/tiny";
  fs::create_directory(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0) {
    const std::string why = std::strerror(errno);
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot mount a 64 KiB tmpfs here (" << why << "); the ulimit -f test covers the same path";
  }
  const std::string path = mnt + "/checkpoint.bin";
  std::string error;
  ASSERT_TRUE(malt::write_file_atomically(path, std::string_view("old"), error)) << error;
  EXPECT_FALSE(malt::write_file_atomically(path, std::string(200000, 'x'), error));
  EXPECT_NE(error.find(path + ".tmp: write failed: No space left on device"), std::string::npos) << error;
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(temp_files_in(mnt), "");
  ::umount(mnt.c_str());
  fs::remove_all(dir);
}

TEST(FilesWriter, AnEmptyPathIsRefused) {
  std::string error;
  EXPECT_FALSE(malt::write_file_atomically("", std::string_view("x"), error));
  EXPECT_NE(error.find("empty output file name"), std::string::npos) << error;
}

}  // namespace

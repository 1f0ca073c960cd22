// Our LCM event-log reader and writer: round trip, truncation, corruption.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "lcmlog/event_log.hpp"

namespace {
std::string temp_path(const char* name) { return std::string(::testing::TempDir()) + name; }

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void spit(const std::string& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

void write_three(const std::string& path) {
  malt::lcmlog::EventLogWriter w;
  ASSERT_TRUE(w.open(path));
  for (int i = 0; i < 3; ++i) {
    const std::string payload = "payload-" + std::to_string(i);
    ASSERT_TRUE(w.write(1000 + i, "CHAN_" + std::to_string(i), payload.data(), payload.size()));
  }
  ASSERT_TRUE(w.commit());
}
}  // namespace

TEST(EventLog, RoundTrip) {
  const std::string path = temp_path("roundtrip.lcm");
  write_three(path);
  malt::lcmlog::EventLogReader r;
  ASSERT_TRUE(r.open(path));
  malt::lcmlog::Event ev;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(r.next(ev));
    EXPECT_EQ(ev.number, i);
    EXPECT_EQ(ev.utime, 1000 + i);
    EXPECT_EQ(ev.channel, "CHAN_" + std::to_string(i));
    EXPECT_EQ(std::string(ev.data.begin(), ev.data.end()), "payload-" + std::to_string(i));
  }
  EXPECT_FALSE(r.next(ev));
  EXPECT_TRUE(r.issues().empty());
}

TEST(EventLog, WriterIsAtomicUntilCommit) {
  const std::string path = temp_path("atomic.lcm");
  std::remove(path.c_str());
  {
    malt::lcmlog::EventLogWriter w;
    ASSERT_TRUE(w.open(path));
    ASSERT_TRUE(w.write(1, "X", "a", 1));
    // destroyed without commit: nothing appears under the real name
  }
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(EventLog, TruncatedTailIsReportedWithOffsetAndEarlierEventsSurvive) {
  const std::string path = temp_path("trunc.lcm");
  write_three(path);
  const std::string bytes = slurp(path);
  spit(path, bytes.substr(0, bytes.size() - 4));
  malt::lcmlog::EventLogReader r;
  ASSERT_TRUE(r.open(path));
  malt::lcmlog::Event ev;
  int n = 0;
  while (r.next(ev)) ++n;
  EXPECT_EQ(n, 2);
  ASSERT_EQ(r.issues().size(), 1u);
  EXPECT_NE(r.issues()[0].what.find("truncated"), std::string::npos);
  EXPECT_GT(r.issues()[0].offset, 0u);
}

TEST(EventLog, CorruptEventIsSkippedByResynchronising) {
  const std::string path = temp_path("corrupt.lcm");
  write_three(path);
  std::string bytes = slurp(path);
  const std::size_t second = bytes.find("\xED\xA1\xDA\x01", 4);
  ASSERT_NE(second, std::string::npos);
  bytes[second + 1] = 'X';  // break the second event's sync word
  spit(path, bytes);
  malt::lcmlog::EventLogReader r;
  ASSERT_TRUE(r.open(path));
  malt::lcmlog::Event ev;
  std::vector<std::string> channels;
  while (r.next(ev)) channels.push_back(ev.channel);
  EXPECT_EQ(channels, (std::vector<std::string>{"CHAN_0", "CHAN_2"}));
  ASSERT_FALSE(r.issues().empty());
  EXPECT_EQ(r.issues()[0].offset, second);
}

TEST(EventLog, MissingFileIsAClearError) {
  malt::lcmlog::EventLogReader r;
  EXPECT_FALSE(r.open("/nonexistent/dir/x.lcm"));
  EXPECT_NE(r.error().find("/nonexistent/dir/x.lcm"), std::string::npos);
}

// Hostile inputs (issue 19, item 7): replay survives timestamp jumps. The
// virtual clock never steps through a gap: a jump beyond the bound is a
// discontinuity, reported, after which the clock resynchronises; outputs
// are streamed to disk; a damaged DEM run header is never replaced by a
// silent default model.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "can/codec.hpp"
#include "node/node_config.hpp"
#include "replay/replay_engine.hpp"
#include "replay/replay_files.hpp"
#include "replay/replay_input.hpp"
#include "replay/replay_report.hpp"

namespace {
using namespace malt;
using namespace malt::replay;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

/// A DEPTH frame and its load-cell reading as candump lines, at a time
/// written exactly as given ("1.010000", "1000000000000000.000000").
std::string lines_at(const std::string& stamp, int i) {
  can::Frame load, depth;
  can::encode_measured_force(can::MeasuredForceMsg{10.0 * i, static_cast<std::uint8_t>(i & 15)}, load);
  can::address_tx(can::IdConfig{}, can::Message::measured_force, load);
  can::encode_depth(can::DepthMsg{0.0005 * i, 0.05, true, static_cast<std::uint8_t>(i & 15)}, depth);
  can::address_tx(can::IdConfig{}, can::Message::depth, depth);
  auto line = [&](const can::Frame& f) {
    std::string s = can::format_candump_line(can::LogFrame{0, "can0", f});
    return "(" + stamp + ")" + s.substr(s.find(')') + 1) + "\n";
  };
  return line(load) + line(depth);
}
std::string stamp(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", seconds);
  return buf;
}

/// Counts what a replay produces, keeping nothing.
struct CountingSink : Sink {
  long frames{0}, pairs{0};
  bool bus(const can::LogFrame&) override { return ++frames < 10000000; }
  bool pair(const Pair&) override {
    ++pairs;
    return true;
  }
};

Modeld default_model() {
  const node::FileConfig cfg;
  Modeld m;
  EXPECT_TRUE(Modeld::configure(cfg.soil, cfg.intruder, cfg.options, m).ok());
  return m;
}

// "One frame 1e5 s ahead discards the 98 frames after it as backwards,
// writes a 96 MB bus.log": now two discontinuities (there and back), every
// frame kept and answered, and the bus bounded by two silences of the bound.
TEST(InputsReplay, OneFrameFarAheadLosesNothingAfterIt) {
  std::string text;
  for (int i = 1; i <= 100; ++i) text += lines_at(stamp(i == 3 ? 1e5 : 1.0 + 0.01 * i), i);
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(write_temp("spike.log", text), can::IdConfig{}, OnError::skip, in, error)) << error;
  EXPECT_EQ(in.frames.size(), 200U);
  EXPECT_EQ(in.discontinuities, 2);
  ASSERT_GE(in.issues.size(), 2U);
  EXPECT_NE(in.issues[0].what.find("timestamp jumps by +99998.980000 s"), std::string::npos) << in.issues[0].what;
  EXPECT_NE(in.issues[0].where.find("spike.log:5"), std::string::npos) << in.issues[0].where;
  for (std::size_t k = 1; k < in.frames.size(); ++k) ASSERT_GE(in.frames[k].time, in.frames[k - 1].time) << k;
  EngineOptions opt;
  CountingSink sink;
  const Result r = run_replay(in.frames, default_model(), 0, opt, sink);
  EXPECT_EQ(r.depth_frames, 100);
  EXPECT_EQ(r.answered, 100);  // after each silence the node is stale, then fresh again
  // The inputs, one answer each, STATUS at 10 Hz over the ~21 s of virtual
  // clock and stale FORCE at 10 Hz through the two 10 s silences: ~710.
  EXPECT_LT(sink.frames, 200 + 100 + 230 + 210 + 50);
  EXPECT_EQ(r.clock_jumps, 0);  // the reader resynchronised: nothing left for the engine to jump
}

// "A log whose timestamps jump to 1e15 s never ends, and grows about
// 125 MB/s": such stamps overflow a microsecond count and are refused as
// bad lines; a jump to a huge but representable time is a discontinuity.
TEST(InputsReplay, TimestampsJumpingToHugeValuesEnd) {
  std::string text;
  for (int i = 1; i <= 20; ++i) text += lines_at(stamp(1.0 + 0.01 * i), i);
  for (int i = 21; i <= 40; ++i) text += lines_at("1000000000000000." + std::string("000000"), i);  // 1e15 s
  for (int i = 41; i <= 60; ++i) text += lines_at(stamp(5e12 + 0.01 * i), i);  // representable, far ahead
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(write_temp("huge.log", text), can::IdConfig{}, OnError::skip, in, error)) << error;
  EXPECT_EQ(in.frames.size(), 80U);
  EXPECT_EQ(in.discontinuities, 1);
  int out_of_range = 0;
  for (const auto& i : in.issues) out_of_range += i.what.find("timestamp out of range") != std::string::npos;
  EXPECT_EQ(out_of_range, 40);
  CountingSink sink;
  const Result r = run_replay(in.frames, default_model(), 0, EngineOptions{}, sink);
  EXPECT_EQ(r.depth_frames, 40);
  EXPECT_LT(sink.frames, 80 + 40 + 2 * 110 + 50);
}

// A library caller that hands the engine a gap directly: the engine ticks
// through at most max_gap of it and jumps the rest.
TEST(InputsReplay, TheEngineNeverTicksThroughMoreThanTheBound) {
  std::string text = lines_at(stamp(1.0), 1) + lines_at(stamp(1.01), 2);
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(write_temp("two.log", text), can::IdConfig{}, OnError::skip, in, error)) << error;
  ASSERT_EQ(in.frames.size(), 4U);
  for (std::size_t k = 2; k < 4; ++k) in.frames[k].time += 3600LL * 24 * 365 * 1000000;  // a year later
  CountingSink sink;
  EngineOptions opt;
  const Result r = run_replay(in.frames, default_model(), 0, opt, sink);
  EXPECT_EQ(r.clock_jumps, 1);
  EXPECT_LT(sink.frames, 4 + 2 + 2 * 110 + 50);
}

// Outputs go to disk as they are made: nothing is kept in the Result, and
// the files are byte for byte what the in-memory writers make.
TEST(InputsReplay, StreamedOutputsEqualTheInMemoryOnes) {
  std::string text;
  for (int i = 1; i <= 60; ++i) text += lines_at(stamp(1.0 + 0.01 * i + (i > 30 ? 0.5 : 0.0)), i);
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(write_temp("stream.log", text), can::IdConfig{}, OnError::skip, in, error)) << error;
  const Modeld model = default_model();
  const Result memory = run_replay(in.frames, model, 0, EngineOptions{});
  const std::string dir = ::testing::TempDir() + "streamed";
  std::string e;
  ASSERT_TRUE(ensure_directory(dir, e)) << e;
  ReplayFiles files;
  ASSERT_TRUE(files.open(dir, e)) << e;
  const Result streamed = run_replay(in.frames, model, 0, EngineOptions{}, files);
  ASSERT_TRUE(files.commit(e)) << e;
  EXPECT_TRUE(streamed.bus.empty());
  EXPECT_TRUE(streamed.pairs.empty());
  EXPECT_EQ(streamed.bus_frames, static_cast<long>(memory.bus.size()));
  EXPECT_EQ(slurp(dir + "/bus.log"), bus_candump(memory));
  EXPECT_EQ(slurp(dir + "/pairs.csv"), pairs_csv(memory));
  ASSERT_TRUE(write_estimates_lcm(memory, dir + "/memory_estimates.lcm", e)) << e;
  EXPECT_EQ(slurp(dir + "/estimates.lcm"), slurp(dir + "/memory_estimates.lcm"));
  const Comparison a = compare(memory), b = compare(streamed);
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.r_squared, b.r_squared);
}

TEST(InputsReplay, AnOutputThatCannotBeWrittenStopsTheReplay) {
  struct FullDisk : Sink {
    long frames{0};
    bool bus(const can::LogFrame&) override { return ++frames < 5; }
    bool pair(const Pair&) override { return true; }
  } sink;
  std::string text;
  for (int i = 1; i <= 50; ++i) text += lines_at(stamp(1.0 + 0.01 * i), i);
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(write_temp("full.log", text), can::IdConfig{}, OnError::skip, in, error)) << error;
  const Result r = run_replay(in.frames, default_model(), 0, EngineOptions{}, sink);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(sink.frames, 5);
}

#ifdef MALT_REPLAY_DATA
// "A corrupted run header ... reports k 26.19 with R² 0.9986 and exit 0":
// the reader counts the damaged header, so that the caller can refuse.
TEST(InputsReplay, ADamagedRunHeaderIsCountedNotReplacedByDefaults) {
  std::string bytes = slurp(std::string(MALT_REPLAY_DATA) + "/dem_synthetic.lcm");
  const std::size_t channel = bytes.find("MALT_DEM_HEADER");
  ASSERT_NE(channel, std::string::npos);
  bytes[channel + 15] ^= 0x5A;  // the first byte of its data: the type's fingerprint
  Input in;
  std::string error;
  ASSERT_TRUE(read_dem_lcm(write_temp("bad_header.lcm", bytes), can::IdConfig{}, "", OnError::skip, in, error))
      << error;
  EXPECT_FALSE(in.dem.present);
  EXPECT_EQ(in.damaged_headers, 1);
  EXPECT_FALSE(in.frames.empty());
}
#endif

}  // namespace

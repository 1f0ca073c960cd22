// Replay: bad input is reported with file and line and skipped or fatal as
// asked, never a crash; the engine is deterministic and its comparison
// recovers a known k.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "can/codec.hpp"
#include "lcmlog/event_log.hpp"
#include "node/node_config.hpp"
#include "replay/replay_engine.hpp"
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

// DEPTH at z mm with a counter, and its load-cell reading, as candump lines.
std::string depth_line(double seconds, double z_mm, int counter) {
  can::Frame f;
  can::encode_depth(can::DepthMsg{z_mm * 1e-3, 0.05, true, static_cast<std::uint8_t>(counter & 15)}, f);
  can::address_tx(can::IdConfig{}, can::Message::depth, f);
  return can::format_candump_line(
             can::LogFrame{static_cast<can::Micros>(seconds * 1e6 + 0.5), "can0", f}) + "\n";
}
std::string load_line(double seconds, double force, int counter) {
  can::Frame f;
  can::encode_measured_force(can::MeasuredForceMsg{force, static_cast<std::uint8_t>(counter & 15)}, f);
  can::address_tx(can::IdConfig{}, can::Message::measured_force, f);
  return can::format_candump_line(
             can::LogFrame{static_cast<can::Micros>(seconds * 1e6 + 0.5), "can0", f}) + "\n";
}

bool has_issue(const Input& in, const std::string& where, const std::string& what_part) {
  for (const auto& i : in.issues)
    if (i.where == where && i.what.find(what_part) != std::string::npos) return true;
  return false;
}

TEST(ReplayInput, MalformedLineIsReportedWithFileAndLineAndSkipped) {
  const std::string path = write_temp("malformed.log", depth_line(1.00, 1, 0) + "(1.01) can0 30#GG\n" +
                                                           "this is not candump\n" + depth_line(1.02, 2, 1));
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(path, can::IdConfig{}, OnError::skip, in, error));
  EXPECT_EQ(in.frames.size(), 2U);
  ASSERT_EQ(in.issues.size(), 2U);
  EXPECT_EQ(in.issues[0].where, path + ":2");
  EXPECT_EQ(in.issues[1].where, path + ":3");
  EXPECT_TRUE(in.complete);
}

TEST(ReplayInput, FatalPolicyStopsAtTheFirstBadLineKeepingWhatCameBefore) {
  const std::string path = write_temp("fatal.log", depth_line(1.00, 1, 0) + "garbage\n" + depth_line(1.02, 2, 1));
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(path, can::IdConfig{}, OnError::fatal, in, error));
  EXPECT_FALSE(in.complete);
  EXPECT_EQ(in.frames.size(), 1U);
  ASSERT_EQ(in.issues.size(), 1U);
  EXPECT_EQ(in.issues[0].where, path + ":2");
}

TEST(ReplayInput, TruncatedLastLineIsAnIssueNotACrash) {
  std::string text = depth_line(1.00, 1, 0) + depth_line(1.01, 2, 1);
  text += depth_line(1.02, 3, 2).substr(0, 25);  // cut mid-payload, no newline: a recording cut off
  const std::string path = write_temp("truncated.log", text);
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(path, can::IdConfig{}, OnError::skip, in, error));
  EXPECT_EQ(in.frames.size(), 2U);
  EXPECT_TRUE(has_issue(in, path + ":3", ""));
}

TEST(ReplayInput, TimestampGoingBackwardsIsSkippedNeverReordered) {
  const std::string path = write_temp("backwards.log", depth_line(1.00, 1, 0) + depth_line(0.50, 2, 1) +
                                                           depth_line(1.02, 3, 2));
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(path, can::IdConfig{}, OnError::skip, in, error));
  ASSERT_EQ(in.frames.size(), 2U);
  EXPECT_LT(in.frames[0].time, in.frames[1].time);
  EXPECT_TRUE(has_issue(in, path + ":2", "backwards"));
}

TEST(ReplayInput, UnknownIdsAreCountedAndTheFirstOfEachReported) {
  const std::string path =
      write_temp("unknown.log", "(1.000000) can0 0CF#0102\n" + depth_line(1.00, 1, 0) + "(1.010000) can0 0CF#0102\n" +
                                    "(1.020000) can0 18FEF100#0000000000000000\n" + "(1.030000) can0 123#R\n");
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(path, can::IdConfig{}, OnError::skip, in, error));
  EXPECT_EQ(in.frames.size(), 1U);
  EXPECT_EQ(in.unknown_id_frames, 4);
  EXPECT_TRUE(has_issue(in, path + ":1", "0xCF"));
  EXPECT_TRUE(has_issue(in, path + ":4", "0x18FEF100"));
  EXPECT_TRUE(has_issue(in, path + ":5", "0x123"));
  EXPECT_EQ(in.issues.size(), 3U);  // line 3 repeats an id already reported
}

TEST(ReplayInput, CommentsAndDropcountLinesAreToleratedAndCounted) {
  const std::string path = write_temp("comments.log", "# recorded on machine 7\n; another comment\n\n" +
                                                          depth_line(1.00, 1, 0) +
                                                          "DROPCOUNT: dropped 3 CAN frames on 'can0' socket (total drops 3)\n" +
                                                          depth_line(1.01, 2, 1));
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(path, can::IdConfig{}, OnError::skip, in, error));
  EXPECT_EQ(in.frames.size(), 2U);
  EXPECT_EQ(in.comment_lines, 3);
  EXPECT_EQ(in.dropcount_lines, 1);
  EXPECT_TRUE(in.issues.empty());
}

TEST(ReplayInput, MissingFileIsAnErrorNamingIt) {
  Input in;
  std::string error;
  EXPECT_FALSE(read_candump("/nonexistent/x.log", can::IdConfig{}, OnError::skip, in, error));
  EXPECT_NE(error.find("/nonexistent/x.log"), std::string::npos);
  EXPECT_FALSE(read_dem_lcm("/nonexistent/x.lcm", can::IdConfig{}, "", OnError::skip, in, error));
  EXPECT_NE(error.find("/nonexistent/x.lcm"), std::string::npos);
}

TEST(ReplayInput, BinaryGarbageGivesIssuesNotACrash) {
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk.push_back(static_cast<char>((i * 7919) & 0xFF));
  const std::string path = write_temp("junk.log", junk);
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(path, can::IdConfig{}, OnError::skip, in, error));
  EXPECT_TRUE(in.frames.empty());
  EXPECT_FALSE(in.issues.empty());
  Input lcm;
  EXPECT_TRUE(read_dem_lcm(path, can::IdConfig{}, "", OnError::skip, lcm, error) || !error.empty());
  EXPECT_TRUE(lcm.frames.empty());
}

TEST(ReplayInput, TruncatedLcmLogKeepsTheSamplesBeforeTheCut) {
  // A DEM log cut mid-event: the samples before the cut are replayed and the
  // cut is reported with its byte offset.
  const std::string path = ::testing::TempDir() + "cut.lcm";
  {
    lcmlog::EventLogWriter w;
    ASSERT_TRUE(w.open(path));
    std::uint8_t junk[40] = {};
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(w.write(1000 * i, "OTHER_CHANNEL", junk, sizeof junk));
    ASSERT_TRUE(w.commit());
  }
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 10);
  Input in;
  std::string error;
  ASSERT_TRUE(read_dem_lcm(path, can::IdConfig{}, "", OnError::skip, in, error)) << error;
  bool cut_reported = false;
  for (const auto& i : in.issues) cut_reported |= i.where.find(" byte ") != std::string::npos;
  EXPECT_TRUE(cut_reported);
}

// ---- engine -----------------------------------------------------------------

Result replay_text(const std::string& name, const std::string& text, Input* input_out = nullptr) {
  Input in;
  std::string error;
  EXPECT_TRUE(read_candump(write_temp(name, text), can::IdConfig{}, OnError::skip, in, error));
  const node::FileConfig cfg;
  Modeld model;
  EXPECT_TRUE(Modeld::configure(cfg.soil, cfg.intruder, cfg.options, model).ok());
  EngineOptions opt;
  opt.node = cfg.node;
  Result r = run_replay(in.frames, model, cfg.param_set_id, opt);
  if (input_out) *input_out = in;
  return r;
}

std::string penetration(double k, int n, int skip_counter_at = -1) {
  const node::FileConfig cfg;
  Modeld model;
  Modeld::configure(cfg.soil, cfg.intruder, cfg.options, model);
  std::string text;
  int counter = 0;
  for (int i = 1; i <= n; ++i) {
    if (i == skip_counter_at) counter += 2;
    const double z_mm = 0.5 * i;
    text += load_line(1.0 + 0.01 * i, model.force(z_mm * 1e-3).force / k, counter);
    text += depth_line(1.0 + 0.01 * i, z_mm, counter);
    ++counter;
  }
  return text;
}

TEST(ReplayEngine, ComparisonRecoversTheKnownK) {
  const Result r = replay_text("k.log", penetration(1.25, 80));
  const Comparison c = compare(r);
  ASSERT_TRUE(c.fitted);
  EXPECT_EQ(c.pairs, 80);
  EXPECT_NEAR(c.k, 1.25, 0.01);  // FORCE is sent at 0.5 N resolution
  EXPECT_GT(c.r_squared, 0.999);
  EXPECT_GT(c.mean_error, 0.0);  // predicted above recorded for k > 1
}

TEST(ReplayEngine, EveryValidDepthIsAnsweredAndACounterJumpIsRejected) {
  const Result r = replay_text("jump.log", penetration(1.0, 40, 20));
  EXPECT_EQ(r.depth_frames, 40);
  EXPECT_EQ(r.answered, 39);
  EXPECT_EQ(r.counters.sequence_errors, 1U);
}

TEST(ReplayEngine, SameInputGivesByteIdenticalOutputs) {
  const std::string text = penetration(1.1, 60, 30);
  const Result a = replay_text("det_a.log", text);
  const Result b = replay_text("det_b.log", text);
  EXPECT_EQ(bus_candump(a), bus_candump(b));
  EXPECT_EQ(pairs_csv(a), pairs_csv(b));
  std::string error;
  const std::string pa = ::testing::TempDir() + "det_a.lcm", pb = ::testing::TempDir() + "det_b.lcm";
  ASSERT_TRUE(write_estimates_lcm(a, pa, error)) << error;
  ASSERT_TRUE(write_estimates_lcm(b, pb, error)) << error;
  std::ifstream fa(pa, std::ios::binary), fb(pb, std::ios::binary);
  const std::string ba((std::istreambuf_iterator<char>(fa)), {}), bb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_FALSE(ba.empty());
  EXPECT_EQ(ba, bb);
}

TEST(ReplayEngine, PacingDoesNotChangeWhatIsProduced) {
  const std::string text = penetration(1.1, 10);
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(write_temp("pace.log", text), can::IdConfig{}, OnError::skip, in, error));
  const node::FileConfig cfg;
  Modeld model;
  Modeld::configure(cfg.soil, cfg.intruder, cfg.options, model);
  EngineOptions fast, paced;
  fast.node = paced.node = cfg.node;
  paced.speed = 20;  // 100 ms of recording in ~5 ms
  EXPECT_EQ(bus_candump(run_replay(in.frames, model, 0, fast)), bus_candump(run_replay(in.frames, model, 0, paced)));
}

TEST(ReplayEngine, SilenceAfterTheLastDepthRaisesStale) {
  const Result r = replay_text("stale.log", penetration(1.0, 5));
  EXPECT_GE(r.counters.timeouts, 1U);
  EXPECT_GE(r.stale_forces, 1);
}

TEST(ReplayEngine, RecordedAnswersOfALiveNodeGiveTheirLatency) {
  // DEPTH at t, the live node's FORCE 300 us later, in the recording.
  const node::FileConfig cfg;
  node::NodeCore live(cfg.node);
  Modeld model;
  Modeld::configure(cfg.soil, cfg.intruder, cfg.options, model);
  live.install_model(model, 0);
  std::string text;
  for (int i = 1; i <= 20; ++i) {
    const std::string d = depth_line(1.0 + 0.01 * i, 0.5 * i, i - 1);
    text += d;
    can::LogFrame f;
    std::string why;
    ASSERT_EQ(can::parse_candump_line(d.substr(0, d.size() - 1), f, why), can::LineKind::frame) << why;
    const node::Outputs out = live.on_frame(f.frame, f.time);
    for (int k = 0; k < out.count; ++k)
      text += can::format_candump_line(can::LogFrame{f.time + 300, "can0", out.frames[k]}) + "\n";
  }
  const Result r = replay_text("live.log", text);
  EXPECT_EQ(r.recorded_latency.answered, 20);
  EXPECT_DOUBLE_EQ(r.recorded_latency.p50_us, 300.0);
  EXPECT_DOUBLE_EQ(r.recorded_latency.max_us, 300.0);
}

TEST(ReplayReport, IdentifiedSoilOfTheReplayedNodeNextToTheConfigured) {
  // A load cell that reads the model's own force (DEPTH, then its
  // MEASURED_FORCE 0.2 ms later): the replayed node, its identifier on as
  // in malt-can-node, sends SOIL_ESTIMATE, and the report shows its last
  // one next to the configured soil.
  node::FileConfig cfg;
  cfg.node.identifier.enabled = true;
  Modeld model;
  ASSERT_TRUE(Modeld::configure(cfg.soil, cfg.intruder, cfg.options, model).ok());
  std::string text;
  const double z_end = 1.5 * model.geometry().tip_height();
  for (int i = 1; i <= 300; ++i) {
    const double z = z_end * i / 300;
    text += depth_line(1.0 + 0.01 * i, z * 1e3, i);
    text += load_line(1.0 + 0.01 * i + 0.0002, model.force(z).force, i);
  }
  Input in;
  std::string error;
  ASSERT_TRUE(read_candump(write_temp("identify.log", text), cfg.node.ids, OnError::skip, in, error));
  EXPECT_TRUE(in.issues.empty());
  EngineOptions opt;
  opt.node = cfg.node;
  opt.soil = cfg.soil;
  opt.intruder = cfg.intruder;
  opt.model_options = cfg.options;
  const Result r = run_replay(in.frames, model, cfg.param_set_id, opt);
  ASSERT_TRUE(r.identifier_on);
  EXPECT_GT(r.replayed_soil.frames, 10);
  ASSERT_TRUE(r.replayed_soil.last.valid);
  EXPECT_NEAR(r.replayed_soil.last.friction_angle, cfg.soil.friction_angle, 0.3 * limits::deg);
  EXPECT_EQ(r.recorded_soil.frames, 0);
  const std::string report = report_text("identify.log", in, r, compare(r));
  EXPECT_NE(report.find("identified soil"), std::string::npos) << report;
  EXPECT_NE(report.find("replayed node: phi = "), std::string::npos) << report;
  EXPECT_NE(report.find("configured: phi = "), std::string::npos) << report;
  EXPECT_NE(report_json("identify.log", in, r, compare(r)).find("\"identified_soil\""), std::string::npos);

  // The replay's output bus is a recording of a live node: replayed again,
  // its SOIL_ESTIMATE frames are the recorded ones, decoded the same.
  Input again;
  ASSERT_TRUE(read_candump(write_temp("identify_bus.log", bus_candump(r)), cfg.node.ids, OnError::skip, again, error));
  const Result r2 = run_replay(again.frames, model, cfg.param_set_id, opt);
  EXPECT_EQ(r2.recorded_soil.frames, r.replayed_soil.frames);
  EXPECT_EQ(r2.recorded_soil.last.friction_angle, r.replayed_soil.last.friction_angle);
  EXPECT_NE(report_text("bus", again, r2, compare(r2)).find("recorded (the live node's): phi = "), std::string::npos);
}

TEST(ReplayReport, NoIdentifiedSoilLineWithTheIdentifierOffAndNoneRecorded) {
  const Result r = replay_text("plain.log", penetration(1.0, 40));
  EXPECT_FALSE(r.identifier_on);
  EXPECT_EQ(identified_soil_text(r), "");
}

TEST(ReplayEngine, EmptyInputGivesAnEmptyResult) {
  const Result r = replay_text("empty.log", "");
  EXPECT_TRUE(r.bus.empty());
  EXPECT_FALSE(compare(r).fitted);
}

}  // namespace

// `malt identify`'s inputs (estimator/identify/penetration_input): a candump
// log of DEPTH and MEASURED_FORCE frames and a DEM LCM log give back the
// soil they were made from; a malformed line or a cut log is named, and the
// good part is kept.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "can/candump.hpp"
#include "can/codec.hpp"
#include "identifier_synth.hpp"
#include "identify/bed_reference.hpp"
#include "identify/penetration_input.hpp"
#include "lcmlog/event_log.hpp"
#include "malt/malt.hpp"
#include "run_header_model.hpp"
#include "validate/synthetic.hpp"

namespace {

using malt::identify::InputFormat;
using malt::identify::PenetrationInput;
using namespace malt_test;

/// A candump -l log of a synthetic run: DEPTH, then 200 us later the load
/// cell's MEASURED_FORCE, at 100 Hz, as a machine's bus carries them.
std::string candump_of(const std::vector<Sample>& samples) {
  std::string out = "# synthetic penetration (tests/firmware/identifier_synth.hpp)\n";
  malt::can::IdConfig ids;
  malt::can::Micros t = 1700000000000000;
  std::uint8_t counter = 0;
  for (const Sample& s : samples) {
    malt::can::LogFrame depth{t, "can0", {}};
    malt::can::encode_depth(malt::can::DepthMsg{s.z, 0.05, true, counter}, depth.frame);
    malt::can::address_tx(ids, malt::can::Message::depth, depth.frame);
    malt::can::LogFrame force{t + 200, "can0", {}};
    malt::can::encode_measured_force(malt::can::MeasuredForceMsg{s.force, counter}, force.frame);
    malt::can::address_tx(ids, malt::can::Message::measured_force, force.frame);
    out += malt::can::format_candump_line(depth) + "\n" + malt::can::format_candump_line(force) + "\n";
    counter = static_cast<std::uint8_t>((counter + 1) & 15);
    t += 10000;
  }
  return out;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

malt::SoilEstimate<double> identify(const malt::identify::PenetrationRun& run, const malt::Soil& soil,
                                    const malt::Intruder& tool, const malt::Options& options,
                                    malt::IdentifierConfig cfg = {}) {
  malt::Identifierd id;
  EXPECT_TRUE(malt::Identifierd::configure(soil, tool, options, cfg, id).ok());
  for (const auto& s : run.samples) id.update(s.depth, s.force);
  return id.estimate();
}

TEST(IdentifyInput, CandumpLogRecoversTheSynthSoil) {
  for (const bool cohesive : {false, true}) {
    SynthRun r;
    r.type = kTypes[2];  // C: general failure
    r.cohesive = cohesive;
    r.noise = 0.01;
    r.offset = 0.002;
    r.quantum = kMeasuredForceQuantum;
    const Truth truth = truth_of(r);
    const std::string path = write("synth_candump.log", candump_of(synthesize(r)));
    PenetrationInput in;
    std::string error;
    ASSERT_TRUE(malt::identify::read_penetration_input(path, {}, in, error)) << error;
    EXPECT_EQ(in.format, InputFormat::candump);
    EXPECT_TRUE(in.issues.empty());
    ASSERT_EQ(in.runs.size(), 1U);
    ASSERT_EQ(in.runs[0].samples.size(), static_cast<std::size_t>(r.samples));
    const auto e = identify(in.runs[0], known_soil_of(r.type), intruder_of(r.shape), options_of(r.type));
    ASSERT_TRUE(e.valid);
    // test_identifier's tolerance from the noise: 4 sigma + a floor.
    EXPECT_LE(std::fabs(e.friction_angle - truth.phi), 4 * e.friction_angle_sigma + 0.1 * kDeg) << cohesive;
    EXPECT_LE(std::fabs(e.bulk_cohesion - truth.cohesion),
              4 * e.bulk_cohesion_sigma + 0.02 * truth.cohesion + 5.0) << cohesive;
    EXPECT_EQ(e.mode, truth.mode);
  }
}

TEST(IdentifyInput, MalformedCandumpLineIsNamedAndTheRestKept) {
  SynthRun r;
  r.samples = 100;
  std::vector<std::string> lines;  // lines[0] is line 1: the comment
  {
    const std::string log = candump_of(synthesize(r));
    for (std::size_t at = 0; at < log.size();) {
      const std::size_t end = log.find('\n', at);
      lines.push_back(log.substr(at, end - at));
      at = end + 1;
    }
  }
  lines[6] = "(1700000000.0 can0 304#zz";  // line 7, the third MEASURED_FORCE: malformed
  std::string& depth = lines[7];           // line 8, a DEPTH frame: its CRC's last digit changed
  depth.back() = depth.back() == '0' ? '1' : '0';
  std::string log;
  for (const std::string& l : lines) log += l + "\n";
  log += "(1700000009.000000) can0 30";  // cut mid-line, line 202
  const std::string path = write("bad_candump.log", log);
  PenetrationInput in;
  std::string error;
  ASSERT_TRUE(malt::identify::read_penetration_input(path, {}, in, error)) << error;
  ASSERT_EQ(in.issues.size(), 3U);
  EXPECT_EQ(in.issues[0].where, path + ":7");
  EXPECT_EQ(in.issues[1].where, path + ":8");
  EXPECT_NE(in.issues[1].what.find("DEPTH does not decode (bad CRC)"), std::string::npos) << in.issues[1].what;
  EXPECT_EQ(in.issues[2].where, path + ":" + std::to_string(2 * r.samples + 2));
  EXPECT_NE(in.issues[2].what.find("truncated"), std::string::npos) << in.issues[2].what;
  ASSERT_EQ(in.runs.size(), 1U);
  // The malformed MEASURED_FORCE is lost; the one after the bad DEPTH pairs
  // with the DEPTH before it (fresh, as the node pairs it): 99 samples.
  EXPECT_EQ(in.runs[0].samples.size(), static_cast<std::size_t>(r.samples - 1));
  EXPECT_EQ(in.where(in.runs[0], in.runs[0].samples[0]), path + ":3");
}

std::string write_lcm(const std::string& name, const std::vector<malt::validate::LcmMessage>& messages) {
  const std::string path = ::testing::TempDir() + name;
  malt::lcmlog::EventLogWriter w;
  EXPECT_TRUE(w.open(path));
  for (const auto& m : messages) EXPECT_TRUE(w.write(m.utime, m.channel, m.bytes.data(), m.bytes.size()));
  EXPECT_TRUE(w.commit());
  return path;
}

TEST(IdentifyInput, DemLcmLogOneIdentificationPerRunFromItsHeader) {
  // The validator's synthetic runs (the model at the bed's soil, k = 1, 1 %
  // noise), dry, cone 30 deg, all four types: each header's phi comes back.
  std::vector<malt::paper::Condition> conditions;
  for (char type : {'A', 'B', 'C', 'D'}) conditions.push_back(malt::paper::Condition{type, false, malt::Shape::cone, 30, 0.3});
  malt::validate::SyntheticOptions opt;
  opt.k_true = 1.0;
  opt.noise = 0.01;
  opt.samples_per_run = 200;
  const std::string path = write_lcm("synth_runs.lcm", malt::validate::synthetic_stream(conditions, opt));
  PenetrationInput in;
  std::string error;
  ASSERT_TRUE(malt::identify::read_penetration_input(path, {}, in, error)) << error;
  EXPECT_EQ(in.format, InputFormat::dem_lcm);
  ASSERT_EQ(in.runs.size(), conditions.size());
  for (const auto& run : in.runs) {
    ASSERT_TRUE(run.has_header);
    ASSERT_EQ(run.samples.size(), 200U);
    malt::Soil soil;
    malt::Intruder tool;
    malt::model_inputs(run.header, soil, tool);
    const auto e = identify(run, soil, tool, malt::Options::modified(malt::failure_mode_of(run.header)));
    ASSERT_TRUE(e.valid) << run.name;
    EXPECT_LE(std::fabs(e.friction_angle - run.header.friction_angle), 4 * e.friction_angle_sigma + 0.1 * kDeg)
        << run.name << ": " << e.friction_angle / kDeg;
    const malt::identify::BedReference bed = malt::identify::bed_reference(run.header);
    EXPECT_EQ(bed.phi_source, "Table 1, type " + run.header.bed_type);
    EXPECT_EQ(bed.bulk_cohesion, 0.0);
  }
}

TEST(IdentifyInput, TruncatedDemLogKeepsTheRunsBeforeTheCut) {
  std::vector<malt::paper::Condition> conditions{{'C', false, malt::Shape::cone, 30, 0.3},
                                                 {'D', false, malt::Shape::cone, 30, 0.3}};
  malt::validate::SyntheticOptions opt;
  opt.samples_per_run = 50;
  const std::string path = write_lcm("cut_runs.lcm", malt::validate::synthetic_stream(conditions, opt));
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() * 3 / 4);
  PenetrationInput in;
  std::string error;
  ASSERT_TRUE(malt::identify::read_penetration_input(path, {}, in, error)) << error;
  ASSERT_EQ(in.runs.size(), 2U);
  EXPECT_EQ(in.runs[0].samples.size(), 50U);
  EXPECT_GT(in.runs[1].samples.size(), 0U);
  EXPECT_LT(in.runs[1].samples.size(), 50U);
  bool cut = false;
  for (const auto& i : in.issues) cut |= i.what.find("byte") != std::string::npos;
  EXPECT_TRUE(cut);
}

TEST(IdentifyInput, FormatByExtensionAndContent) {
  InputFormat f{};
  std::string error;
  ASSERT_TRUE(malt::identify::detect_format(write("a.csv", "depth_m,force_N\n0.001,2\n"), f, error));
  EXPECT_EQ(f, InputFormat::csv);
  ASSERT_TRUE(malt::identify::detect_format(write("a.txt", "# c\n\n(1.000000) can0 300#00\n"), f, error));
  EXPECT_EQ(f, InputFormat::candump);
  EXPECT_FALSE(malt::identify::detect_format(::testing::TempDir() + "no_such_file", f, error));
}

}  // namespace

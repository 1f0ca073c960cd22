// The validation pipeline on synthetic runs with a known k, and every kind
// of bad input diagnosed and counted.
#include <gtest/gtest.h>

#include <cmath>

#include "channels.hpp"
#include "malt_rt/penetration_sample_t.hpp"
#include "validate/report.hpp"
#include "validate/synthetic.hpp"
#include "validate/validator.hpp"

using namespace malt::validate;

namespace {
struct Outcome {
  RunCollector collector;
  std::vector<RunResult> results;
};

void run_pipeline(const std::vector<LcmMessage>& stream, Outcome& o) {
  int i = 0;
  for (const auto& m : stream) o.collector.on_message(m.channel, m.bytes.data(), m.bytes.size(), "event " + std::to_string(i++));
  o.collector.finish();
  for (const Run* run : o.collector.runs()) {
    const auto r = validate_run(*run, o.collector.diagnostics());
    o.results.insert(o.results.end(), r.begin(), r.end());
  }
}
}  // namespace

TEST(Validator, RecoversTheKnownKOfSyntheticRuns) {
  SyntheticOptions opt;
  opt.k_true = 1.3;
  opt.noise = 0.01;
  Outcome o;
  run_pipeline(synthetic_stream(small_condition_set(), opt), o);
  EXPECT_EQ(o.collector.diagnostics().total(), 0);
  ASSERT_EQ(o.results.size(), 32u);
  for (const RunResult& r : o.results) {
    ASSERT_TRUE(r.ok) << r.run_id << ": " << r.message;
    EXPECT_GT(r.fit.r_squared, 0.99);
    EXPECT_EQ(r.fit.samples, 50u);
    if (r.variant == Variant::modified) {
      EXPECT_NEAR(r.fit.k, 1.3, 0.02) << r.run_id;
    }
  }
  const Summary s = summarize(o.results, Variant::modified);
  EXPECT_EQ(s.runs, 16u);
  EXPECT_NEAR(s.mean_abs_k_minus_1, 0.3, 0.01);
  EXPECT_LT(s.std_abs_k_minus_1, 0.01);
}

TEST(Validator, NoiselessRunsGiveKExactly) {
  SyntheticOptions opt;
  opt.k_true = 0.75;
  opt.noise = 0.0;
  Outcome o;
  run_pipeline(synthetic_stream(small_condition_set(), opt), o);
  for (const RunResult& r : o.results)
    if (r.variant == Variant::modified) {
      EXPECT_NEAR(r.fit.k, 0.75, 1e-12);
      EXPECT_NEAR(r.fit.r_squared, 1.0, 1e-12);
    }
}

TEST(Validator, UnmodifiedModelDiffersFromModifiedAsThePaperSays) {
  // Dry type A: punching + Eq. 15 lowers the prediction, so the unmodified
  // model over-predicts more (paper: k 1.91 unmodified for a dry type A cone).
  SyntheticOptions opt;
  opt.k_true = 1.0;
  opt.noise = 0.0;
  Outcome o;
  run_pipeline(synthetic_stream({malt::paper::Condition{'A', false, malt::Shape::cone, 30, 0.3}}, opt), o);
  ASSERT_EQ(o.results.size(), 2u);
  EXPECT_GT(o.results[0].fit.k, 1.3);  // unmodified first
  EXPECT_NEAR(o.results[1].fit.k, 1.0, 1e-12);
}

TEST(Validator, EveryBadInputIsDiagnosedAndCounted) {
  SyntheticOptions opt;
  opt.faults = true;
  Outcome o;
  run_pipeline(synthetic_stream(small_condition_set(), opt), o);
  const Diagnostics& d = o.collector.diagnostics();
  EXPECT_EQ(d.count("duplicate_sample"), 1);
  EXPECT_EQ(d.count("out_of_order_sample"), 1);
  EXPECT_EQ(d.count("sample_without_header"), 1);
  EXPECT_EQ(d.count("corrupt_or_foreign_message"), 1);
  EXPECT_EQ(d.count("unknown_channel"), 1);
  EXPECT_EQ(d.count("run_without_end"), 1);
  EXPECT_EQ(d.count("header_rejected"), 1);
  // The rejected header is reported by field, the endless run is not summarised,
  // and the duplicate did not enter the fit (50 samples, not 51).
  bool saw_rejected = false, saw_incomplete = false;
  for (const RunResult& r : o.results) {
    if (r.run_id == "rejected-header") {
      saw_rejected = true;
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.message.find("intruder.tip_half_angle"), std::string::npos);
    }
    if (r.run_id.rfind("synth-1-", 0) == 0) {
      saw_incomplete = true;
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.message.find("incomplete"), std::string::npos);
    }
    if (r.run_id.rfind("synth-0-", 0) == 0) {
      EXPECT_EQ(r.fit.samples, 50u);
    }
  }
  EXPECT_TRUE(saw_rejected && saw_incomplete);
  EXPECT_EQ(summarize(o.results, Variant::modified).runs, 15u);
  // The Markdown report lists the problems.
  const std::string md = results_markdown(o.results, d);
  EXPECT_NE(md.find("duplicate_sample | 1"), std::string::npos);
}

TEST(Validator, ForeignFingerprintOnASampleChannelIsRejected) {
  // A validation_result-shaped payload on the sample channel: wrong fingerprint.
  RunCollector c;
  malt_rt::penetration_sample_t s{};
  s.run_id = "x";
  std::vector<uint8_t> bytes(static_cast<size_t>(s.getEncodedSize()));
  s.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  bytes[0] ^= 0x5A;  // corrupt the fingerprint
  c.on_message(malt::channels::dem_sample, bytes.data(), bytes.size(), "here");
  EXPECT_EQ(c.diagnostics().count("corrupt_or_foreign_message"), 1);
  bytes[0] ^= 0x5A;
  c.on_message(malt::channels::dem_sample, bytes.data(), bytes.size() - 3, "here");  // truncated
  EXPECT_EQ(c.diagnostics().count("corrupt_or_foreign_message"), 2);
}

TEST(Validator, NonFiniteSamplesAreDropped) {
  SyntheticOptions opt;
  opt.noise = 0;
  auto stream = synthetic_stream({malt::paper::Condition{}}, opt);
  malt_rt::penetration_sample_t s{};
  s.run_id = "synth-0-C-dry-cone-30deg-mu0.3";
  s.index = 999;
  s.depth = 0.01;
  s.force_z = NAN;
  LcmMessage m;
  m.channel = malt::channels::dem_sample;
  m.bytes.resize(static_cast<size_t>(s.getEncodedSize()));
  s.encode(m.bytes.data(), 0, static_cast<int>(m.bytes.size()));
  stream.insert(stream.begin() + 3, m);
  Outcome o;
  run_pipeline(stream, o);
  EXPECT_EQ(o.collector.diagnostics().count("non_finite_sample"), 1);
  EXPECT_TRUE(o.results.back().ok);
  EXPECT_NEAR(o.results.back().fit.k, 1.3, 1e-12);
}

TEST(Validator, SubstitutesAreReadFromTheEngineText) {
  EXPECT_EQ(engine_substitutes("liggghts (LIGGGHTS-PUBLIC 3.8.0, 2 MPI ranks; substitutes: effects.rolling=epsd2, "
                               "effects.twisting=none)"),
            "effects.rolling=epsd2, effects.twisting=none");
  EXPECT_EQ(engine_substitutes("liggghts (LIGGGHTS-PUBLIC 3.8.0, 1 MPI rank)"), "");
  EXPECT_EQ(engine_substitutes("malt-sim"), "");
}

TEST(Validator, EveryNumberFromASubstitutedRunIsMarkedAsSuch) {
  // Two fitted runs of one condition's two types, one of them from LIGGGHTS's substitutes.
  std::vector<RunResult> results;
  for (const char* type : {"A", "B"}) {
    RunResult r;
    r.run_id = std::string("run-") + type;
    r.bed_type = type;
    r.tip_half_angle_deg = 30;
    r.interface_friction = 0.3;
    r.variant = Variant::modified;
    r.fit.ok = r.ok = true;
    r.fit.k = 1.1;
    r.fit.r_squared = 0.9;
    r.fit.samples = 10;
    if (std::string(type) == "B") r.substitutes = "effects.rolling=epsd2";
    results.push_back(r);
  }
  const std::string md = results_markdown(results, Diagnostics{});
  EXPECT_NE(md.find("1.100 (0.90) † |"), std::string::npos) << md;
  EXPECT_NE(md.find("run-B: effects.rolling=epsd2"), std::string::npos) << md;
  EXPECT_EQ(md.find("run-A: "), std::string::npos) << md;
  const std::string csv = results_csv(results);
  EXPECT_NE(csv.find(",substitutes\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"effects.rolling=epsd2\"\n"), std::string::npos) << csv;
}

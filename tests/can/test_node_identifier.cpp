// The soil identifier on the CAN node: DEPTH + MEASURED_FORCE in, one
// identifier update() per MEASURED_FORCE, SOIL_ESTIMATE out of tick() at the
// configured period; bad frames rejected with the identifier's state kept;
// the frame's counter and CRC; the configuration's keys.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "identifier_synth.hpp"
#include "node/node_config.hpp"
#include "node_test_helpers.hpp"

using namespace malt;
using namespace malt::node;
using malt_test::SynthRun;
using node_test::depth_frame;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr std::uint32_t kSoilEstimateId = 0x305;

can::Frame measured_frame(double force, std::uint8_t counter) {
  can::Frame f;
  can::encode_measured_force(can::MeasuredForceMsg{force, counter}, f);
  can::address_tx(can::IdConfig{}, can::Message::measured_force, f);
  return f;
}

/// The depth and force exactly as the node decodes them (1e-5 m, 0.1 N).
double on_bus_depth(double z) {
  can::DepthMsg m;
  EXPECT_EQ(can::decode_depth(depth_frame(z, 0), m), can::DecodeError::none);
  return m.depth;
}
double on_bus_force(double f) {
  can::MeasuredForceMsg m;
  EXPECT_EQ(can::decode_measured_force(measured_frame(f, 0), m), can::DecodeError::none);
  return m.force;
}

struct NodeIdentifierFixture : ::testing::Test {
  SynthRun run;
  NodeConfig config;
  Soil soil;
  Intruder tool;
  Options options;
  Modeld model;

  void SetUp() override {
    run.type = malt_test::kTypes[1];
    run.cohesive = true;
    run.noise = 0.01;
    run.quantum = malt_test::kMeasuredForceQuantum;
    run.offset = 0.002;
    config.identifier.enabled = true;
    config.identifier.estimate_period = 50000;  // 50 ms; one sample per ms below
    soil = malt_test::known_soil_of(run.type);
    tool = malt_test::intruder_of(run.shape);
    options = malt_test::options_of(run.type);
    ASSERT_TRUE(Modeld::configure(soil, tool, options, model).ok());
  }
  NodeCore make() {
    NodeCore core(config);
    core.install_model(model, 3);
    EXPECT_TRUE(core.configure_identifier(soil, tool, options).ok());
    return core;
  }
  Identifierd direct() {
    Identifierd id;
    EXPECT_TRUE(Identifierd::configure(soil, tool, options, config.identifier.config, id).ok());
    return id;
  }
  static std::vector<can::SoilEstimateMsg> estimates_in(const Outputs& out) {
    std::vector<can::SoilEstimateMsg> v;
    for (int i = 0; i < out.count; ++i)
      if (out.frames[i].id == kSoilEstimateId) {
        can::SoilEstimateMsg m;
        EXPECT_EQ(can::decode_soil_estimate(out.frames[i], m), can::DecodeError::none);
        v.push_back(m);
      }
    return v;
  }
};

}  // namespace

TEST_F(NodeIdentifierFixture, AStreamOfAKnownSoilSettlesNearTheTruth) {
  NodeCore core = make();
  Identifierd reference = direct();  // fed what the frames carry, one update per frame
  const malt_test::Truth truth = malt_test::truth_of(run);
  std::vector<can::SoilEstimateMsg> sent;
  Micros now = 0;
  int i = 0;
  for (const malt_test::Sample& s : malt_test::synthesize(run)) {
    const auto c = static_cast<std::uint8_t>(i++ & 15);
    ASSERT_EQ(core.on_frame(depth_frame(s.z, c), now).count, 1);  // FORCE as always
    EXPECT_EQ(core.on_frame(measured_frame(s.force, c), now + 100).count, 0);  // the estimate waits for tick()
    reference.update(on_bus_depth(s.z), on_bus_force(s.force));
    // estimate() also refreshes the outlier gate's prediction: the
    // reference estimates when the node does.
    for (const auto& m : estimates_in(core.tick(now + 500))) {
      sent.push_back(m);
      reference.estimate();
    }
    now += 1000;
  }
  for (const auto& m : estimates_in(core.tick(now + 50000))) sent.push_back(m);
  const int samples = run.samples;
  EXPECT_EQ(core.counters().measured_ok, static_cast<std::uint32_t>(samples));
  // One frame per 50 ms with new samples (600 ms of data), and none without.
  EXPECT_GE(sent.size(), 11u);
  EXPECT_LE(sent.size(), 13u);
  EXPECT_EQ(core.counters().soil_estimates_out, sent.size());
  EXPECT_TRUE(estimates_in(core.tick(now + 200000)).empty());
  for (std::size_t k = 0; k < sent.size(); ++k) EXPECT_EQ(sent[k].counter, k & 15U) << k;  // rolling, from 0

  const can::SoilEstimateMsg& last = sent.back();
  const SoilEstimate<double> e = reference.estimate();
  ASSERT_TRUE(last.valid);
  ASSERT_TRUE(e.valid);
  // The node's estimate is the identifier's on the same samples, to the
  // frame's resolution (0.03°, 5 Pa; σ 0.1°, 20 Pa).
  EXPECT_NEAR(last.friction_angle, e.friction_angle, 0.015 * kDegree + 1e-12);
  EXPECT_NEAR(last.bulk_cohesion, e.bulk_cohesion, 2.5 + 1e-9);
  EXPECT_NEAR(last.friction_angle_sigma, e.friction_angle_sigma, 0.05 * kDegree + 1e-12);
  EXPECT_NEAR(last.bulk_cohesion_sigma, e.bulk_cohesion_sigma, 10.0 + 1e-9);
  EXPECT_EQ(last.flags, e.flags & 0x7F);
  EXPECT_EQ(core.last_soil_estimate().friction_angle, e.friction_angle);
  // And near the truth: the firmware tests' tolerance (4σ + 0.1°, 4σ + 2 %
  // + 5 Pa) plus the frame's half step.
  EXPECT_NEAR(last.friction_angle, truth.phi, 4 * last.friction_angle_sigma + 0.115 * kDegree);
  EXPECT_NEAR(last.bulk_cohesion, truth.cohesion, 4 * last.bulk_cohesion_sigma + 0.02 * truth.cohesion + 7.5);
  EXPECT_EQ(last.failure_mode, static_cast<std::uint8_t>(truth.mode));
  EXPECT_EQ(last.flags & (id_flag_depth_range | id_flag_not_separable | id_flag_outside_model), 0);
  // The first estimate came before enough depth range: flagged, and further off.
  EXPECT_NE(sent.front().flags & id_flag_depth_range, 0);
}

TEST_F(NodeIdentifierFixture, BadMeasuredForceFramesAreRejectedAndTheStateKept) {
  NodeCore core = make();
  Identifierd reference = direct();
  const auto samples = malt_test::synthesize(run);
  Micros now = 0;
  int i = 0;
  auto good = [&](const malt_test::Sample& s) {
    const auto c = static_cast<std::uint8_t>(i++ & 15);
    core.on_frame(depth_frame(s.z, c), now);
    core.on_frame(measured_frame(s.force, c), now + 100);
    reference.update(on_bus_depth(s.z), on_bus_force(s.force));
    now += 1000;
  };
  for (int k = 0; k < 300; ++k) good(samples[static_cast<std::size_t>(k)]);
  ASSERT_EQ(estimates_in(core.tick(now)).size(), 1u);
  reference.estimate();  // as the node did (it refreshes the outlier gate)
  const Counters before = core.counters();

  const auto c = static_cast<std::uint8_t>(i & 15);  // the next counter
  core.on_frame(depth_frame(samples[300].z, c), now);
  can::Frame bad = measured_frame(3 * samples[300].force, c);
  bad.data[1] ^= 0x10;  // bad CRC
  core.on_frame(bad, now + 100);
  bad = measured_frame(3 * samples[300].force, c);
  bad.dlc = 5;  // wrong DLC
  core.on_frame(bad, now + 200);
  bad = measured_frame(0, c);  // raw 0xFFFFFF: not available (the frame's NaN)
  can::set_raw(bad.data, *can::find_signal(can::Message::measured_force, "MeasuredForce"), 0xFFFFFF);
  bad.data[7] = can::crc8_j1850(bad.data, 7);
  core.on_frame(bad, now + 300);
  const auto last_good = static_cast<std::uint8_t>((i - 1) & 15);
  core.on_frame(measured_frame(3 * samples[300].force, last_good), now + 400);  // a repeated counter
  EXPECT_EQ(core.counters().crc_errors, before.crc_errors + 1);
  EXPECT_EQ(core.counters().dlc_errors, before.dlc_errors + 1);
  EXPECT_EQ(core.counters().range_errors, before.range_errors + 1);
  EXPECT_EQ(core.counters().sequence_errors, before.sequence_errors + 1);
  EXPECT_EQ(core.counters().measured_ok, before.measured_ok);
  // Nothing new reached the identifier: no estimate at the next period.
  EXPECT_TRUE(estimates_in(core.tick(now + 100000)).empty());
  // The sequence goes on with the good frame; the state is the reference's,
  // which never saw the bad ones.
  core.on_frame(measured_frame(samples[300].force, c), now + 500);
  reference.update(on_bus_depth(samples[300].z), on_bus_force(samples[300].force));
  ++i;
  now += 1000;
  for (int k = 301; k < 400; ++k) good(samples[static_cast<std::size_t>(k)]);
  const auto sent = estimates_in(core.tick(now + 200000));
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(core.last_soil_estimate().friction_angle, reference.estimate().friction_angle);
  EXPECT_EQ(core.last_soil_estimate().accepted, reference.estimate().accepted);
  EXPECT_EQ(core.last_soil_estimate().rejected, 0u);
}

TEST_F(NodeIdentifierFixture, AForceWithoutAFreshDepthIsNotPlaced) {
  NodeCore core = make();
  core.on_frame(measured_frame(100, 0), 0);  // no DEPTH yet
  EXPECT_EQ(core.counters().measured_unpaired, 1u);
  core.on_frame(depth_frame(0.01, 0), 1000);
  core.on_frame(measured_frame(100, 1), 1000 + config.depth_timeout + 1);  // DEPTH stale by now
  EXPECT_EQ(core.counters().measured_unpaired, 2u);
  EXPECT_EQ(core.counters().measured_ok, 0u);
  EXPECT_TRUE(estimates_in(core.tick(2000 + config.depth_timeout)).empty());
}

TEST_F(NodeIdentifierFixture, DisabledTheNodeIgnoresMeasuredForce) {
  config.identifier.enabled = false;
  NodeCore core = make();
  EXPECT_FALSE(core.identifier_active());
  core.on_frame(depth_frame(0.01, 0), 0);
  core.on_frame(measured_frame(100, 0), 100);
  EXPECT_EQ(core.counters().ignored, 1u);
  EXPECT_EQ(core.counters().measured_ok, 0u);
  EXPECT_TRUE(estimates_in(core.tick(1000)).empty());
}

TEST_F(NodeIdentifierFixture, AnAcceptedParamSetStartsTheIdentifierAfresh) {
  NodeCore core = make();
  const auto samples = malt_test::synthesize(run);
  for (int k = 0; k < 100; ++k) {
    const auto c = static_cast<std::uint8_t>(k & 15);
    core.on_frame(depth_frame(samples[static_cast<std::size_t>(k)].z, c), 1000 * k);
    core.on_frame(measured_frame(samples[static_cast<std::size_t>(k)].force, c), 1000 * k + 100);
  }
  ASSERT_EQ(estimates_in(core.tick(100000)).size(), 1u);
  EXPECT_GT(core.last_soil_estimate().accepted, 0u);
  float v[18];
  node_test::param_values(soil, tool, options, v);
  can::Frame params[19];
  const int n = node_test::param_frames(9, v, params);
  for (int k = 0; k < n; ++k) core.on_frame(params[k], 100500);
  ParamRequest req;
  ASSERT_TRUE(core.take_param_request(req));
  Modeld fresh;
  const ConfigResult r = Modeld::configure(req.soil, req.intruder, req.options, fresh);
  core.complete_param_request(req, r, fresh);
  EXPECT_TRUE(core.identifier_active());
  EXPECT_FALSE(core.last_soil_estimate().valid);
  core.on_frame(depth_frame(samples[100].z, 4), 101000);
  core.on_frame(measured_frame(samples[100].force, 0), 101100);  // any counter starts the new sequence
  ASSERT_EQ(estimates_in(core.tick(300000)).size(), 1u);
  EXPECT_EQ(core.last_soil_estimate().accepted, 1u);
}

TEST(SoilEstimateCodec, RoundTripSaturationNoEstimateAndCrc) {
  can::SoilEstimateMsg m;
  m.valid = true;
  m.friction_angle = 31.4 * kDegree;
  m.friction_angle_sigma = 0.24 * kDegree;
  m.bulk_cohesion = 1234;
  m.bulk_cohesion_sigma = 55;
  m.failure_mode = 1;
  m.flags = id_flag_offset_not_separable | id_flag_motion_ignored;
  m.counter = 13;
  can::Frame f;
  EXPECT_TRUE(can::encode_soil_estimate(m, f));
  can::SoilEstimateMsg d;
  ASSERT_EQ(can::decode_soil_estimate(f, d), can::DecodeError::none);
  EXPECT_TRUE(d.valid);
  EXPECT_NEAR(d.friction_angle, m.friction_angle, 0.015 * kDegree);
  EXPECT_NEAR(d.friction_angle_sigma, m.friction_angle_sigma, 0.05 * kDegree);
  EXPECT_NEAR(d.bulk_cohesion, 1235, 1e-9);
  EXPECT_NEAR(d.bulk_cohesion_sigma, 60, 1e-9);
  EXPECT_EQ(d.failure_mode, 1);
  EXPECT_EQ(d.flags, m.flags);
  EXPECT_EQ(d.counter, 13);
  // Every payload bit is under the CRC.
  for (int bit = 0; bit < 56; ++bit) {
    can::Frame g = f;
    g.data[bit / 8] = static_cast<std::uint8_t>(g.data[bit / 8] ^ (1U << (bit % 8)));
    EXPECT_EQ(can::decode_soil_estimate(g, d), can::DecodeError::crc) << bit;
  }
  // Beyond the ranges: the top codes, and the encoder says so.
  m.bulk_cohesion = 1e6;
  m.bulk_cohesion_sigma = 1e5;
  m.friction_angle_sigma = 30 * kDegree;
  EXPECT_FALSE(can::encode_soil_estimate(m, f));
  ASSERT_EQ(can::decode_soil_estimate(f, d), can::DecodeError::none);
  EXPECT_DOUBLE_EQ(d.bulk_cohesion, 327675);
  EXPECT_DOUBLE_EQ(d.bulk_cohesion_sigma, 20460);
  EXPECT_NEAR(d.friction_angle_sigma, 12.7 * kDegree, 1e-12);
  // No estimate yet.
  m = can::SoilEstimateMsg{};
  m.flags = id_flag_depth_range;
  EXPECT_TRUE(can::encode_soil_estimate(m, f));
  ASSERT_EQ(can::decode_soil_estimate(f, d), can::DecodeError::none);
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.flags, id_flag_depth_range);
}

TEST(NodeConfigIdentifier, KeysAreReadAndErrorsNameTheLine) {
  FileConfig c;
  std::string error;
  ASSERT_TRUE(parse_node_config("[can]\nsoil_estimate_id = 0x310\n[identifier]\nenabled = true\n"
                                "forgetting_factor = 0.995\noffset_half_range_m = 0.003\nestimate_period_ms = 20\n",
                                "node.toml", c, error))
      << error;
  EXPECT_TRUE(c.node.identifier.enabled);
  EXPECT_EQ(c.node.ids.soil_estimate_id, 0x310u);
  EXPECT_DOUBLE_EQ(c.node.identifier.config.forgetting_factor, 0.995);
  EXPECT_DOUBLE_EQ(c.node.identifier.config.offset_half_range, 0.003);
  EXPECT_EQ(c.node.identifier.estimate_period, 20000);
  ASSERT_TRUE(parse_node_config("", "node.toml", c, error)) << error;
  EXPECT_FALSE(c.node.identifier.enabled);
  EXPECT_EQ(c.node.ids.soil_estimate_id, 0x305u);
  EXPECT_EQ(c.node.ids.soil_estimate_pgn, 0xFF15u);

  auto fails = [](const std::string& text, const std::string& what) {
    FileConfig c;
    std::string error;
    EXPECT_FALSE(parse_node_config(text, "node.toml", c, error)) << text;
    EXPECT_NE(error.find(what), std::string::npos) << error;
  };
  fails("[identifier]\nenabled = true\nforgetting_factor = 0.5\n", "node.toml:3: identifier.forgetting_factor must be in (0.5, 1]");
  fails("[identifier]\nforgetting_factor = 1.2\n", "node.toml:2: identifier.forgetting_factor must be in");
  fails("[identifier]\n\noffset_half_range_m = -0.1\n", "node.toml:3: identifier.offset_half_range_m must be in");
  fails("[identifier]\nenabled = 1\n", "node.toml:2: identifier.enabled");
  fails("[identifier]\nestimate_period_ms = 0\n", "node.toml:2: identifier.estimate_period_ms");
  fails("[identifier]\nforgeting_factor = 0.9\n", "node.toml:2: identifier.forgeting_factor is not a known key");
  fails("[can]\nsoil_estimate_id = 0x301\n", "node.toml:2: can.soil_estimate_id = 0x301 is also can.force_id");
  fails("[can]\nsoil_estimate_id = 0x304\n", "node.toml:2: can.soil_estimate_id = 0x304 is also MEASURED_FORCE (fixed)");
  fails("[can]\nid_format = \"j1939\"\n[j1939]\nsoil_estimate_pgn = 0xFF10\n",
        "node.toml:4: j1939.soil_estimate_pgn = 0xFF10 is also j1939.depth_pgn");
}

// Grouping and pooling of a study's runs (validate/study.*) on synthetic
// runs with a known k: F_DEM = F_modified / k_true.
#include <gtest/gtest.h>

#include <cmath>

#include "channels.hpp"
#include "validate/study.hpp"
#include "validate/study_report.hpp"
#include "validate/synthetic.hpp"

using namespace malt::validate;
namespace paper = malt::paper;

namespace {

std::vector<paper::Condition> five_tip_angles(char type, bool cohesive, double mu) {
  std::vector<paper::Condition> out;
  for (double theta : {15.0, 30.0, 45.0, 60.0, 75.0}) out.push_back({type, cohesive, malt::Shape::cone, theta, mu});
  return out;
}

void feed(const std::vector<LcmMessage>& stream, RunCollector& c) {
  int i = 0;
  for (const auto& m : stream) c.on_message(m.channel, m.bytes.data(), m.bytes.size(), "event " + std::to_string(i++));
}

SyntheticOptions options(double k, std::uint32_t seed, const std::string& suffix) {
  SyntheticOptions o;
  o.k_true = k;
  o.seed = seed;
  o.run_id_suffix = suffix;
  return o;
}

}  // namespace

TEST(Study, FiveTipAnglesMadeWithKPoolIntoOneGroupWithThatK) {
  RunCollector c;
  feed(synthetic_stream(five_tip_angles('C', false, 0.3), options(1.3, 1, "")), c);
  c.finish();
  Diagnostics d;
  const Study s = build_study(c.runs(), d);
  ASSERT_EQ(s.runs.size(), 5u);
  ASSERT_EQ(s.groups.size(), 1u);
  const StudyGroup& g = s.groups[0];
  EXPECT_EQ(g.group.type, "C");
  EXPECT_FALSE(g.group.cohesive);
  ASSERT_NE(g.paper, nullptr);
  EXPECT_DOUBLE_EQ(g.paper->k_modified, 1.01);
  EXPECT_EQ(g.runs_pooled[variant_index(Variant::modified)], 5u);
  EXPECT_EQ(g.tip_angles_deg.size(), 5u);
  const Fit& f = g.pooled[variant_index(Variant::modified)];
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.samples, 5u * 50u);
  EXPECT_NEAR(f.k, 1.3, 0.01);
  EXPECT_GT(f.r_squared, 0.99);
  EXPECT_TRUE(g.per_seed[1].empty());  // one seed: no spread
}

TEST(Study, PooledKWeighsEveryRunsSamplesNotTheMeanOfRunKs) {
  // Two angles with different k: the pooled slope lies between them and is
  // the least-squares slope over the union of the samples.
  RunCollector c;
  std::vector<paper::Condition> a = {{'B', true, malt::Shape::cone, 30.0, 0.3}};
  std::vector<paper::Condition> b = {{'B', true, malt::Shape::cone, 60.0, 0.3}};
  SyntheticOptions oa = options(1.1, 1, "-a"), ob = options(1.6, 2, "-b");
  oa.noise = ob.noise = 0;
  feed(synthetic_stream(a, oa), c);
  feed(synthetic_stream(b, ob), c);
  c.finish();
  Diagnostics d;
  const Study s = build_study(c.runs(), d);
  ASSERT_EQ(s.groups.size(), 1u);
  std::vector<double> dem, model;
  for (const StudyRun& r : s.runs) {
    const ForcePairs p = force_pairs(*r.run, Variant::modified, nullptr);
    dem.insert(dem.end(), p.dem.begin(), p.dem.end());
    model.insert(model.end(), p.model.begin(), p.model.end());
  }
  const double k = s.groups[0].pooled[1].k;
  EXPECT_NEAR(k, fit_through_origin(dem, model).k, 1e-12);
  EXPECT_GT(k, 1.1 + 1e-3);
  EXPECT_LT(k, 1.6 - 1e-3);
}

TEST(Study, SeedsOfAGroupGiveAPerSeedK) {
  RunCollector c;
  feed(synthetic_stream(five_tip_angles('A', true, 0.1), options(1.2, 1, "-seed1")), c);
  feed(synthetic_stream(five_tip_angles('A', true, 0.1), options(1.4, 2, "-seed2")), c);
  c.finish();
  Diagnostics d;
  const Study s = build_study(c.runs(), d);
  ASSERT_EQ(s.groups.size(), 1u);
  const auto& seeds = s.groups[0].per_seed[variant_index(Variant::modified)];
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_NEAR(seeds.at("1").k, 1.2, 0.01);
  EXPECT_NEAR(seeds.at("2").k, 1.4, 0.01);
  EXPECT_EQ(s.groups[0].runs_pooled[1], 10u);
  const std::string md = study_markdown(s, d, StudyReportOptions{});
  EXPECT_NE(md.find("| cone mu0.1 cohesive A | modified | 2 | 1: 1."), std::string::npos) << md;
}

TEST(Study, SeedIsTheRunIdsSeedSuffix) {
  EXPECT_EQ(seed_of("C-dry-cone-30deg-mu0.3-seed12"), "12");
  EXPECT_EQ(seed_of("C-dry-cone-30deg-mu0.3"), "");
  EXPECT_EQ(seed_of("run-seed"), "");
  EXPECT_EQ(seed_of("run-seedX"), "");
}

TEST(Study, ConditionsOutsideThePapersAreACustomGroup) {
  RunCollector c;
  feed(synthetic_stream({{'D', false, malt::Shape::cone, 30.0, 0.2}}, options(1.3, 1, "")), c);
  c.finish();
  Diagnostics d;
  const Study s = build_study(c.runs(), d);
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].paper, nullptr);
  EXPECT_TRUE(s.groups[0].pooled[1].ok);
  const std::string md = study_markdown(s, d, StudyReportOptions{});
  EXPECT_NE(md.find("custom conditions"), std::string::npos);
  EXPECT_NE(md.find("cone mu0.2 dry D"), std::string::npos);
  EXPECT_NE(md.find("not run / 1.67 (0.98)"), std::string::npos);  // the paper's cone mu 0 dry C, not run here
}

TEST(Study, AnIncompleteRunIsNotPooled) {
  auto stream = synthetic_stream(five_tip_angles('C', true, 0.5), options(1.3, 1, ""));
  // Drop the last run's end message: that run covers an unknown part of z.
  for (auto it = stream.rbegin(); it != stream.rend(); ++it)
    if (it->channel == malt::channels::dem_end) {
      stream.erase(std::next(it).base());
      break;
    }
  RunCollector c;
  feed(stream, c);
  c.finish();
  Diagnostics d;
  const Study s = build_study(c.runs(), d);
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].runs.size(), 5u);
  EXPECT_EQ(s.groups[0].runs_pooled[1], 4u);
  EXPECT_EQ(s.complete_runs(), 4u);
}

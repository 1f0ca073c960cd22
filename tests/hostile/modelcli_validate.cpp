// `malt validate` summaries (issue 19 item 9): one usable run has no
// standard deviation ("n/a", not ± 0.000), and a log without usable runs
// says "no runs" and exits non-zero, through the real command line.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "channels.hpp"
#include "lcmlog/event_log.hpp"
#include "validate/synthetic.hpp"
#include "validate/validator.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `malt ARGS`, stdout to `out`; returns the exit status.
int run_malt(const std::string& args, const std::string& out) {
  const int rc = std::system((std::string(MALT_CLI_PATH) + " " + args + " > " + out + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

void write_log(const std::string& path, const std::vector<malt::paper::Condition>& conditions) {
  malt::validate::SyntheticOptions opt;
  opt.k_true = 1.2;
  const auto stream = malt::validate::synthetic_stream(conditions, opt);
  malt::lcmlog::EventLogWriter writer;
  ASSERT_TRUE(writer.open(path)) << writer.error();
  for (const auto& m : stream) ASSERT_TRUE(writer.write(m.utime, m.channel, m.bytes.data(), m.bytes.size()));
  ASSERT_TRUE(writer.commit()) << writer.error();
}

}  // namespace

TEST(HostileValidate, SummaryTextOfZeroOneAndTwoRuns) {
  malt::validate::Summary s;
  EXPECT_EQ(malt::validate::summary_text(s, "+-"), "no runs");
  s.runs = 1;
  s.mean_abs_k_minus_1 = 0.25;
  EXPECT_EQ(malt::validate::summary_text(s, "+-"), "0.250 +- n/a over 1 run");
  s.runs = 2;
  s.std_abs_k_minus_1 = 0.125;
  EXPECT_EQ(malt::validate::summary_text(s, "±"), "0.250 ± 0.125 over 2 runs");
}

TEST(HostileValidate, OneRunHasNoStandardDeviation) {
  const std::string dir = ::testing::TempDir() + "modelcli_validate_one";
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  write_log(dir + "/one.lcm", {malt::paper::Condition{'C', true, malt::Shape::cone, 30.0, 0.3}});
  ASSERT_EQ(run_malt("validate --log " + dir + "/one.lcm --out " + dir + "/v", dir + "/stdout"), 0) << slurp(dir + "/stdout");
  const std::string out = slurp(dir + "/stdout");
  EXPECT_NE(out.find("+- n/a over 1 run"), std::string::npos) << out;
  EXPECT_EQ(out.find("+- 0.000"), std::string::npos) << out;
  const std::string md = slurp(dir + "/v/validation.md");
  EXPECT_NE(md.find("± n/a over 1 run"), std::string::npos) << md;
  EXPECT_EQ(md.find("± 0.000"), std::string::npos) << md;
}

TEST(HostileValidate, NoUsableRunMeansNoRunsAndANonZeroExit) {
  // Samples and an end but no run header: nothing the validator can use.
  const std::string dir = ::testing::TempDir() + "modelcli_validate_none";
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  malt::validate::SyntheticOptions opt;
  auto stream = malt::validate::synthetic_stream({malt::paper::Condition{'C', false, malt::Shape::cone, 30.0, 0.3}},
                                                 opt);
  malt::lcmlog::EventLogWriter writer;
  ASSERT_TRUE(writer.open(dir + "/none.lcm"));
  for (const auto& m : stream) {
    if (m.channel != malt::channels::dem_header) {
      ASSERT_TRUE(writer.write(m.utime, m.channel, m.bytes.data(), m.bytes.size()));
    }
  }
  ASSERT_TRUE(writer.commit());
  EXPECT_EQ(run_malt("validate --log " + dir + "/none.lcm --out " + dir + "/v", dir + "/stdout"), 3);
  const std::string out = slurp(dir + "/stdout");
  EXPECT_NE(out.find("no runs"), std::string::npos) << out;
  EXPECT_EQ(out.find("over 0 runs"), std::string::npos) << out;
}

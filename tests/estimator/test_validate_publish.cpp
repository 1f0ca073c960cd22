// `malt validate --publish URL` end to end: synthetic runs with a known k go
// through the real command line, the results are published with LCM's file
// provider (no network), read back and decoded as validation_result_t.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "channels.hpp"
#include "lcmlog/event_log.hpp"
#include "malt_rt/validation_result_t.hpp"

namespace {

int run(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

TEST(ValidatePublish, PublishedResultsCarryTheKnownK) {
  const std::string dir = ::testing::TempDir() + "validate_publish";
  const std::string malt = MALT_CLI_PATH;
  ASSERT_EQ(run("rm -rf " + dir + " && mkdir -p " + dir), 0);
  ASSERT_EQ(run(malt + " synth --k 1.25 --out " + dir + "/runs.lcm"), 0);
  ASSERT_EQ(run(malt + " validate --log " + dir + "/runs.lcm --out " + dir + "/out --publish 'file://" + dir +
                "/results.lcm?mode=w'"),
            0);
  malt::lcmlog::EventLogReader reader;
  ASSERT_TRUE(reader.open(dir + "/results.lcm")) << reader.error();
  malt::lcmlog::Event ev;
  std::map<std::string, int> per_variant;
  while (reader.next(ev)) {
    ASSERT_EQ(ev.channel, malt::channels::validation);
    malt_rt::validation_result_t m;
    ASSERT_GE(m.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())), 0);
    ++per_variant[m.model_variant];
    EXPECT_EQ(m.status, 0) << m.run_id << ": " << m.message;
    EXPECT_DOUBLE_EQ(m.abs_k_minus_1, std::fabs(m.k - 1.0));
    EXPECT_GT(m.samples_used, 2);
    if (m.model_variant == "modified") {
      EXPECT_NEAR(m.k, 1.25, 0.05) << m.run_id;
    }
  }
  EXPECT_TRUE(reader.issues().empty());
  EXPECT_EQ(per_variant["modified"], 16);
  EXPECT_EQ(per_variant["unmodified"], per_variant["modified"]);
}

TEST(ValidatePublish, AnUnusableUrlIsAnErrorNotASilentSuccess) {
  const std::string dir = ::testing::TempDir() + "validate_publish_bad";
  const std::string malt = MALT_CLI_PATH;
  ASSERT_EQ(run("rm -rf " + dir + " && mkdir -p " + dir), 0);
  ASSERT_EQ(run(malt + " synth --out " + dir + "/runs.lcm"), 0);
  EXPECT_NE(run(malt + " validate --log " + dir + "/runs.lcm --out " + dir + "/out --publish 'nosuchprovider://x'"), 0);
}

}  // namespace

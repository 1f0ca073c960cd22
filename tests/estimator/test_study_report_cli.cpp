// `malt validate --study-report DIR` through the real command line: the
// files it writes, and the clear errors of a log with no runs or no
// complete run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "channels.hpp"
#include "lcmlog/event_log.hpp"
#include "validate/synthetic.hpp"

namespace {

int run(const std::string& command, const std::string& log) {
  return std::system((command + " > " + log + " 2>&1").c_str());
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool write_log(const std::string& path, const std::vector<malt::validate::LcmMessage>& stream) {
  malt::lcmlog::EventLogWriter w;
  if (!w.open(path)) return false;
  for (const auto& m : stream) w.write(m.utime, m.channel, m.bytes.data(), m.bytes.size());
  return w.commit();
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  EXPECT_EQ(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
  return dir;
}

}  // namespace

TEST(StudyReportCli, WritesEveryFileWithOursBesideThePapers) {
  const std::string dir = fresh_dir("study_report_ok");
  const std::string malt = MALT_CLI_PATH;
  ASSERT_EQ(run(malt + " synth --k 1.3 --out " + dir + "/runs.lcm", dir + "/synth.txt"), 0);
  ASSERT_EQ(run(malt + " validate --log " + dir + "/runs.lcm --out " + dir + "/out --no-figures --study-report " + dir + "/study",
                dir + "/validate.txt"),
            0)
      << slurp(dir + "/validate.txt");
  for (const char* f : {"study.md", "groups.csv", "runs.csv", "anova.csv", "curves.csv"})
    EXPECT_FALSE(slurp(dir + "/study/" + f).empty()) << f;
  const std::string md = slurp(dir + "/study/study.md");
  EXPECT_NE(md.find("## Table 6"), std::string::npos);
  EXPECT_NE(md.find("not run / 0.66 (0.99)"), std::string::npos);  // cone mu 0, dry A: not in the small set
  EXPECT_NE(md.find("1.30 (1.00) / 0.93 (0.99)"), std::string::npos);  // cone mu 0.3, dry A: k_true = 1.3
  EXPECT_NE(md.find("0.165 ± 0.151 (8)"), std::string::npos);  // the paper's cone at mu_og 0.3
  const std::string groups = slurp(dir + "/study/groups.csv");
  EXPECT_EQ(groups.rfind("group,shape,mu_og,", 0), 0u);
  std::size_t lines = 0;
  for (char c : groups) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, 1u + 8u * 2u);  // header, 8 groups x 2 variants
  EXPECT_NE(slurp(dir + "/study/anova.csv").find("paper,modified,\"type II\",\"Intruder Shape\",0.004558,2"),
            std::string::npos);
}

TEST(StudyReportCli, DrawsTheFiguresWhereMatplotlibIsThere) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no /usr/bin/python3 with matplotlib";
  const std::string dir = fresh_dir("study_report_figures");
  const std::string malt = MALT_CLI_PATH;
  ASSERT_EQ(run(malt + " synth --out " + dir + "/runs.lcm", dir + "/synth.txt"), 0);
  ASSERT_EQ(run(malt + " validate --log " + dir + "/runs.lcm --out " + dir + "/out --study-report " + dir + "/study",
                dir + "/validate.txt"),
            0);
  EXPECT_FALSE(slurp(dir + "/study/figures/fig_cone_mu0.3.png").empty()) << slurp(dir + "/validate.txt");
}

TEST(StudyReportCli, AnEmptyLogIsAClearError) {
  const std::string dir = fresh_dir("study_report_empty");
  ASSERT_TRUE(write_log(dir + "/empty.lcm", {}));
  const int rc = run(std::string(MALT_CLI_PATH) + " validate --log " + dir + "/empty.lcm --out " + dir +
                         "/out --study-report " + dir + "/study",
                     dir + "/err.txt");
  EXPECT_NE(rc, 0);
  EXPECT_NE(slurp(dir + "/err.txt").find("holds no runs"), std::string::npos) << slurp(dir + "/err.txt");
  EXPECT_TRUE(slurp(dir + "/study/study.md").empty());
}

TEST(StudyReportCli, ALogWithoutACompleteRunIsAClearError) {
  const std::string dir = fresh_dir("study_report_incomplete");
  std::vector<malt::validate::LcmMessage> stream;
  for (auto& m : malt::validate::synthetic_stream(malt::validate::small_condition_set(), {}))
    if (m.channel != malt::channels::dem_end) stream.push_back(m);  // no run ever ends
  ASSERT_TRUE(write_log(dir + "/cut.lcm", stream));
  const int rc = run(std::string(MALT_CLI_PATH) + " validate --log " + dir + "/cut.lcm --out " + dir +
                         "/out --study-report " + dir + "/study",
                     dir + "/err.txt");
  EXPECT_NE(rc, 0);
  EXPECT_NE(slurp(dir + "/err.txt").find("none of the 16 runs"), std::string::npos) << slurp(dir + "/err.txt");
  EXPECT_TRUE(slurp(dir + "/study/study.md").empty());
}

TEST(StudyReportCli, TheStudyNeedsAFolderOfItsOwn) {
  const std::string dir = fresh_dir("study_report_same");
  const std::string malt = MALT_CLI_PATH;
  ASSERT_EQ(run(malt + " synth --out " + dir + "/runs.lcm", dir + "/synth.txt"), 0);
  EXPECT_EQ(run(malt + " validate --log " + dir + "/runs.lcm --out " + dir + "/o --study-report " + dir + "/o",
                dir + "/err.txt"),
            2 << 8);
}

// Two studies' logs (seed 1 of a matrix, more seeds of a part of it) read as
// one set of runs: the report's seed table then has both seeds.
TEST(StudyReportCli, SeveralLogsAreReadAsOneStudy) {
  const std::string dir = fresh_dir("study_report_two_logs");
  malt::validate::SyntheticOptions one, two;
  one.run_id_suffix = "-seed1";
  two.run_id_suffix = "-seed2";
  two.seed = 2;
  const auto conditions = malt::validate::small_condition_set();
  ASSERT_TRUE(write_log(dir + "/seed1.lcm", malt::validate::synthetic_stream(conditions, one)));
  ASSERT_TRUE(write_log(dir + "/seed2.lcm", malt::validate::synthetic_stream(conditions, two)));
  const std::string malt = MALT_CLI_PATH;
  ASSERT_EQ(run(malt + " validate --log " + dir + "/seed1.lcm --log " + dir + "/seed2.lcm --out " + dir +
                    "/out --no-figures --study-report " + dir + "/study",
                dir + "/validate.txt"),
            0)
      << slurp(dir + "/validate.txt");
  const std::string md = slurp(dir + "/study/study.md");
  EXPECT_EQ(md.find("No group has runs of two or more seeds"), std::string::npos) << md;
  EXPECT_NE(md.find("| k per seed |"), std::string::npos) << md;
  std::size_t rows = 0;  // 16 runs per log, one results line per run and variant
  const std::string csv = slurp(dir + "/out/validation.csv");
  for (std::size_t at = csv.find("-seed2"); at != std::string::npos; at = csv.find("-seed2", at + 1)) ++rows;
  EXPECT_EQ(rows, 32u) << csv;
}

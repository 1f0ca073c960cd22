// A whole tiny study through the malt-sim binary (sim/studies/ci_tiny.toml:
// 4 conditions on 2 beds): one condition interrupted, the study resumed,
// the merged study.lcm holding every run exactly once, and a bed that does
// not match refused. Label dem.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "channels.hpp"
#include "lcmlog/event_log.hpp"
#include "malt_rt/dem_run_end_t.hpp"
#include "malt_rt/dem_run_header_t.hpp"

namespace {

namespace fs = std::filesystem;

/// Where run() puts a command's output: one file per test process.
fs::path output_file() { return fs::temp_directory_path() / ("malt_study_test_" + std::to_string(::getpid()) + ".out"); }

int run(const std::string& command) {
  const int status = std::system((command + " >" + output_file().string() + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string output() {
  std::ifstream in(output_file());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Run id -> end status of every run in a log; counts each header.
std::map<std::string, int> runs_in(const std::string& path, int& headers) {
  std::map<std::string, int> ends;
  headers = 0;
  malt::lcmlog::EventLogReader log;
  EXPECT_TRUE(log.open(path)) << path;
  malt::lcmlog::Event e;
  while (log.next(e)) {
    if (e.channel == malt::channels::dem_header) ++headers;
    if (e.channel != malt::channels::dem_end) continue;
    malt_rt::dem_run_end_t end;
    EXPECT_GE(end.decode(e.data.data(), 0, static_cast<int>(e.data.size())), 0);
    EXPECT_EQ(ends.count(end.run_id), 0U) << end.run_id << " twice";
    ends[end.run_id] = end.status;
  }
  EXPECT_TRUE(log.issues().empty());
  return ends;
}

TEST(StudyRuns, InterruptedConditionResumesAndTheLogHoldsEveryRunOnce) {
  const fs::path out = fs::temp_directory_path() / ("malt_study_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string study = std::string(MALT_STUDIES_DIR) + "/ci_tiny.toml";
  const std::string sim = std::string(MALT_SIM_BINARY) + " study " + study + " --out " + out.string() + " --quiet";
  // The first run started afresh stops after its first progress call: the
  // study ends "interrupted" with the other three complete.
  ASSERT_EQ(run(sim + " --stop-one-after-steps 1"), 3) << output();
  int headers = 0;
  std::map<std::string, int> ends = runs_in((out / "study.lcm").string(), headers);
  EXPECT_EQ(ends.size(), 3U);
  EXPECT_EQ(headers, 3);
  int with_checkpoint = 0;
  for (const auto& d : fs::directory_iterator(out / "runs"))
    with_checkpoint += fs::exists(d.path() / "checkpoint.bin") && !ends.count(d.path().filename().string()) ? 1 : 0;
  EXPECT_EQ(with_checkpoint, 1);
  // The same command resumes it; the log is rebuilt, never appended to.
  ASSERT_EQ(run(sim), 0) << output();
  EXPECT_NE(output().find("4/4 conditions complete"), std::string::npos) << output();
  ends = runs_in((out / "study.lcm").string(), headers);
  EXPECT_EQ(headers, 4);
  ASSERT_EQ(ends.size(), 4U);
  for (const auto& [id, status] : ends) EXPECT_EQ(status, 0) << id;
  // Once more: nothing to run, the same four runs.
  ASSERT_EQ(run(sim), 0) << output();
  EXPECT_NE(output().find("4 finished before, 0 to run"), std::string::npos) << output();
  ends = runs_in((out / "study.lcm").string(), headers);
  EXPECT_EQ(headers, 4);
  EXPECT_EQ(ends.size(), 4U);
  std::ifstream csv(out / "conditions.csv");
  std::string line;
  int complete = 0;
  while (std::getline(csv, line)) complete += line.find(",complete,") != std::string::npos ? 1 : 0;
  EXPECT_EQ(complete, 4);
  // A selection that keeps nothing: bad input, nothing touched.
  EXPECT_EQ(run(sim + " --select type=B"), 2);
  EXPECT_NE(output().find("keeps none"), std::string::npos) << output();
#ifdef MALT_CLI_BINARY
  // The estimator's validator reads the merged log as it reads one run's.
  EXPECT_EQ(run(std::string(MALT_CLI_BINARY) + " validate --log " + (out / "study.lcm").string() + " --out " +
                (out / "validation").string()),
            0) << output();
#endif
  // A bed that does not match its runs (the cohesive bed under the dry
  // runs): each run refuses it naming the differing key, fails, and the
  // others are untouched; the study says "some failed".
  fs::copy_file(out / "beds/A-cohesive-seed1/bed.bin", out / "beds/A-dry-seed1/bed.bin",
                fs::copy_options::overwrite_existing);
  for (const char* run_dir : {"runs/A-dry-cone-60deg-mu0.3-seed1", "runs/A-dry-cone-75deg-mu0.3-seed1"})
    fs::remove_all(out / run_dir);
  ASSERT_EQ(run(sim), 1) << output();
  EXPECT_NE(output().find("2 failed"), std::string::npos) << output();
  std::ifstream log(out / "runs/A-dry-cone-60deg-mu0.3-seed1/log.txt");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("grains.cohesion differs"), std::string::npos) << text.str();
  ends = runs_in((out / "study.lcm").string(), headers);
  EXPECT_EQ(ends.size(), 2U);
  fs::remove_all(out);
  fs::remove(output_file());
}

}  // namespace

// One validation, one error (issue 18 item 2, issue 19 item 11's "the
// model's own rejections name file:line and the allowed range"): the same
// bad value gets the same words from the node's TOML (with file:line), from
// `malt predict --KEY VALUE` and, as status and field formatted the same
// way, from the C API, for every numeric field and NaN, Inf, negative and
// absurd values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "fields/input_fields.hpp"
#include "malt.h"
#include "node/node_config.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

/// stderr of `malt predict ARGS` (and its exit status).
std::string predict_error(const std::string& args, int& rc) {
  // One file per process: ctest -j runs this binary's tests side by side.
  const std::string err = ::testing::TempDir() + "modelcli_same_error." + std::to_string(::getpid()) + ".stderr";
  const int s = std::system((std::string(MALT_CLI_PATH) + " predict " + args + " > /dev/null 2> " + err).c_str());
  rc = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  const std::string text = slurp(err);
  std::remove(err.c_str());
  return text;
}

struct Row {
  const char* section;  // TOML section, and the option's prefix
  const char* key;      // TOML key
  double per_si;        // file value / SI value
  std::function<void(malt_soil&, malt_intruder&, double)> set;  // C API, SI
};

const Row kRows[] = {
    {"soil", "friction_angle_deg", 1 / malt::limits::deg, [](malt_soil& s, malt_intruder&, double v) { s.friction_angle = v; }},
    {"soil", "grain_density", 1, [](malt_soil& s, malt_intruder&, double v) { s.grain_density = v; }},
    {"soil", "packing_fraction", 1, [](malt_soil& s, malt_intruder&, double v) { s.packing_fraction = v; }},
    {"soil", "gravity", 1, [](malt_soil& s, malt_intruder&, double v) { s.gravity = v; }},
    {"soil", "cohesion", 1, [](malt_soil& s, malt_intruder&, double v) { s.cohesion = v; }},
    {"soil", "grain_friction", 1, [](malt_soil& s, malt_intruder&, double v) { s.grain_friction = v; }},
    {"intruder", "tip_half_angle_deg", 1 / malt::limits::deg,
     [](malt_soil&, malt_intruder& t, double v) { t.tip_half_angle = v; }},
    {"intruder", "base_half_width", 1, [](malt_soil&, malt_intruder& t, double v) { t.base_half_width = v; }},
    {"intruder", "body_length", 1, [](malt_soil&, malt_intruder& t, double v) { t.body_length = v; }},
    {"intruder", "interface_friction", 1, [](malt_soil&, malt_intruder& t, double v) { t.interface_friction = v; }},
};

}  // namespace

TEST(HostileSameError, EveryFieldAndBadValueGetsOneMessageFromFileCommandLineAndCApi) {
  struct Bad {
    const char* toml;  // as written in the file and on the command line
    double value;
  };
  const Bad bads[] = {{"nan", NAN}, {"inf", INFINITY}, {"-inf", -INFINITY}, {"-1", -1.0}, {"1e300", 1e300}};
  int compared = 0;
  for (const Row& row : kRows) {
    for (const Bad& bad : bads) {
      // C API: the model's verdict, status and field.
      malt_soil soil;
      malt_intruder tool;
      malt_options opt;
      malt_soil_default(&soil);
      malt_intruder_default(&tool);
      malt_options_default(&opt);
      row.set(soil, tool, bad.value / row.per_si);
      malt_model model;
      malt_field field = MALT_FIELD_NONE;
      const malt_status status = malt_configure(&soil, &tool, &opt, &model, &field);
      const std::string key = std::string(row.section) + "." + row.key;
      if (status == MALT_OK) continue;  // accepted everywhere (an endless body)
      // Node configuration: file:line, then the message.
      malt::node::FileConfig config;
      std::string node_error;
      const std::string toml = std::string("[") + row.section + "]\n" + row.key + " = " + bad.toml + "\n";
      ASSERT_FALSE(malt::node::parse_node_config(toml, "node.toml", config, node_error)) << key << " " << bad.toml;
      ASSERT_EQ(node_error.rfind("node.toml:2: ", 0), 0U) << node_error;
      const std::string node_text = node_error.substr(std::string("node.toml:2: ").size());
      // The C API's status and field, in the same words (its range is the same table).
      malt::Soil s;
      malt::Intruder t;
      s.friction_angle = soil.friction_angle;
      s.grain_density = soil.grain_density;
      s.packing_fraction = soil.packing_fraction;
      s.gravity = soil.gravity;
      s.cohesion = soil.cohesion;
      s.grain_friction = soil.grain_friction;
      t.tip_half_angle = tool.tip_half_angle;
      t.base_half_width = tool.base_half_width;
      t.body_length = tool.body_length;
      t.interface_friction = tool.interface_friction;
      const malt::ConfigResult c_api{static_cast<malt::Status>(status), static_cast<malt::Field>(field)};
      EXPECT_EQ(node_text, malt::fields::rejection(c_api, s, t, malt::Options{})) << key << " " << bad.toml;
      // malt predict --KEY VALUE: the same text after its own prefix.
      int rc = 0;
      const std::string cli = predict_error("--" + key + " " + bad.toml, rc);
      EXPECT_EQ(rc, 2) << key << " " << bad.toml;
      EXPECT_EQ(cli, "malt predict: --" + node_text) << key << " " << bad.toml;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 48);  // 10 fields x 5 values, less body_length = inf and 1e300 (accepted: [0, inf])
}

TEST(HostileSameError, ACombinationNamesTheFieldItsLineAndTheBoundThatDepends) {
  // Issue 18 item 4's overflow: punching, table7, C = 1e9 Pa, μ_gg = 1e-30.
  const std::string toml = "[model]\nfailure_mode = \"punching\"\n[soil]\ncohesion = 1e9\ngrain_friction = 1e-30\n";
  malt::node::FileConfig config;
  std::string error;
  ASSERT_FALSE(malt::node::parse_node_config(toml, "node.toml", config, error));
  const std::string text =
      "soil.grain_friction = 1e-30 is inconsistent with other fields: must be in [0.6, 10] (punching with "
      "cohesion_rule table7 and C > 0: C' = psi C / mu_gg must not exceed 1e9 Pa)";
  EXPECT_EQ(error, "node.toml:5: " + text);
  int rc = 0;
  EXPECT_EQ(predict_error("--model.failure_mode punching --soil.cohesion 1e9 --soil.grain_friction 1e-30", rc),
            "malt predict: --" + text);
  EXPECT_EQ(rc, 2);
  malt_soil soil;
  malt_intruder tool;
  malt_options opt;
  malt_soil_default(&soil);
  malt_intruder_default(&tool);
  malt_options_default(&opt);
  soil.cohesion = 1e9;
  soil.grain_friction = 1e-30;
  opt.failure_mode = MALT_PUNCHING;
  malt_model model;
  malt_field field = MALT_FIELD_NONE;
  EXPECT_EQ(malt_configure(&soil, &tool, &opt, &model, &field), MALT_INCONSISTENT);
  EXPECT_EQ(field, MALT_FIELD_GRAIN_FRICTION);
  malt_range range;
  ASSERT_EQ(malt_field_range(field, &soil, &tool, &opt, &range), MALT_OK);
  EXPECT_DOUBLE_EQ(range.lo, 0.6);
  EXPECT_DOUBLE_EQ(range.hi, 10.0);
}

TEST(HostileSameError, ATeethCountThatDoesNotFitIsRefusedAsTheModelWould) {
  malt::node::FileConfig config;
  std::string error;
  ASSERT_FALSE(malt::node::parse_node_config("[intruder]\ntooth_count = 70000\n", "node.toml", config, error));
  const std::string text = "intruder.tooth_count = 70000 is out of range: must be a whole number in [1, 1024]";
  EXPECT_EQ(error, "node.toml:2: " + text);
  int rc = 0;
  EXPECT_EQ(predict_error("--intruder.tooth_count 70000", rc), "malt predict: --" + text);
}

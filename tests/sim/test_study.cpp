// Study files (malt-sim study): the matrix, the selection, every refusal
// with its file:line:key, and the scenes made from the paper's tables.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "paper/conditions.hpp"
#include "io/run_messages.hpp"
#include "protocols/bed_reuse.hpp"
#include "study/study_file.hpp"
#include "study/study_plan.hpp"

namespace malt::sim {
namespace {

StudySpec parsed(const std::string& text) {
  StudySpec s;
  std::string error;
  EXPECT_TRUE(parse_study(text, "s.toml", s, error)) << error;
  return s;
}

std::string refusal(const std::string& text) {
  StudySpec s;
  std::string error;
  EXPECT_FALSE(parse_study(text, "s.toml", s, error));
  return error;
}

TEST(StudyFile, TheDefaultMatrixIsThePapers280Conditions) {
  const std::vector<StudyCondition> all = study_matrix(parsed(""));
  ASSERT_EQ(all.size(), 280U);
  std::map<double, int> cone_by_mu;
  std::map<char, int> by_type;
  int shape_group = 0, cohesive = 0;
  std::set<std::string> labels;
  for (const StudyCondition& c : all) {
    if (c.mu_og == 0.3) {
      ++shape_group;
    } else {
      EXPECT_EQ(c.shape, Shape::cone);
      ++cone_by_mu[c.mu_og];
    }
    ++by_type[c.type];
    cohesive += c.cohesive ? 1 : 0;
    labels.insert(condition_label(c));
  }
  EXPECT_EQ(shape_group, 120);  // 4 types x 2 cohesion x 5 angles x 3 shapes
  EXPECT_EQ(cone_by_mu, (std::map<double, int>{{0.0, 40}, {0.1, 40}, {0.5, 40}, {0.7, 40}}));
  EXPECT_EQ(by_type, (std::map<char, int>{{'A', 70}, {'B', 70}, {'C', 70}, {'D', 70}}));
  EXPECT_EQ(cohesive, 140);
  EXPECT_EQ(labels.size(), 280U);  // every run its own folder and run id
}

TEST(StudyFile, SeedsMultiplyTheMatrix) {
  EXPECT_EQ(study_matrix(parsed("[study]\nseeds = [1, 2, 3]\n")).size(), 840U);
}

TEST(StudyFile, AnUnknownFactorOrKeyIsNamedWithItsLine) {
  EXPECT_EQ(refusal("[matrix]\ntypes = [\"A\"]\ngrain_size = 3\n"), "s.toml:3: matrix.grain_size is not a known key");
  EXPECT_EQ(refusal("[study]\nname = \"x\"\n[materials]\ne = 1\n"), "s.toml:4: materials.e is not a known key");
  EXPECT_EQ(refusal("[select]\ncolour = \"red\"\n"),
            "s.toml:2: select.colour is not a selection key (one of type, cohesion, shape, theta, mu_og, seed)");
}

TEST(StudyFile, ABadValueIsNamedWithItsLine) {
  EXPECT_NE(refusal("[matrix]\ntypes = [\"E\"]\n").find("s.toml:2: matrix.types entries must be one of A, B, C, D"),
            std::string::npos);
  EXPECT_NE(refusal("[matrix]\ncohesion = [\"wet\"]\n").find("s.toml:2: matrix.cohesion"), std::string::npos);
  EXPECT_NE(refusal("[matrix]\nshapes = [\"sphere\"]\n").find("s.toml:2: matrix.shapes"), std::string::npos);
  EXPECT_NE(refusal("\n[matrix]\ntip_angles_deg = [30, 95]\n").find("s.toml:3: matrix.tip_angles_deg"),
            std::string::npos);
  EXPECT_NE(refusal("[study]\nfailure_mode = \"guess\"\n").find("s.toml:2: study.failure_mode must be"),
            std::string::npos);
  EXPECT_NE(refusal("[study]\nseeds = []\n").find("s.toml:2: study.seeds"), std::string::npos);
  EXPECT_NE(refusal("[scale]\nintruder_scale = 0\n").find("s.toml:2: scale.intruder_scale must be in"),
            std::string::npos);
  EXPECT_NE(refusal("[select]\ntheta = \"steep\"\n").find("s.toml:2: select.theta must be a number"),
            std::string::npos);
  EXPECT_NE(refusal("[select]\ntype = []\n").find("s.toml:2: select.type selects nothing"), std::string::npos);
  // The cone at mu_og 0.3 is the shape group's: a second copy would run twice.
  EXPECT_NE(refusal("[matrix]\ncone_frictions = [0.1, 0.3]\n").find("s.toml:2: matrix.cone_frictions holds"),
            std::string::npos);
}

TEST(StudyFile, AnEmptySelectionNamesTheSelection) {
  StudySpec s = parsed("[matrix]\ntypes = [\"A\"]\n[select]\ntype = \"B\"\n");
  std::vector<StudyCondition> kept;
  std::string error;
  EXPECT_FALSE(select_conditions(s, kept, error));
  EXPECT_NE(error.find("keeps none of the matrix's 70 conditions"), std::string::npos) << error;
  EXPECT_NE(error.find("s.toml:4: select.type"), std::string::npos) << error;
  // The same from the command line names the option.
  s = parsed("[matrix]\ntypes = [\"A\"]\n");
  ASSERT_TRUE(add_selection("theta=33", s.select, error));
  EXPECT_FALSE(select_conditions(s, kept, error));
  EXPECT_NE(error.find("--select theta=33"), std::string::npos) << error;
}

TEST(StudyFile, SelectionFromTheFileAndTheCommandLine) {
  StudySpec s = parsed("[select]\ntype = \"C\"\nshape = [\"cone\", \"tp\"]\n");
  std::vector<StudyCondition> kept;
  std::string error;
  ASSERT_TRUE(select_conditions(s, kept, error)) << error;
  EXPECT_EQ(kept.size(), 2U * (2 * 5 + 5 * 4));  // cohesion x (cone, tp at 0.3 + cone at four mu_og)
  ASSERT_TRUE(add_selection("theta=30,45", s.select, error)) << error;
  ASSERT_TRUE(add_selection("mu_og=0.3", s.select, error)) << error;
  ASSERT_TRUE(select_conditions(s, kept, error)) << error;
  EXPECT_EQ(kept.size(), 2U * 2 * 2);
  for (const StudyCondition& c : kept) {
    EXPECT_EQ(c.type, 'C');
    EXPECT_TRUE(c.theta_deg == 30 || c.theta_deg == 45);
  }
  EXPECT_FALSE(add_selection("colour=red", s.select, error));
  EXPECT_EQ(error, "--select colour=red: colour is not a selection key (one of type, cohesion, shape, theta, mu_og, seed)");
  EXPECT_FALSE(add_selection("seed=1.5", s.select, error));
  EXPECT_NE(error.find("--select seed=1.5: seed must be a non-negative integer"), std::string::npos) << error;
  EXPECT_FALSE(add_selection("type", s.select, error));
  EXPECT_NE(error.find("must be key=value"), std::string::npos) << error;
}

// A base scene with soft grains, so the generated scenes pass the Rayleigh check at any size.
constexpr const char* kBase = "[material]\nyoungs_modulus = 1e7\n[engine]\ntimestep = 2e-5\n";

StudyPlan planned(const std::string& study, std::vector<StudyCondition>* kept = nullptr) {
  StudySpec s = parsed(study);
  std::vector<StudyCondition> conditions;
  std::string error;
  EXPECT_TRUE(select_conditions(s, conditions, error)) << error;
  StudyPlan plan;
  EXPECT_TRUE(plan_study(s, conditions, kBase, "base.toml", plan, error)) << error;
  if (kept != nullptr) *kept = conditions;
  return plan;
}

Scene scene_of(const std::string& text) {
  Scene s;
  std::string error;
  EXPECT_TRUE(parse_scene(text, "generated", s, error)) << error;
  return s;
}

TEST(StudyPlan, ScenesTakeTable1Table2AndThePackingOfThePaper) {
  const StudyPlan plan = planned(
      "[matrix]\ntypes = [\"C\"]\ncohesion = [\"cohesive\"]\nshapes = [\"cone\"]\ntip_angles_deg = [30, 60]\n"
      "cone_frictions = []\n[scale]\nintruder_scale = 0.2\ndiameter_scale = 0.5\n");
  ASSERT_EQ(plan.runs.size(), 2U);
  ASSERT_EQ(plan.beds.size(), 1U);
  const Scene s30 = scene_of(plan.runs[0].scene_text), s60 = scene_of(plan.runs[1].scene_text);
  const double deg = M_PI / 180;
  // Table 2 x 0.2: R = 28.6 mm at 30 deg, 42.9 mm at 60 deg; h = R / tan(theta).
  EXPECT_DOUBLE_EQ(s30.penetration.intruder.base_half_width, 0.0286 * 0.2);
  EXPECT_DOUBLE_EQ(s60.penetration.intruder.base_half_width, 0.0429 * 0.2);
  EXPECT_NEAR(s30.penetration.target_depth, 0.0286 * 0.2 / std::tan(30 * deg), 1e-12);
  EXPECT_NEAR(s60.penetration.target_depth, 0.0429 * 0.2 / std::tan(60 * deg), 1e-12);
  EXPECT_NEAR(plan.runs[0].target_depth, 0.2 * 0.0495, 1e-5);  // Table 2's h = 49.5 mm
  // Table 1, type C, cohesive: mu_gg 0.8, chi 0.6, C = 800 Pa; Table 7: general (0).
  EXPECT_DOUBLE_EQ(s30.world.grains.friction, 0.8);
  EXPECT_DOUBLE_EQ(s30.world.grains.rolling_shape, 0.6);
  EXPECT_DOUBLE_EQ(s30.world.grains.cohesion, 800);
  EXPECT_TRUE(s30.world.effects & kCohesion);
  EXPECT_EQ(s30.failure_mode, 0);
  EXPECT_EQ(s30.bed_type, "C");
  EXPECT_NEAR(s30.repose_angle, 35.6 * deg, 1e-12);
  EXPECT_DOUBLE_EQ(s30.bed.diameter_scale, 0.5);
  // The box: 3.5 widest intruders (the 60 deg cone, 2 x 8.58 mm); the bed:
  // the deepest burial (the 30 deg cone's h) plus 0.85 widths; N from psi = 0.6.
  const PlannedBed& bed = plan.beds[0];
  const double width = 2 * 0.0429 * 0.2;
  EXPECT_NEAR(bed.box, 3.5 * width, 1e-12);
  EXPECT_NEAR(bed.height, s30.penetration.target_depth + 0.85 * width, 1e-12);
  const double v = mean_grain_volume(s30.bed);
  EXPECT_EQ(bed.particles, std::lround(0.6 * bed.box * bed.box * bed.height / v));
  EXPECT_EQ(s30.bed.particles, bed.particles);
  EXPECT_DOUBLE_EQ(s30.bed.size_x, bed.box);
  // One bed for both intruders: the bed-reuse check accepts it for each.
  const Scene bed_scene = scene_of(bed.scene_text);
  EXPECT_EQ(bed_mismatch(bed_scene, s30), "");
  EXPECT_EQ(bed_mismatch(bed_scene, s60), "");
}

// Measured sand piles can stand in for Table 1's phi, type by type.
TEST(StudyPlan, ReposeAnglesOfTheStudyReplaceTable1sForTheTypesNamed) {
  const StudyPlan plan = planned(
      "[matrix]\ntypes = [\"A\", \"B\"]\ncohesion = [\"dry\"]\nshapes = [\"cone\"]\ntip_angles_deg = [45]\n"
      "cone_frictions = []\n[scale]\nintruder_scale = 0.1\n[repose_angles_deg]\nB = 23.7\n");
  ASSERT_EQ(plan.runs.size(), 2U);
  const double deg = M_PI / 180;
  EXPECT_NEAR(scene_of(plan.runs[0].scene_text).repose_angle, 17.3 * deg, 1e-12);  // A: Table 1
  EXPECT_NEAR(scene_of(plan.runs[1].scene_text).repose_angle, 23.7 * deg, 1e-12);  // B: the study's
  EXPECT_DOUBLE_EQ(scene_of(plan.runs[1].scene_text).world.grains.friction, 0.2);  // the bed stays Table 1's
  EXPECT_NE(refusal("[repose_angles_deg]\nC = 95\n").find("s.toml:2: repose_angles_deg.C must be in"),
            std::string::npos);
  EXPECT_EQ(refusal("[repose_angles_deg]\nE = 30\n"), "s.toml:2: repose_angles_deg.E is not a known key");
}

TEST(StudyPlan, AtThePapersScaleABedIsThePapers) {
  // 300 mm x 300 mm x 180 mm at psi = 0.6: 2.25 M grains (Sec. 2.1.3).
  const StudyPlan plan = planned("[select]\ntype = \"A\"\ncohesion = \"dry\"\n");
  ASSERT_EQ(plan.beds.size(), 1U);
  EXPECT_NEAR(plan.beds[0].box, 0.3003, 1e-4);        // 3.5 x 85.8 mm
  EXPECT_NEAR(plan.beds[0].height, 0.1796, 1e-3);     // 106.7 mm + 0.85 x 85.8 mm
  EXPECT_NEAR(static_cast<double>(plan.beds[0].particles), 2.25e6, 0.03e6);
  EXPECT_EQ(plan.runs.size(), 35U);
}

TEST(StudyPlan, BedsArePerTypeCohesionAndSeedAndFailureModesFollowTable7) {
  std::vector<StudyCondition> kept;
  const StudyPlan plan = planned("[study]\nseeds = [1, 2]\n[select]\ntheta = 75\nshape = \"cone\"\nmu_og = 0.3\n", &kept);
  EXPECT_EQ(plan.runs.size(), 16U);  // 4 types x 2 cohesion x 2 seeds
  EXPECT_EQ(plan.beds.size(), 16U);
  for (const PlannedRun& r : plan.runs) {
    EXPECT_EQ(scene_of(r.scene_text).failure_mode, r.condition.type <= 'B' ? 1 : 0) << r.label;
    EXPECT_EQ(plan.beds[r.bed].label, bed_label(r.condition));
    EXPECT_EQ(scene_of(r.scene_text).seed, r.condition.seed);
    EXPECT_EQ(run_id_of(scene_of(r.scene_text)), r.label);  // the folder is the run id
  }
  const StudyPlan measured = planned("[study]\nfailure_mode = \"measured\"\n[select]\ntheta = 75\nshape = \"sp\"\n");
  for (const PlannedRun& r : measured.runs) {
    const Scene s = scene_of(r.scene_text);
    EXPECT_EQ(s.failure_mode, -1);
    EXPECT_TRUE(s.strain_rate.enabled);
  }
}

}  // namespace
}  // namespace malt::sim

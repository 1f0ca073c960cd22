// A study's selected conditions made into scenes as the paper runs them
// (Sec. 2.1.3): Table 1's bed per type and cohesion, Table 2's intruder
// scaled by one factor, the grain count set from psi = 0.6, the run until
// the intruder is buried, Table 7's failure mode (or the measured one), and
// one prepared bed per (type, cohesion, seed) shared by its intruders.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "study/study_file.hpp"

namespace malt::sim {

/// One bed: prepared once (malt-sim prepare) and penetrated by every run of it.
struct PlannedBed {
  std::string label;        ///< bed_label(): its folder under OUT/beds/
  std::string scene_text;   ///< the scene it is prepared from (one of its runs')
  double box{0};            ///< side of the periodic box [m]
  double height{0};         ///< bed height the grain count is set from [m]
  long particles{0};
  double cost{0};           ///< estimated particle-steps of its preparation [-]
};

/// One condition: a penetration of its bed.
struct PlannedRun {
  StudyCondition condition;
  std::string label;        ///< condition_label(): its folder under OUT/runs/
  std::size_t bed{0};       ///< index into StudyPlan::beds
  std::string scene_text;   ///< the generated scene file
  double tip_height{0};     ///< h of Table 2 times intruder_scale [m]
  double target_depth{0};   ///< h (1 + burial_margin) [m]
  double cost{0};           ///< estimated particle-steps of the penetration [-]
};

struct StudyPlan {
  std::vector<PlannedBed> beds;
  std::vector<PlannedRun> runs;
};

/// The scenes of `conditions`, from the base scene's text (its [material],
/// [effects], [engine], [preparation], [grains] rolling_radius and
/// cohesion_range, [bed] diameters, [penetration] velocity etc.); the keys
/// the study sets are replaced. Every scene made is parsed as a scene file
/// would be; an error names the base scene or the condition.
bool plan_study(const StudySpec& spec, const std::vector<StudyCondition>& conditions, const std::string& base_text,
                const std::string& base_source, StudyPlan& out, std::string& error);

}  // namespace malt::sim

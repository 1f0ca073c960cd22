// A study file (TOML, `malt-sim study`): the paper's matrix of conditions
// (types x cohesion x shapes x tip angles x mu_og, times seeds), the scale
// the runs are made at, the base scene that gives every other DEM setting,
// and a selection of the matrix. Every key and its default:
// docs/simulator.md, "Studies: malt-sim study".
#pragma once
#include <map>
#include <string>
#include <vector>

#include "malt/shape.hpp"

namespace malt::sim {

/// One condition of a study: one penetration run.
struct StudyCondition {
  char type{'C'};              ///< Table 1 bed type A..D
  bool cohesive{false};        ///< C = 1000 Pa x mu_gg (Table 1), else C = 0
  Shape shape{Shape::cone};
  double theta_deg{30};        ///< tip half angle [deg]
  double mu_og{0.3};           ///< interface friction [-]
  unsigned seed{1};            ///< of the bed (scene.seed)
};

/// "A-dry-cone-30deg-mu0.3": the run's scene.name.
std::string condition_name(const StudyCondition& c);
/// "A-dry-cone-30deg-mu0.3-seed1": the run's folder and its run id (run_id_of: name-seed<s>).
std::string condition_label(const StudyCondition& c);
/// "A-dry-seed1": the bed every intruder of (type, cohesion, seed) shares.
std::string bed_label(const StudyCondition& c);

/// [scale]: one factor for the intruders, one for the grains, and the box
/// in units of the widest intruder of a bed.
struct StudyScale {
  double intruder_scale{1.0};    ///< multiplies Table 2's l, l_c (and so h) [-]
  double diameter_scale{1.0};    ///< bed.diameter_scale of every run [-]
  double box_over_width{3.5};    ///< box side / widest intruder (paper: 300 mm / 85.8 mm) [-]
  double floor_over_width{0.85}; ///< bed height - deepest burial, over that width (paper: 73 mm / 85.8 mm) [-]
  double burial_margin{0.0};     ///< target depth = h (1 + margin): past complete burial [-]
  double packing{0.6};           ///< psi the grain count is set from (the paper's 0.6) [-]
};

/// The matrix's factors as selection keys: type, cohesion, shape, theta, mu_og, seed.
/// Each key holds the accepted values as written ("A", "dry", "cone", "30").
struct StudySelection {
  std::map<std::string, std::vector<std::string>> keys;
  std::map<std::string, std::string> where;  ///< "file:line: " or "--select k=v: " of each key, for messages
};

struct StudySpec {
  std::string source;            ///< the study file
  std::string name{"study"};
  std::string base_scene;        ///< scene file with the DEM settings (relative: to the study file); empty: defaults
  std::vector<unsigned> seeds{1};
  bool measured_failure_mode{false};  ///< failure_mode = "measured": -1 and [strain_rate] on; else Table 7
  std::vector<char> types{'A', 'B', 'C', 'D'};
  std::vector<bool> cohesion{false, true};
  std::vector<double> tip_angles_deg{15, 30, 45, 60, 75};
  std::vector<Shape> shapes{Shape::cone, Shape::square_pyramid, Shape::triangular_prism};
  double shape_friction{0.3};    ///< mu_og of the shape group
  std::vector<double> cone_frictions{0.0, 0.1, 0.5, 0.7};  ///< mu_og of the cone-only group
  StudyScale scale;
  /// [repose_angles_deg] A..D: the φ each type's runs carry (measured sand
  /// piles, say); a type not named keeps Table 1's. Only the model's side
  /// of a comparison uses it: the bed is the type's μ_gg and χ either way.
  std::map<char, double> repose_angles_deg;
  StudySelection select;
};

/// The selection keys, in the order of messages.
inline constexpr const char* kSelectionKeys[] = {"type", "cohesion", "shape", "theta", "mu_og", "seed"};

/// φ [deg] the runs of a type carry: the study's [repose_angles_deg], else Table 1's.
double repose_angle_deg(const StudySpec& spec, char type);

/// Parses a study file; errors name the file, line and key.
bool parse_study(const std::string& text, const std::string& source, StudySpec& out, std::string& error);
bool load_study(const std::string& path, StudySpec& out, std::string& error);

/// Adds one `--select key=v1,v2` (it replaces the file's [select] of that key).
bool add_selection(const std::string& option, StudySelection& select, std::string& error);

/// Every condition of the matrix, grouped by bed (type, cohesion, seed):
/// the shape group (shapes x angles at shape_friction) then the cone group
/// (angles x cone_frictions).
std::vector<StudyCondition> study_matrix(const StudySpec& spec);

/// The matrix's conditions the selection keeps; an empty result is an
/// error naming the selection.
bool select_conditions(const StudySpec& spec, std::vector<StudyCondition>& out, std::string& error);

}  // namespace malt::sim

// Turns collected runs into Eq. 10 verdicts for the paper's two model
// variants: "unmodified" (C' = C, general failure, no Eq. 15: Table 4) and
// "modified" (Table 7: Table 5).
#pragma once
#include <string>
#include <vector>

#include "malt/malt.hpp"
#include "validate/diagnostics.hpp"
#include "validate/regression.hpp"
#include "validate/run_collector.hpp"

namespace malt::validate {

enum class Variant { unmodified, modified };
const char* variant_name(Variant v);

struct RunResult {
  std::string run_id;
  std::string bed_type;
  bool cohesive{false};
  Shape shape{Shape::cone};
  double tip_half_angle_deg{0};
  double interface_friction{0};
  Variant variant{Variant::modified};
  Fit fit;
  bool ok{false};
  std::string message;  ///< why it was rejected, when !ok
  /// What the engine ran instead of Eq. 2/3 ("effects.rolling=epsd2, ..."),
  /// from the header's engine text; "" when it ran the paper's contact law.
  std::string substitutes;
};

/// The substitutes a header's engine text names: what follows
/// "substitutes: " up to the closing parenthesis, "" when there is none
/// ("liggghts (LIGGGHTS-PUBLIC 3.8.0, 2 MPI ranks; substitutes: effects.rolling=epsd2)").
std::string engine_substitutes(const std::string& engine);

/// F_DEM and F_model of a run's usable samples (depth > 0, accepted by the
/// model) for one variant: what Eq. 10 regresses, per run or pooled over a
/// group. `ok` false (with `message`) when the model rejects the header;
/// rejected samples are noted in `diagnostics` when it is given.
struct ForcePairs {
  std::vector<double> depth, dem, model;  ///< [m], [N], [N]
  bool ok{false};
  std::string message;
};
ForcePairs force_pairs(const Run& run, Variant variant, Diagnostics* diagnostics);

/// Both variants for one run. Samples at depth <= 0 are not used (no force
/// is predicted above the surface). Rejections are noted in `diagnostics`.
std::vector<RunResult> validate_run(const Run& run, Diagnostics& diagnostics);

struct Summary {
  Variant variant{Variant::modified};
  std::size_t runs{0};
  double mean_abs_k_minus_1{0};
  double std_abs_k_minus_1{0};  ///< sample standard deviation (n - 1); undefined (0 here) below 2 runs
};
Summary summarize(const std::vector<RunResult>& results, Variant variant);
/// "0.208 ± 0.155 over 56 runs", "0.300 ± n/a over 1 run" (no deviation of
/// one value), or "no runs"; `plus_minus` is "±" or "+-".
std::string summary_text(const Summary& s, const char* plus_minus);

}  // namespace malt::validate

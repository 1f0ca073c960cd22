// `malt-sim import-liggghts`: a scene run by LIGGGHTS (malt-sim-deck, mpirun)
// becomes the same LCM run log and samples.csv as our engine writes, so the
// validator treats both engines alike.
#pragma once
#include <string>

#include "cli/exit_codes.hpp"

namespace malt::sim {

struct ImportOptions {
  std::string scene_path;
  std::string forces_path;  ///< force.dat written by the deck
  std::string out_dir;
  bool out_given{false};    ///< --out was on the command line (an empty one is refused)
  double packing{0};        ///< ψ the LIGGGHTS bed reached (its log prints it) [-]
  double surface{0};        ///< surface height that defines depth 0 [m]
};

/// bad_input for a bad scene, force file or --packing; in_use when another
/// process writes into the output directory; failed if the outputs cannot be written.
ExitCode import_liggghts(const ImportOptions& options);

}  // namespace malt::sim

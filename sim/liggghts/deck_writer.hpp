// The scene as a LIGGGHTS 3.8 (PUBLIC) input deck, to run the same
// penetration experiment in the code the paper used and compare forces and
// speed with our engine. The deck says in its own comments where LIGGGHTS
// cannot do what our engine does (rolling and twisting of Eq. 2, cohesion of
// Eq. 3, the bed's random realisation) and what it does instead.
//
// Files written into `dir` (created if missing):
//   in.penetration  the input script (run: liggghts -in in.penetration, from dir)
//   intruder.stl    the intruder mesh (geometry/intruder_mesh.hpp), apex at
//                   the centre of the box floor; the deck lifts it above the
//                   settled surface when it loads it
// and, when LIGGGHTS runs it, force.dat (see read_liggghts_forces).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace malt::sim {

/// Steps and sizes the deck was written with (also in its comments); the
/// bench and the tests read them from here instead of parsing the script.
struct LiggghtsDeckPlan {
  long settle_chunk_steps{0};  ///< steps between two settle checks
  long settle_min_chunks{0};   ///< the column's fall time, in chunks
  long settle_max_chunks{0};   ///< settle_time_max, in chunks
  long relax_steps{0};
  long penetration_steps{0};
  long sample_every{0};        ///< steps per force sample (sample_dz of travel)
  double box_top{0};           ///< [m]
};

/// Writes in.penetration and intruder.stl into `dir`. Fails (with a reason)
/// for scenes LIGGGHTS cannot represent, e.g. an intruder wider than the box.
bool write_liggghts_deck(const Scene& s, const std::string& dir, std::string& error);
bool write_liggghts_deck(const Scene& s, const std::string& dir, LiggghtsDeckPlan& plan, std::string& error);

/// Reads the force.dat the deck writes: per line "step depth fx fy fz ztip",
/// '#' lines are comments. Gives (depth [m], F_z [N]) pairs, F_z the mean
/// vertical force of the grains on the intruder over the sample window
/// (positive: pushing it up). Errors name the file and line.
bool read_liggghts_forces(const std::string& log_or_dat_path, std::vector<std::array<double, 2>>& depth_force,
                          std::string& error);

}  // namespace malt::sim

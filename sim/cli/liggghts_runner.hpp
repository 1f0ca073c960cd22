// `malt-sim run SCENE --engine liggghts`: the scene's deck run by LIGGGHTS
// under mpirun, watched to its end, with the same outputs as our engine
// (run.lcm, samples.csv, the live LCM stream) and a progress line with ETA
// from LIGGGHTS's own log. docs/simulator.md, "LIGGGHTS: the second engine".
#pragma once
#include <string>
#include <vector>

#include "cli/exit_codes.hpp"
#include "cli/sim_runner.hpp"

namespace malt::sim {

struct LiggghtsRunOptions {
  int ranks{1};                          ///< mpirun -np
  std::string hostfile;                  ///< mpirun --hostfile, "" for none
  std::vector<std::string> mpirun_args;  ///< passed to mpirun as given, before the program
  bool allow_substitutes{false};         ///< run scenes with Eq. 2/3 effects on LIGGGHTS's substitutes
  double poll_s{0.2};                    ///< how often the log and the force file are read [s]
};

/// options.bed_path: our prepared bed, exported as bed.data for the deck to
/// read (liggghts/deck_writer.hpp, LiggghtsBed) instead of its own rain.
/// The run folder holds the deck (in.penetration, intruder.stl), LIGGGHTS's
/// log.liggghts and screen.txt, force.dat, run.lcm, samples.csv and
/// run.json. bad_input for a bad scene or command line and for Eq. 2/3
/// effects without allow_substitutes; failed when mpirun or liggghts is
/// missing, when LIGGGHTS fails, or when its force file stops short of the
/// target depth (the run is then marked failed, "incomplete"); interrupted
/// after SIGINT/SIGTERM (LIGGGHTS stopped; --resume DIR goes on from its
/// newest complete restart file).
ExitCode run_liggghts(const RunnerOptions& options, const LiggghtsRunOptions& liggghts);

}  // namespace malt::sim

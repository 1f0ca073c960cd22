// Exit statuses of malt-sim and malt-sim-deck. Scripts and tests
// (tests/sim/sim_cli.sh) check the numbers, so a value never changes
// meaning; a new kind of ending gets a new value.
#pragma once

namespace malt::sim {

enum class ExitCode : int {
  done = 0,         ///< finished; every output written
  failed = 1,       ///< engine failure (blow-up, NaN) or an output that could not be written;
                    ///< --engine liggghts: mpirun or liggghts missing, LIGGGHTS failed, or its force
                    ///< file stopped short of the target depth (the run is marked incomplete)
                    ///< (the run stops at the first);
                    ///< malt-sim-deck: any failure after its usage line (scene, deck, force file)
  bad_input = 2,    ///< bad command line, scene, checkpoint or bed, an LCM URL that does not
                    ///< open, or a scene too big for this machine (run it with LIGGGHTS)
  interrupted = 3,  ///< SIGINT/SIGTERM (or --stop-after-steps): checkpoint written, resume with --resume;
                    ///< --engine liggghts: LIGGGHTS stopped, the run marked interrupted, no checkpoint yet
  in_use = 4,       ///< the output directory is locked by another process writing into it
};

/// The status to return from main().
constexpr int exit_status(ExitCode code) { return static_cast<int>(code); }

}  // namespace malt::sim

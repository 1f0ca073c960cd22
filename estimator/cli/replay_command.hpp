// `malt replay`: recorded bus or DEM logs through the node core, with a
// report; `malt replay-examples`: example logs that exercise every case.
#pragma once
#include <CLI/CLI.hpp>

namespace malt::cli {
void add_replay_command(CLI::App& app);
void add_replay_examples_command(CLI::App& app);
}  // namespace malt::cli

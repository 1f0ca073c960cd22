// `malt validate` (k and R² of runs from an LCM log or a live LCM URL) and
// `malt synth` (synthetic runs with a known k, to a log or a live URL).
#pragma once
#include <CLI/CLI.hpp>

namespace malt::cli {
void add_validate_command(CLI::App& app);
void add_synth_command(CLI::App& app);
}  // namespace malt::cli

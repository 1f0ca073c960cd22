// `malt predict`: coefficients and the F_p(z) table of a paper condition.
#pragma once
#include <CLI/CLI.hpp>

namespace malt::cli {

/// Registers the subcommand on `app`; it runs when the user selects it.
void add_predict_command(CLI::App& app);

}  // namespace malt::cli

// `malt identify FILE`: the online soil identifier (firmware_lib's
// malt::Identifier, docs/identifier.md) run over a CSV of depth and force.
#pragma once
#include <CLI/CLI.hpp>

namespace malt::cli {

void add_identify_command(CLI::App& app);

}  // namespace malt::cli

// `malt`: the MALT-RT command-line tool. Subcommands live in their own files.
#include <CLI/CLI.hpp>

#include "cli/identify_command.hpp"
#include "cli/predict.hpp"
#include "cli/replay_command.hpp"
#include "cli/validate_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"MALT-RT: penetration resistive force from extended MALT (Iikawa & Katsuragi 2025)"};
  app.require_subcommand(1);
  malt::cli::add_predict_command(app);
  malt::cli::add_validate_command(app);
  malt::cli::add_synth_command(app);
  malt::cli::add_replay_command(app);
  malt::cli::add_replay_examples_command(app);
  malt::cli::add_identify_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}

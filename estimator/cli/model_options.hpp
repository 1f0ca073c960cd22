// `--soil.*`, `--intruder.*`, `--model.*`: one command-line option per model
// input field, named by its key in the node's TOML (fields::input_fields),
// e.g. `--soil.cohesion 800 --intruder.tooth_count 5`. Values are taken as
// written, NaN and Inf included, so that the model's validation refuses
// them with the same message as the node's configuration.
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/number_option.hpp"
#include "fields/input_fields.hpp"

namespace malt::cli {

class ModelOptions {
 public:
  /// Registers one option per field on `cmd`, in `group`.
  void add_to(CLI::App& cmd, const std::string& group);
  /// Sets every given field over soil, intruder and options. False, with
  /// `error` (no prefix), for a value that does not parse or cannot be stored.
  bool apply(Soil& soil, Intruder& intruder, Options& options, std::string& error) const;
  /// Whether the option of this field was given.
  bool given(Field field) const;
  /// The keys of every option given, in the fields' order.
  std::vector<std::string> given_keys() const;
  /// The options of every field, for `excludes`.
  CLI::Option* option(Field field) const;

 private:
  struct Entry {
    const fields::InputField* field{nullptr};
    std::string text;
    CLI::Option* option{nullptr};
  };
  std::vector<Entry> entries_;
};

}  // namespace malt::cli

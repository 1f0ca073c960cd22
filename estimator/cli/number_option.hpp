// Numeric command-line values taken as text and checked here, so that NaN,
// Inf, negative and absurd values get one kind of answer in every command:
//   --rows = 0 is out of range: must be a whole number in [2, 10000]
#pragma once
#include <string>

namespace malt::cli {

/// A number as written: the whole text must parse ("nan" and "inf" do).
bool parse_number(const std::string& text, double& out);

/// The accepted values of one option.
struct NumberRange {
  double lo{0};
  double hi{0};
  bool lo_open{false};  ///< lo itself is refused
  bool whole{false};    ///< integers only
  const char* unit{""}; ///< shown after the range, e.g. " mm"
};

/// Parses `text` for option `name` and checks it against `range`; false with
/// `error` ("--rows = 0 is out of range: must be ...", no prefix) otherwise.
bool checked_number(const std::string& name, const std::string& text, const NumberRange& range, double& out,
                    std::string& error);

}  // namespace malt::cli

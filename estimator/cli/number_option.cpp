#include "cli/number_option.hpp"

#include <cmath>
#include <cstdlib>

#include "fields/input_fields.hpp"

namespace malt::cli {

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

bool checked_number(const std::string& name, const std::string& text, const NumberRange& r, double& out,
                    std::string& error) {
  const std::string range = std::string(r.whole ? "a whole number in " : "in ") + (r.lo_open ? "(" : "[") +
                            fields::number(r.lo, r.lo) + ", " + fields::number(r.hi, r.hi) + "]" + r.unit;
  if (!parse_number(text, out)) {
    error = name + " = \"" + text + "\" must be a number " + range;
    return false;
  }
  const char* what = nullptr;
  if (!std::isfinite(out)) {
    what = status_name(Status::not_finite);
  } else if (!(r.lo_open ? out > r.lo : out >= r.lo) || !(out <= r.hi) || (r.whole && out != std::floor(out))) {
    what = status_name(Status::out_of_range);
  }
  if (what != nullptr) {
    error = name + " = " + text + " is " + what + ": must be " + range;
    return false;
  }
  return true;
}

}  // namespace malt::cli

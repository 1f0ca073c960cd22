// A number as text in at most `digits` significant digits, as short as it
// can be ("0.0286", "800", "1e+07"): for messages that name a value, the
// text a study selection compares, and the LIGGGHTS deck (10 digits).
#pragma once
#include <cstdio>
#include <string>

namespace malt {

inline std::string number_text(double v, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace malt

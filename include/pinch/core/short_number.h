// A number as people read it in messages and help text: %g with a chosen number of significant digits.
#pragma once
#include <cstdio>
#include <string>

namespace pinch::core {

inline std::string short_number(double v, int digits = 6) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace pinch::core

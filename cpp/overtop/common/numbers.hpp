// Constants and number formatting shared by the engine's rooms.
#pragma once

#include <sstream>
#include <string>

namespace overtop {

constexpr double kPi = 3.14159265358979323846;

/// A number as it appears in messages and descriptions: 6 significant digits.
inline std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace overtop

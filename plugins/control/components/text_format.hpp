// Number formatting of the control components' status sentences.
#pragma once

#include <cstdio>
#include <string>

namespace agarre::control {

// `value` with `decimals` digits after the point ("12.35").
inline std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace agarre::control

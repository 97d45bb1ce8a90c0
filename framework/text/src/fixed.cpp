#include "agarre/text/fixed.hpp"

#include <cstdio>

namespace agarre::text {

std::string fixed(double value, int decimals) {
  // Measured first, so that no value (1e308 has 309 digits) is cut by a buffer too small.
  const int size = std::snprintf(nullptr, 0, "%.*f", decimals, value);
  if (size <= 0) return {};
  std::string out(static_cast<std::size_t>(size), '\0');
  std::snprintf(out.data(), out.size() + 1, "%.*f", decimals, value);
  return out;
}

}  // namespace agarre::text

// Time stamp carried by every port value: the cycle that produced it and its time.
#pragma once

#include <cstdint>

namespace agarre {

struct Stamp {
  std::uint64_t cycle = 0;  // executor cycle in which the value was written
  double time_s = 0.0;      // task clock time (wall or simulated) of that cycle, or a sensor's own
                            // acquisition time when it sets one
  bool operator==(const Stamp&) const = default;
};

}  // namespace agarre

// When a test.fault acts: from a cycle, for a number of cycles, each cycle with a seeded
// probability. Separate from the component so that a test can check the schedule alone.
#pragma once

#include <cstdint>
#include <random>

namespace agarre::test {

struct FaultWindow {
  std::uint64_t from_cycle = 0;
  std::uint64_t cycles = 0;  // 0: until the run ends
  double from_s = 0.0;       // and not before this task time
  double probability = 1.0;  // per cycle inside the window
  std::uint64_t seed = 1;
};

class FaultSchedule {
 public:
  explicit FaultSchedule(const FaultWindow& w) : window_(w), draws_(w.seed) {}
  // Whether the fault acts this cycle. Draws once per cycle inside the window, so that a
  // seed gives the same cycles whatever the fault does.
  bool active(std::uint64_t cycle, double time_s) {
    if (cycle < window_.from_cycle || time_s < window_.from_s - 1e-9) return false;
    if (first_ == kNone) first_ = cycle;
    if (window_.cycles > 0 && cycle >= first_ + window_.cycles) return false;
    if (window_.probability >= 1.0) return true;
    return std::uniform_real_distribution<double>(0.0, 1.0)(draws_) < window_.probability;
  }

 private:
  static constexpr std::uint64_t kNone = ~std::uint64_t{0};
  FaultWindow window_;
  std::mt19937_64 draws_;
  std::uint64_t first_ = kNone;  // the first cycle inside the window (from_s may start it late)
};

}  // namespace agarre::test

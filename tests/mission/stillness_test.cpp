// The lift's still spell (agarre/mission/stillness.hpp): a swinging tool never counts as still,
// a resting one does from its second reading, and leaving the goal starts the spell again.
#include <catch2/catch.hpp>

#include <cmath>

#include "agarre/mission/stillness.hpp"

using agarre::mission::StillnessClock;

namespace {
constexpr double kPeriod = 0.04;  // 25 Hz
}

TEST_CASE("a resting tool at its goal is still from its second reading, and the spell grows with time") {
  StillnessClock clock(0.002);
  const Eigen::Vector3d p(0.4, 0.0, 0.3);
  CHECK(clock.update(p, true, 0.00, kPeriod) == 0.0);  // no earlier reading: no speed known
  CHECK(clock.update(p, true, 0.04, kPeriod) == 0.0);  // still from now
  CHECK(clock.update(p + Eigen::Vector3d(0.00005, 0, 0), true, 0.08, kPeriod) == Approx(0.04));  // 1.25 mm/s: still
  CHECK(clock.update(p, true, 0.56, kPeriod) == Approx(0.52));
}

TEST_CASE("a tool swinging about its goal, as on a late pose, is never still while it swings") {
  StillnessClock clock(0.002);
  double longest = 0.0;
  for (int i = 0; i < 50; ++i) {  // 2 s of a 1 Hz swing of 1 mm amplitude: up to 6 mm/s
    const double t = i * kPeriod;
    const Eigen::Vector3d p(0.4, 0.0, 0.3 + 0.001 * std::sin(2 * M_PI * t));
    longest = std::max(longest, clock.update(p, true, t, kPeriod));
  }
  CHECK(longest < 0.1);  // only the turning points, a cycle or two
}

TEST_CASE("leaving the goal, or moving faster than the bound, starts the spell again") {
  StillnessClock clock(0.002);
  const Eigen::Vector3d p(0.4, 0.0, 0.3);
  clock.update(p, true, 0.0, kPeriod);
  CHECK(clock.update(p, true, 0.4, kPeriod) == 0.0);
  CHECK(clock.update(p, true, 0.8, kPeriod) == Approx(0.4));
  CHECK(clock.update(p, false, 0.84, kPeriod) == 0.0);  // away from the goal
  CHECK(clock.update(p, true, 0.88, kPeriod) == 0.0);
  CHECK(clock.update(p + Eigen::Vector3d(0, 0, 0.001), true, 0.92, kPeriod) == 0.0);  // 25 mm/s
  CHECK(clock.update(p + Eigen::Vector3d(0, 0, 0.001), true, 0.96, kPeriod) == 0.0);
  CHECK(clock.update(p + Eigen::Vector3d(0, 0, 0.001), true, 1.00, kPeriod) == Approx(0.04));
  clock.reset();
  CHECK(clock.update(p, true, 1.04, kPeriod) == 0.0);  // a new visit knows no speed yet
}

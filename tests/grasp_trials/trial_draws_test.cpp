// What the grasp trials draw and try (bench/grasp_trials): a draw depends only on its seed,
// object, rank and trial and stays in its ranges; the candidates tried are the best ones and a
// spread of the lower ranks; the perturbed aim moves and turns the grasp line as asked.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <set>

#include "agarre/grasp_trials/trial_draws.hpp"

using namespace agarre::grasp_trials;

TEST_CASE("a trial's draw depends on its seed, object, rank and trial only, within the ranges", "[draws]") {
  const DrawRanges ranges;
  const TrialPerturbation a = draw_perturbation(7, "Bone-1", 2, 1, ranges);
  const TrialPerturbation b = draw_perturbation(7, "Bone-1", 2, 1, ranges);
  CHECK(a.friction == b.friction);
  CHECK(a.lateral_offset_m == b.lateral_offset_m);
  CHECK(a.yaw_error_rad == b.yaw_error_rad);
  std::set<double> frictions;
  double low = 10.0, high = -10.0;
  for (int trial = 0; trial < 200; ++trial) {
    const TrialPerturbation p = draw_perturbation(7, "Bone-1", 2, trial, ranges);
    CHECK(p.friction >= 0.3);
    CHECK(p.friction <= 1.2);
    CHECK(std::abs(p.lateral_offset_m) <= 0.003);
    CHECK(std::abs(p.yaw_error_rad) <= 5.0 * std::numbers::pi / 180.0);
    frictions.insert(p.friction);
    low = std::min(low, p.friction);
    high = std::max(high, p.friction);
  }
  CHECK(frictions.size() == 200);
  CHECK(low < 0.4);  // spread over the range
  CHECK(high > 1.1);
  CHECK(draw_perturbation(8, "Bone-1", 2, 1, ranges).friction != a.friction);
  CHECK(draw_perturbation(7, "Bone-2", 2, 1, ranges).friction != a.friction);
  CHECK(draw_perturbation(7, "Bone-1", 3, 1, ranges).friction != a.friction);
}

TEST_CASE("the candidates tried are the best ones and a spread of the lower ranks", "[draws]") {
  CHECK(ranks_to_try(20, 8, 4) == std::vector<int>{0, 1, 2, 3, 4, 9, 14, 19});
  CHECK(ranks_to_try(6, 8, 4) == std::vector<int>{0, 1, 2, 3, 4, 5});
  CHECK(ranks_to_try(3, 8, 4) == std::vector<int>{0, 1, 2});
  CHECK(ranks_to_try(10, 5, 4) == std::vector<int>{0, 1, 2, 3, 9});
  CHECK(ranks_to_try(10, 3, 0) == std::vector<int>{0, 5, 9});
  CHECK(ranks_to_try(0, 8, 4).empty());
  CHECK(ranks_to_try(1, 8, 4) == std::vector<int>{0});
}

TEST_CASE("the perturbed aim shifts the grasp points across the line and turns it about their midpoint", "[draws]") {
  const Eigen::Vector2d p1(-0.02, 0.0), p2(0.02, 0.0);
  TrialPerturbation shift;
  shift.lateral_offset_m = 0.002;
  const auto [a, b] = perturbed_points(p1, p2, shift);
  CHECK(a.x() == Approx(-0.02));
  CHECK(a.y() == Approx(0.002));
  CHECK(b.y() == Approx(0.002));
  TrialPerturbation turn;
  turn.yaw_error_rad = std::numbers::pi / 2;
  const auto [c, d] = perturbed_points(p1, p2, turn);
  CHECK(c.x() == Approx(0.0).margin(1e-12));
  CHECK(c.y() == Approx(-0.02));
  CHECK(d.y() == Approx(0.02));
}

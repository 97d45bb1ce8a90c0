#include "agarre/grasp_trials/trial_draws.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agarre::grasp_trials {

namespace {

// splitmix64: a fixed, portable sequence (the standard distributions are not the same on every
// standard library).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

struct Stream {
  std::uint64_t state;
  double uniform(double low, double high) {
    state = mix(state);
    return low + (high - low) * static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

}  // namespace

TrialPerturbation draw_perturbation(std::uint64_t seed, const std::string& object, int rank, int trial,
                                    const DrawRanges& ranges) {
  Stream s{mix(mix(mix(seed) ^ fnv1a(object)) ^ static_cast<std::uint64_t>(rank) * 0x10001ULL) ^
           static_cast<std::uint64_t>(trial)};
  TrialPerturbation p;
  p.friction = s.uniform(ranges.friction_min, ranges.friction_max);
  p.lateral_offset_m = s.uniform(-ranges.max_lateral_offset_mm, ranges.max_lateral_offset_mm) / 1000.0;
  p.yaw_error_rad = s.uniform(-ranges.max_yaw_error_deg, ranges.max_yaw_error_deg) * std::numbers::pi / 180.0;
  return p;
}

std::vector<int> ranks_to_try(int available, int wanted, int top) {
  std::vector<int> out;
  if (available <= 0 || wanted <= 0) return out;
  top = std::clamp(top, 0, wanted);
  for (int r = 0; r < std::min(top, available); ++r) out.push_back(r);
  const int rest = wanted - static_cast<int>(out.size());
  const int first = static_cast<int>(out.size()), last = available - 1;
  if (rest <= 0 || first > last) return out;
  if (rest == 1) {
    out.push_back(last);
    return out;
  }
  for (int j = 0; j < rest; ++j) {
    const int r = first + static_cast<int>(std::lround(static_cast<double>(j) * (last - first) / (rest - 1)));
    if (out.empty() || out.back() != r) out.push_back(r);
  }
  return out;
}

}  // namespace agarre::grasp_trials

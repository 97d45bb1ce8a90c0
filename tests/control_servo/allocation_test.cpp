// A control-law step allocates nothing (issue 6: fixed-size Eigen, no allocation per step), even
// when the target changes and L_s and its pseudo-inverse are recomputed. This executable
// replaces malloc to count every heap allocation (operator new and Eigen both go through it).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>

#include "agarre/control/control_law.hpp"
#include "control_scene.hpp"
#include "kinematic_plant.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
}

namespace {
std::atomic<unsigned long> g_allocations{0};
}

extern "C" void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}

using namespace agarre;
using namespace agarre::control;

TEST_CASE("the counter sees allocations (the proof below can fail)") {
  const unsigned long before = g_allocations.load();
  std::vector<int> v(1000);
  v[999] = 1;
  CHECK(v.back() == 1);
  CHECK(g_allocations.load() - before >= 1);
}

TEST_CASE("control-law steps allocate nothing, in four and six d.o.f., with and without a target change") {
  const DofMode dof = GENERATE(DofMode::four, DofMode::six);
  const int points = dof == DofMode::four ? 2 : 6;
  const vision::StereoCalibration calib = testing::sim_calibration();
  ControlLawParams params;
  params.dof = dof;
  params.adaptive_gain = AdaptiveGain{};
  params.limits.max_linear_speed_m_s = 0.1;
  params.limits.max_linear_acceleration_m_s2 = 1.0;
  ControlLaw law(calib, params);
  const ServoTarget target_a = testing::scene_target(calib, calib, points);
  ServoTarget target_b = target_a;
  target_b.points[0].pixels.left.u_px += 1.0;
  testing::KinematicPlant plant(calib, testing::grasp_scene_points(calib), testing::pose_offset(0.02, 0.01, 0.02, 0, 0, 10));
  std::vector<ServoFeatures> frames;
  for (int i = 0; i < 50; ++i) {
    frames.push_back(plant.observe(points));
    plant.apply(law.step(frames.back(), target_a).command, 0.04);
  }
  law.reset();
  const unsigned long before = g_allocations.load();
  int running = 0;
  for (int i = 0; i < 50; ++i) {
    const ServoTarget& target = i % 10 == 0 ? target_b : target_a;  // a target change every 10 steps
    running += law.step(frames[static_cast<std::size_t>(i)], target).status == ServoStatus::running;
  }
  const unsigned long allocations = g_allocations.load() - before;
  CHECK(running > 40);
  CHECK(allocations == 0);
}

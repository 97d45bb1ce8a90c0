// Real-time factor of the simulated world (issue 7 target: at least 10 with rendering; results
// in docs/benchmarks.md): the physics of the scene files alone (the arm with its gripper and the
// floppy disk, sim/scenes/default.xml; the floating gripper, floating.xml), and the physics plus
// one stereo pair of 640x480 images (the scene's multisampling, or 4x or none, the sensor noise of the scene) per 40 ms
// of simulated time (a 25 Hz camera). Each iteration is one 40 ms cycle through the lock-step
// sync, as the sim components drive it. And what a stereo pair costs alone, with its parts
// taken away one by one: the sensor noise, the table's texture, the llvmpipe threads.
// Wall-clock time: llvmpipe renders on its own threads. With LP_NUM_THREADS=0 llvmpipe renders on
// the calling thread, whose CPU time is then the whole cost, even on a loaded machine.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "agarre/sim/sim_world.hpp"

namespace {

using namespace agarre::sim;

constexpr double kCameraPeriodS = 0.04;  // 25 Hz

enum class Variant { as_is, no_noise, no_texture, no_noise_no_texture };

// `solver_iterations` > 0 and `msaa` >= 0 replace the scene's.
Scene scene(const std::string& file, Variant variant, int solver_iterations, int msaa) {
  SceneLoad load = load_scene_file(sim_data_dir() / "scenes" / file);
  if (!load.ok()) return {};
  Scene s = *load.scene;
  if (variant == Variant::no_noise || variant == Variant::no_noise_no_texture) s.stereo_head.noise_sigma = 0.0;
  if (variant == Variant::no_texture || variant == Variant::no_noise_no_texture) s.table.texture = TableTexture::none;
  if (solver_iterations > 0) s.physics.solver_iterations = solver_iterations;
  if (msaa >= 0) s.stereo_head.msaa = msaa;
  return s;
}

// The world of a scene file; null (the benchmark skipped with the reason) when it does not build.
// `llvmpipe_threads` >= 0 overrides the scene's: it takes effect when no renderer is alive (every
// world of the previous benchmark is gone, so the EGL display starts again).
std::unique_ptr<SimWorld> make_world(benchmark::State& state, const std::string& file, bool render,
                                     Variant variant = Variant::as_is, int llvmpipe_threads = -1,
                                     int solver_iterations = 0, int msaa = -1) {
  if (llvmpipe_threads >= 0) setenv("LP_NUM_THREADS", std::to_string(llvmpipe_threads).c_str(), 1);
  const Scene s = scene(file, variant, solver_iterations, msaa);
  if (s.objects.empty()) {
    state.SkipWithError(("cannot read the scene file " + file).c_str());
    return nullptr;
  }
  SimWorld::Built built = SimWorld::build(s, render);
  if (!built.world) {
    state.SkipWithError(built.error.c_str());
    return nullptr;
  }
  built.world->advance(0.2);  // the object settled on the table
  return std::move(built.world);
}

// A slow horizontal circle with a turn about the approach axis: the resolved rate and the
// joint motors work at every step, the gripper passes over the object.
EndEffectorScrew circling(double t) {
  EndEffectorScrew screw;
  screw.linear_m_s = {0.03 * std::cos(t), 0.03 * std::sin(t), 0.0};
  screw.angular_rad_s = {0.0, 0.0, 0.2};
  screw.four_dof = true;
  return screw;
}

void report_real_time_factor(benchmark::State& state, const SimWorld& world) {
  state.counters["real_time_factor"] =
      benchmark::Counter(kCameraPeriodS * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["physics_steps_per_cycle"] = kCameraPeriodS / world.scene().physics.time_step_s;
}

// One 40 ms cycle of physics per iteration, no rendering; the argument: solver iterations (0: the
// scene's).
void BM_Physics(benchmark::State& state, const std::string& file) {
  auto world = make_world(state, file, /*render=*/false, Variant::as_is, -1, static_cast<int>(state.range(0)));
  if (!world) return;
  std::uint64_t cycle = 0;
  double t = world->time_s();
  for (auto _ : state) {
    world->sync(cycle++, t, kCameraPeriodS);
    world->command_screw(circling(t));
    t += kCameraPeriodS;
  }
  report_real_time_factor(state, *world);
  state.counters["solver_iterations"] = world->scene().physics.solver_iterations;
}
BENCHMARK_CAPTURE(BM_Physics, arm_gripper_object, std::string("default.xml"))
    ->ArgName("iterations")
    ->Arg(0)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Physics, floating_gripper_object, std::string("floating.xml"))
    ->ArgName("iterations")
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One 40 ms cycle of physics and one stereo pair per iteration (the 25 Hz camera); the
// arguments: llvmpipe threads, multisampling (-1: the scene's).
void BM_PhysicsAndStereo(benchmark::State& state, const std::string& file) {
  auto world = make_world(state, file, /*render=*/true, Variant::as_is, static_cast<int>(state.range(0)), 0,
                          static_cast<int>(state.range(1)));
  if (!world) return;
  StereoFrame frame;
  // The first frame draws the sensor's noise bank (once per world): not a per-cycle cost.
  if (const std::string why = world->render_stereo(0, false, frame); !why.empty()) state.SkipWithError(why.c_str());
  std::uint64_t cycle = 0;
  double t = world->time_s();
  for (auto _ : state) {
    world->sync(cycle, t, kCameraPeriodS);
    world->command_screw(circling(t));
    if (const std::string why = world->render_stereo(cycle, false, frame); !why.empty()) {
      state.SkipWithError(why.c_str());
      break;
    }
    benchmark::DoNotOptimize(frame.left.data);
    ++cycle;
    t += kCameraPeriodS;
  }
  report_real_time_factor(state, *world);
  state.SetLabel(world->renderer_description().substr(0, world->renderer_description().find(';')));
}
BENCHMARK_CAPTURE(BM_PhysicsAndStereo, arm_gripper_object, std::string("default.xml"))
    ->ArgNames({"lp_threads", "msaa"})
    ->Args({2, -1})
    ->Args({1, -1})
    ->Args({0, -1})
    ->Args({2, 4})
    ->Args({0, 4})
    ->Args({2, 0})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PhysicsAndStereo, floating_gripper_object, std::string("floating.xml"))
    ->ArgNames({"lp_threads", "msaa"})
    ->Args({2, -1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One stereo pair of the default scene per iteration, the world standing still: the rendering
// time per pair as the world renders it (4x MSAA, readback, sensor model), and without the
// sensor noise and/or the textured table. Arguments: the variant (0 as is, 1 no noise, 2 no
// texture, 3 neither); also the depth and the mask; llvmpipe threads; multisampling (-1: the scene's).
void BM_StereoPair(benchmark::State& state) {
  const auto variant = static_cast<Variant>(state.range(0));
  const bool depth_and_mask = state.range(1) != 0;
  auto world = make_world(state, "default.xml", /*render=*/true, variant, static_cast<int>(state.range(2)), 0,
                          static_cast<int>(state.range(3)));
  if (!world) return;
  StereoFrame frame;
  std::uint64_t frame_index = 0;
  if (const std::string why = world->render_stereo(frame_index++, depth_and_mask, frame); !why.empty())
    state.SkipWithError(why.c_str());  // the first frame draws the noise bank
  for (auto _ : state) {
    if (const std::string why = world->render_stereo(frame_index++, depth_and_mask, frame); !why.empty()) {
      state.SkipWithError(why.c_str());
      break;
    }
    benchmark::DoNotOptimize(frame.left.data);
  }
  static const char* const names[] = {"noise + texture", "no noise", "no texture", "no noise, no texture"};
  state.SetLabel(std::string(names[state.range(0)]) + (depth_and_mask ? ", + depth + mask" : "") + ", msaa " +
                 std::to_string(world->scene().stereo_head.msaa));
}
BENCHMARK(BM_StereoPair)
    ->ArgNames({"variant", "depth_mask", "lp_threads", "msaa"})
    ->Args({0, 0, 2, -1})
    ->Args({0, 0, 0, -1})
    ->Args({1, 0, 0, -1})
    ->Args({2, 0, 0, -1})
    ->Args({3, 0, 0, -1})
    ->Args({0, 1, 0, -1})
    ->Args({0, 0, 0, 4})
    ->Args({0, 0, 0, 0})
    ->Args({3, 0, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

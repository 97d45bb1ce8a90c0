// Physics step time and real-time factor of the simulation (sim/physics, issue 7): the arm with
// its gripper holding an object, and the floating gripper, at 1/240 s and 150 solver iterations.
// Issue 24: the same against the object's piece count: a box (1 piece) and two MPEG-7
// silhouettes with thin parts (about 50 and 300 exact convex pieces), each with its exact pieces
// and with the budgeted collision pieces of sim/geometry (collision_pieces.hpp), gripped on the
// table and lifted.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include "agarre/sim/object_body.hpp"
#include "agarre/sim/object_model.hpp"
#include "agarre/sim/physics_world.hpp"
#include "agarre/sim/silhouette.hpp"

namespace {

using namespace agarre::sim;

RigidObjectSpec box_spec() {
  RigidObjectSpec box;
  box.name = "box";
  box.thickness_m = 0.02;
  box.pieces = {ConvexPiece{{{-0.02, -0.015}, {0.02, -0.015}, {0.02, 0.015}, {-0.02, 0.015}}}};
  set_uniform_mass_properties(&box, 700.0);
  return box;
}

enum class Phase { lifting, on_table, lifted };

std::unique_ptr<PhysicsWorld> make(RobotMode mode, RigidObjectSpec object, Phase phase) {
  std::string error;
  auto world = PhysicsWorld::create(PhysicsSettings{}, &error);
  RobotSpec spec;
  spec.urdf_path = AGARRE_SIM_ROBOTS_DIR "/agarre_arm.urdf";
  spec.mode = mode;
  spec.initial_tcp_pose = RobotSpec::tool_down(Eigen::Vector3d(0.5, 0.0, 0.004));
  if (!world->load_robot(spec, &error)) return nullptr;
  object.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  if (world->add_object(object, &error) < 0) return nullptr;
  world->close_gripper(6.0);
  world->step(0.5);  // the object is gripped: contacts are active while measuring
  EndEffectorScrew up;
  up.linear_m_s = Eigen::Vector3d(0.0, 0.0, -0.02);  // -Z_e: lifting
  if (phase == Phase::lifting) world->command_screw(up);
  if (phase == Phase::lifted) {
    world->command_screw(up);
    world->step(1.5);  // 3 cm up, then held still
    world->command_screw(EndEffectorScrew{});
    world->step(0.2);
  }
  return world;
}

void step(benchmark::State& state, RobotMode mode, const RigidObjectSpec& object, Phase phase, double error_m) {
  auto world = make(mode, object, phase);
  if (!world) {
    state.SkipWithError("cannot load the robot or the object");
    return;
  }
  for (auto _ : state) world->step_once();
  const double dt = world->settings().time_step_s;
  state.counters["real_time_factor"] =
      benchmark::Counter(dt * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["pieces"] = static_cast<double>(object.pieces.size());
  state.counters["contact_error_mm"] = error_m * 1e3;
  state.counters["contacts"] = static_cast<double>(world->contacts().size());
  state.counters["held"] = world->gripper_state().object_between == 0 ? 1.0 : 0.0;
  state.counters["object_z_mm"] = world->object_pose(0).translation().z() * 1e3;
}

// A silhouette of the MPEG-7 set as the simulation builds it (7 cm longest side, so that it fits
// the 9 cm opening in any orientation; 12 mm of wood), with its exact pieces or the budgeted ones.
// max_pieces 0: the default budget.
std::optional<ObjectModel> silhouette_object(const std::string& image, int max_pieces) {
  SilhouetteOptions options;
  options.longest_side_m = 0.07;
  const SilhouetteShape traced = load_silhouette(std::filesystem::path(AGARRE_MPEG7_DIR) / image, options);
  if (!traced.shape) return std::nullopt;
  ObjectParameters parameters;
  parameters.name = std::filesystem::path(image).stem().string();
  parameters.thickness_m = 0.012;
  parameters.density_kg_m3 = 700.0;
  if (max_pieces > 0) parameters.collision.max_pieces = max_pieces;
  ObjectLoad load = make_object_model(parameters, *traced.shape);
  return load.model;
}

// The body as the scene would make it, with Bullet's default friction of the box beside it (0.8)
// rather than the object's, so that only the pieces differ between the rows.
RigidObjectSpec spec_of(const ObjectModel& model) {
  RigidObjectSpec spec = body_of(model);
  spec.friction = RigidObjectSpec{}.friction;
  return spec;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static const RigidObjectSpec box = box_spec();
  benchmark::RegisterBenchmark("BM_PhysicsStepArmGripperObject",
                               [](benchmark::State& s) { step(s, RobotMode::arm, box, Phase::lifting, 0.0); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_PhysicsStepFloatingGripperObject",
                               [](benchmark::State& s) { step(s, RobotMode::floating_gripper, box, Phase::lifting, 0.0); })
      ->Unit(benchmark::kMicrosecond);

  // Physics against the piece count (docs/benchmarks.md, "physics RTF against piece count").
  struct Variant {
    std::string name;
    RigidObjectSpec spec;
    double error_m;
  };
  static std::vector<Variant> variants{{"box_1_piece", box, 0.0}};
  for (const char* image : {"octopus-20.png", "beetle-15.png"}) {
    for (const int max_pieces : {100000, 0, 16}) {
      const std::optional<ObjectModel> model = silhouette_object(image, max_pieces);
      if (!model) {
        std::fprintf(stderr, "cannot build the object of %s in %s\n", image, AGARRE_MPEG7_DIR);
        continue;
      }
      variants.push_back({model->name + (max_pieces == 100000 ? "_exact_" : max_pieces == 0 ? "_budgeted_" : "_budget" + std::to_string(max_pieces) + "_") + std::to_string(model->pieces.size()) + "_pieces",
                          spec_of(*model), model->collision_error_m});
    }
  }
  for (const Variant& v : variants) {
    for (const auto& [phase, phase_name] : {std::pair{Phase::on_table, "on_table"}, std::pair{Phase::lifted, "lifted"}}) {
      benchmark::RegisterBenchmark(("BM_PhysicsPieces/" + v.name + "/" + phase_name).c_str(),
                                   [&v, phase = phase](benchmark::State& s) { step(s, RobotMode::arm, v.spec, phase, v.error_m); })
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

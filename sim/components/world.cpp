// sim.world: the simulated world of a scene file, and the task's lock-step clock (docs/sim.md).
//
//   +-------------+
//   |  sim.world  |--> time_s   double [s]
//   +-------------+
// Builds the world in configure() (scene file, variation from the seed, physics, renderer) and
// registers it under `name` for the other sim components. As the clock source of a lockstep
// task (<clock mode="lockstep" source="sim" period="0.04"/>) it gives each cycle its time.
#include <cmath>

#include "agarre/sim/object_file.hpp"
#include "agarre/sim/scene_variation.hpp"
#include "sim_component.hpp"

namespace agarre::sim {

namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

// The bounding circle of an object file about its origin (the area centroid).
double bounding_radius(const std::filesystem::path& file) {
  const ObjectLoad load = load_object_file(file);
  double r = 0.0;
  if (load.model)
    for (const auto& p : load.model->shape.outer) r = std::max(r, p.norm());
  return r;
}

}  // namespace

class World final : public Component, public ClockSource {
 public:
  World() {
    declare_parameter("scene", scene_file_, std::string(),
                      "Scene file (docs/sim.md); empty: the default scene sim/scenes/default.xml");
    declare_parameter("seed", seed_, -1, "Seed of the scene's variation and camera noise; -1: the scene file's")
        .range(-1, std::numeric_limits<int>::max());
    declare_parameter("name", name_, std::string("sim"), "Name the other sim components find this world by");
    declare_parameter("render", render_, true, "Render the stereo head (false: physics only, faster)");
  }
  ~World() override { unregister(); }

  Status configure() override {
    unregister();
    const std::filesystem::path file =
        scene_file_.empty() ? sim_data_dir() / "scenes" / "default.xml" : std::filesystem::path(scene_file_);
    SceneLoad load = load_scene_file(file);
    if (!load.ok()) return Status::refuse("parameter 'scene':\n" + joined(load.errors));
    const std::uint64_t seed = seed_ >= 0 ? static_cast<std::uint64_t>(seed_) : load.scene->seed;
    VariedScene varied = vary_scene(*load.scene, seed, bounding_radius);
    varied.scene.seed = seed;
    for (const auto& note : varied.notes) log(LogLevel::warn, file.string() + ": " + note);
    SimWorld::Built built = SimWorld::build(varied.scene, render_);
    if (!built.world) return Status::refuse(built.error);
    world_ = std::shared_ptr<SimWorld>(std::move(built.world));
    if (!WorldRegistry::instance().add(name_, world_)) {
      world_.reset();
      return Status::refuse("parameter 'name': a sim.world named '" + name_ +
                            "' exists already in this process; give this one another name");
    }
    registered_ = name_;
    if (world_->can_render()) log(LogLevel::info, "renderer: " + world_->renderer_description());
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    if (!world_) return;
    world_->sync(ctx.cycle(), ctx.time_s(), ctx.period_s());
    time_.write() = ctx.time_s();
  }

  double now_s() const override { return world_ ? world_->next_cycle_time_s() : 0.0; }
  const ClockSource* clock_source() const override { return this; }

 private:
  void unregister() {
    if (!registered_.empty()) WorldRegistry::instance().remove(registered_, world_.get());
    registered_.clear();
  }

  Output<double>& time_ = declare_output<double>("time_s", "Simulated time of this cycle [s]");
  std::string scene_file_, name_, registered_;
  int seed_ = -1;
  bool render_ = true;
  std::shared_ptr<SimWorld> world_;
};

}  // namespace agarre::sim

AGARRE_COMPONENT(agarre::sim::World, "sim.world",
                 "The simulated world of a scene file (Bullet physics, rendered stereo head) and the lock-step clock.")


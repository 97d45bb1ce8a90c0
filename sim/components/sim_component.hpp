// What every sim component but sim.world shares: the `world` parameter naming the sim.world of
// the task, the lookup at start(), and the lock-step sync at the start of each step
// (sim_world.hpp "Lock-step").
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "agarre/plugin.hpp"
#include "world_registry.hpp"

namespace agarre::sim {

class SimComponent : public Component {
 public:
  SimComponent() {
    declare_parameter("world", world_name_, std::string("sim"), "Name of the sim.world this component belongs to");
  }

  Status start() override {
    WorldLookup lookup = find_world(world_name_);
    if (!lookup.world) return Status::refuse(lookup.error);
    world_ = std::move(lookup.world);
    return attached();
  }
  void stop() override { world_.reset(); }

 protected:
  // Called once the world is found; refuse here what the world cannot do for this component.
  virtual Status attached() { return Status::success(); }
  // The world at this cycle's time; null before start().
  SimWorld* sync(const StepContext& ctx) {
    if (world_) world_->sync(ctx.cycle(), ctx.time_s(), ctx.period_s());
    return world_.get();
  }
  SimWorld& world() { return *world_; }

 private:
  std::string world_name_;
  std::shared_ptr<SimWorld> world_;
};

// A pose as [x y z qx qy qz qw] (metres; the quaternion of the rotation, ROS order).
inline std::vector<double> pose_vector(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

}  // namespace agarre::sim

// The simulated world of a scene file (issue 7): the physics (table, objects, arm or floating
// gripper), the offscreen renderer of the stereo head on the gripper, and the lock-step clock the
// task runs on. The sim plugin's components are thin views of one SimWorld.
//
// Lock-step (docs/sim.md "Clock"): in cycle n every sim component first calls sync(n, T_n).
// The first call advances the physics from T_{n-1} to T_n with the commands given in cycle n-1;
// later calls in the same cycle do nothing. So sensors in cycle n see the state at T_n and the
// commands of cycle n act over [T_n, T_{n+1}], whatever order the executor steps the
// components in, one thread or many.
//
// Thread-safe: every member function locks the world.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agarre/sim/physics_types.hpp"
#include "agarre/sim/resolved_rate.hpp"
#include "agarre/sim/scene.hpp"
#include "agarre/vision/pixel.hpp"
#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::sim {

// The sim's data folder (objects/, robots/, scenes/): $AGARRE_SIM_DATA_DIR, else the source
// tree's sim/ when it exists, else the installed share/agarre/sim.
std::filesystem::path sim_data_dir();

struct StereoFrame {
  cv::Mat left, right;              // CV_8UC1, with the sensor model applied
  cv::Mat left_depth, right_depth;  // CV_32FC1 metres along the optical axis, when asked for
  cv::Mat left_mask, right_mask;    // CV_8UC1, 255 on the object to grasp, when asked for
};

struct SimObjectInfo {
  std::string name;
  std::filesystem::path file;
  bool distractor = false;
  double thickness_m = 0.0;
  double mass_kg = 0.0;
  double friction = 0.0;
  double min_width_m = 0.0;
  std::vector<Eigen::Vector2d> outline;  // outer ring, object frame (bottom face z = 0)
};

class SimWorld {
 public:
  struct Built {
    std::unique_ptr<SimWorld> world;
    std::string error;  // sentences naming the file, line or setting
  };
  // Builds the world of `scene` (variation already applied: vary_scene()). `render`: create the
  // stereo head's renderer (false for physics-only tests and benchmarks).
  static Built build(const Scene& scene, bool render = true);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // ---- clock ----
  void sync(std::uint64_t cycle, double time_s, double period_s);
  double next_cycle_time_s() const;  // the time the coming cycle will have
  double time_s() const;             // physics time
  // Advances the physics by `duration_s` outside any task (tools, tests).
  void advance(double duration_s);

  // ---- commands (act from the next physics step) ----
  void command_screw(const EndEffectorScrew& screw);
  void open_gripper(double force_n);
  void close_gripper(double force_n);
  void move_gripper_to(double width_m, double force_n);

  // ---- state ----
  const Scene& scene() const { return scene_; }
  const vision::StereoCalibration& calibration() const { return calibration_; }
  const std::filesystem::path& calibration_file() const { return calibration_file_; }
  Eigen::Isometry3d tcp_pose() const;
  Eigen::Matrix<double, 6, 1> tcp_velocity_in_e() const;
  JointState joint_state() const;
  ResolvedRateResult last_resolved_rate() const;
  GripperState gripper_state() const;
  std::vector<ContactPoint> contacts() const;
  int object_count() const;
  const SimObjectInfo& object_info(int object) const;
  Eigen::Isometry3d object_pose(int object) const;
  // world_T_c of a camera: world_T_e (^cT_e)^-1.
  Eigen::Isometry3d camera_pose(vision::CameraSide side) const;
  // The true pixel of a world point on one image (ground truth; may lie off the image).
  std::optional<vision::Pixel> project(const Eigen::Vector3d& point_world, vision::CameraSide side) const;

  // ---- the stereo head ----
  bool can_render() const;
  std::string renderer_description() const;
  // Renders both views of the current state; `frame_index` seeds the noise. Empty string on
  // success, else why not.
  std::string render_stereo(std::uint64_t frame_index, bool depth_and_mask, StereoFrame& out);

 private:
  struct Impl;
  explicit SimWorld(Scene scene);
  Scene scene_;
  vision::StereoCalibration calibration_;
  std::filesystem::path calibration_file_;
  std::unique_ptr<Impl> impl_;
  mutable std::mutex mutex_;
};

}  // namespace agarre::sim

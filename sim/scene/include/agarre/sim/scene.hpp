// The scene file (docs/sim.md "Scene file"): everything a simulated grasp needs besides the task
// — physics settings, the table, the light, the robot (an arm from URDF, or a floating gripper),
// the gripper, the stereo head with its calibration and sensor model, the objects with their
// poses and materials, the random seed and the random variation the seed draws.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace agarre::sim {

struct ScenePhysics {
  double time_step_s = 0.004;  // 250 Hz: 10 steps per 25 Hz camera cycle (docs/sim.md)
  int solver_iterations = 150;
  double gravity_mps2 = 9.81;
};

enum class TableTexture { none, checker, noise };

struct SceneTable {
  Eigen::Vector2d size_m{1.4, 1.0};      // top surface, at z = 0
  Eigen::Vector2d centre_m{0.35, 0.0};   // of the top, in the world (the arm's base is at the origin)
  double thickness_m = 0.04;
  double friction = 0.8;
  double grey = 0.30;  // albedo 0..1
  TableTexture texture = TableTexture::noise;
  double texture_contrast = 0.25;  // 0..1
  double texture_scale_m = 0.03;
};

struct SceneLight {
  // Direction from the scene towards the light (world), normalised when read.
  Eigen::Vector3d direction{-0.3, 0.2, 1.0};
  double intensity = 0.75;
  double ambient = 0.30;
};

enum class SceneRobotMode { arm, floating };

struct SceneRobot {
  SceneRobotMode mode = SceneRobotMode::arm;
  std::filesystem::path urdf;  // arm mode; empty: the built-in sim/robots arm
  Eigen::Vector3d base_xyz_m{0.0, 0.0, 0.0};
  double base_yaw_rad = 0.0;
  // The starting pose of the tool centre point, pointing down (Z_e = -Z_world) and turned by
  // `start_yaw_rad` about the vertical.
  Eigen::Vector3d start_tcp_m{0.45, 0.0, 0.35};
  double start_yaw_rad = 0.0;
};

struct SceneGripper {
  double start_opening_m = 0.09;
  double max_force_n = 6.0;
  double finger_friction = 1.0;
};

struct SceneStereoHead {
  std::filesystem::path calibration;  // empty: the simulated head (sim_stereo_head.xml)
  std::string backend = "auto";       // auto | egl-surfaceless | egl-device | osmesa
  int render_threads = 2;             // llvmpipe threads (LP_NUM_THREADS)
  // Samples per pixel of the grey images. 0 (no anti-aliasing; edges within 0.52 px, 0.19 px on
  // average) costs half of 4 (edges within 0.3 px, 0.1 on average): 8.5 vs 16.3 ms CPU per 40 ms
  // cycle of the default scene (report_render_speed.md).
  int msaa = 0;
  double noise_sigma = 1.0;           // grey levels
  double blur_sigma_px = 0.0;
  double exposure = 1.0;              // gain
  bool depth = false;                 // render depth and the ground-truth mask too
};

struct SceneObject {
  std::filesystem::path file;  // an object file of the library (sim/objects/*.xml)
  std::string name;            // unique in the scene; the file's object name when not given
  Eigen::Vector2d xy_m{0.45, 0.0};
  double yaw_rad = 0.0;
  std::optional<double> friction;  // overrides the object file's
  std::optional<double> mass_kg;   // overrides density * volume
  double grey = 0.85;              // albedo 0..1
  bool distractor = false;         // placed by the variation; not the object to grasp
  int line = 0;                    // where it is declared (messages)
};

// What the seed varies. Every range is "low high"; a zero-width range varies nothing.
struct SceneVariation {
  double position_m = 0.0;  // uniform in a disk of this radius around each object's xy
  double yaw_rad = 0.0;     // uniform in +-yaw_rad around each object's yaw
  int distractors_min = 0;
  int distractors_max = 0;
  std::vector<std::filesystem::path> distractor_files;  // chosen from uniformly
  double distractor_clearance_m = 0.02;                 // gap kept between objects' bounding circles
  Eigen::Vector2d distractor_area_m{0.35, 0.25};        // half sizes of the area around the first object
  Eigen::Vector2d light_intensity{0.0, 0.0};            // added to the light's intensity
  Eigen::Vector2d light_tilt_rad{0.0, 0.0};             // the light direction tilted by this much, random azimuth
  Eigen::Vector2d texture_contrast{0.0, 0.0};           // added to the table's
  Eigen::Vector2d noise_sigma{0.0, 0.0};                // added to the camera noise
  Eigen::Vector2d exposure{1.0, 1.0};                   // multiplies the camera exposure
  Eigen::Vector2d friction_scale{1.0, 1.0};             // multiplies every object's friction
  bool any() const;
};

struct Scene {
  std::string name;
  std::filesystem::path source;  // the file it was read from (empty for a text)
  std::uint64_t seed = 1;
  ScenePhysics physics;
  SceneTable table;
  SceneLight light;
  SceneRobot robot;
  SceneGripper gripper;
  SceneStereoHead stereo_head;
  std::vector<SceneObject> objects;  // the first is the object to grasp
  SceneVariation variation;
  double friction_scale = 1.0;  // multiplies every object's friction (drawn by the variation)
};

struct SceneLoad {
  std::optional<Scene> scene;       // set if and only if there are no errors
  std::vector<std::string> errors;  // "file:line: error: ..."
  bool ok() const { return scene.has_value(); }
};

// Relative paths in the file are relative to the file's folder (`base_dir` for a text).
SceneLoad load_scene_file(const std::filesystem::path& file);
SceneLoad parse_scene(const std::string& text, const std::string& source_name, const std::filesystem::path& base_dir);

}  // namespace agarre::sim

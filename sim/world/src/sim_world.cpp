#include "agarre/sim/sim_world.hpp"

#include <cstdlib>
#include <opencv2/core.hpp>

#include "agarre/control/calibration_choice.hpp"
#include "agarre/sim/object_body.hpp"
#include "agarre/sim/object_file.hpp"
#include "agarre/sim/physics_world.hpp"
#include "agarre/sim/scene_renderer.hpp"
#include "agarre/sim/sensor_model.hpp"
#include "agarre/vision/projection.hpp"
#include "primitive_meshes.hpp"

namespace agarre::sim {

namespace fs = std::filesystem;

fs::path sim_data_dir() {
  if (const char* env = std::getenv("AGARRE_SIM_DATA_DIR"); env && *env) return env;
  std::error_code ec;
  if (fs::is_directory(fs::path(AGARRE_SIM_SOURCE_DIR) / "objects", ec)) return AGARRE_SIM_SOURCE_DIR;
  return AGARRE_SIM_INSTALL_DIR;
}

namespace {

constexpr std::uint16_t kTargetMaskId = 1;  // the object to grasp; distractors 2, 3, ...

Eigen::Isometry3d isometry(const vision::RigidTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = t.rotation();
  out.translation() = t.translation_m();
  return out;
}

Eigen::Isometry3d planar_pose(const Eigen::Vector3d& xyz, double yaw) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = xyz;
  out.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return out;
}

Material table_material(const SceneTable& t) {
  Material m;
  m.albedo = t.grey;
  m.texture.kind = t.texture == TableTexture::none      ? TextureKind::none
                   : t.texture == TableTexture::checker ? TextureKind::checker
                                                        : TextureKind::value_noise;
  m.texture.contrast = t.texture_contrast;
  m.texture.scale_m = t.texture_scale_m;
  m.texture.frame = TextureFrame::world;
  return m;
}

}  // namespace

struct SimWorld::Impl {
  std::unique_ptr<PhysicsWorld> physics;
  std::unique_ptr<SceneRenderer> renderer;
  std::vector<SimObjectInfo> objects;
  std::vector<MeshId> object_meshes;
  std::vector<MeshId> robot_meshes;  // one per robot_shapes() entry, in its order
  vision::CameraConfiguration left_configuration, right_configuration;
  double advanced_to_s = 0.0;
  double next_cycle_s = 0.0;
  std::optional<std::uint64_t> synced_cycle;
  RenderedImage left_render, right_render;
  SensorWorkspace sensor;  // the noise bank and scratch, kept between frames

  std::string add_objects(const Scene& scene) {
    for (const SceneObject& o : scene.objects) {
      ObjectLoad load = load_object_file(o.file);
      const std::string where = scene.source.string() + ":" + std::to_string(o.line);
      if (!load.model) {
        std::string why;
        for (const auto& e : load.errors) why += (why.empty() ? "" : "; ") + e;
        return where + ": error: the object file cannot be used: " + why;
      }
      const ObjectModel& model = *load.model;
      RigidObjectSpec spec = body_of(model);
      if (!o.name.empty()) spec.name = o.name;
      spec.mass_kg = o.mass_kg.value_or(model.mass.mass_kg);
      spec.inertia_about_com_kg_m2 = model.mass.inertia_kg_m2 * (spec.mass_kg / model.mass.mass_kg);
      spec.friction = o.friction.value_or(model.friction) * scene.friction_scale;
      spec.pose = planar_pose({o.xy_m.x(), o.xy_m.y(), 0.0}, o.yaw_rad);
      std::string error;
      if (physics->add_object(spec, &error) < 0) return where + ": error: object '" + spec.name + "': " + error;
      objects.push_back({spec.name, o.file, o.distractor, model.thickness_m, spec.mass_kg, spec.friction,
                         model.min_width_m, model.shape.outer});
      if (renderer) {
        Material material;
        material.albedo = o.grey;
        const auto mask = static_cast<std::uint16_t>(kTargetMaskId + objects.size() - 1);
        MeshAdded added = renderer->add_mesh(model.mesh, material, mask);
        if (!added.ok()) return where + ": error: object '" + spec.name + "' cannot be rendered: " + added.error;
        object_meshes.push_back(*added.id);
      }
    }
    return {};
  }

  std::string add_static_meshes(const Scene& scene) {
    const SceneTable& t = scene.table;
    TriangleMesh table = box_mesh({t.size_m.x(), t.size_m.y(), t.thickness_m});
    MeshAdded added = renderer->add_mesh(table, table_material(t), 0);
    if (!added.ok()) return "the table cannot be rendered: " + added.error;
    if (auto st = renderer->set_pose(*added.id, planar_pose({t.centre_m.x(), t.centre_m.y(), -t.thickness_m / 2}, 0));
        !st.ok())
      return st.error;
    Material robot_material;
    robot_material.albedo = 0.45;
    robot_material.specular = 0.2;
    for (const RobotShape& shape : physics->robot_shapes()) {
      MeshAdded part = renderer->add_mesh(robot_shape_mesh(shape), robot_material, 0);
      if (!part.ok()) return "robot link '" + shape.link + "' cannot be rendered: " + part.error;
      robot_meshes.push_back(*part.id);
    }
    Lighting light;
    light.direction = -scene.light.direction;  // the renderer takes the direction the light travels
    light.intensity = scene.light.intensity;
    light.ambient = scene.light.ambient;
    if (auto st = renderer->set_lighting(light); !st.ok()) return "<light>: " + st.error;
    return {};
  }

  void update_render_poses() {
    for (std::size_t i = 0; i < object_meshes.size(); ++i)
      (void)renderer->set_pose(object_meshes[i], physics->object_pose(static_cast<int>(i)));
    const auto shapes = physics->robot_shapes();
    for (std::size_t i = 0; i < shapes.size() && i < robot_meshes.size(); ++i)
      (void)renderer->set_pose(robot_meshes[i], shapes[i].world_pose);
  }

  Eigen::Isometry3d camera_pose(vision::CameraSide side) const {
    const auto& configuration = side == vision::CameraSide::left ? left_configuration : right_configuration;
    return physics->tcp_pose() * isometry(configuration.end_effector_from_camera());
  }
};

SimWorld::SimWorld(Scene scene) : scene_(std::move(scene)), impl_(std::make_unique<Impl>()) {}
SimWorld::~SimWorld() = default;

SimWorld::Built SimWorld::build(const Scene& scene, bool render) {
  Built out;
  std::unique_ptr<SimWorld> world(new SimWorld(scene));
  Impl& impl = *world->impl_;
  const std::string scene_name = scene.source.empty() ? std::string("the scene") : scene.source.string();

  // The cameras: where the calibration's ^cT_e puts them (docs/calibration.md).
  const std::string calibration = scene.stereo_head.calibration.string();
  auto choice = control::choose_calibration(calibration, /*need_configuration=*/true);
  if (!choice.calibration) {
    out.error = scene_name + ": <stereo_head> calibration: " + choice.error;
    return out;
  }
  world->calibration_ = *choice.calibration;
  world->calibration_file_ = scene.stereo_head.calibration;
  impl.left_configuration = *world->calibration_.left_configuration;
  impl.right_configuration = *world->calibration_.right_configuration;

  PhysicsSettings settings;
  settings.time_step_s = scene.physics.time_step_s;
  settings.solver_iterations = scene.physics.solver_iterations;
  settings.gravity_m_s2 = {0.0, 0.0, -scene.physics.gravity_mps2};
  settings.table_size_m = {scene.table.size_m.x(), scene.table.size_m.y(), scene.table.thickness_m};
  settings.table_centre_m = scene.table.centre_m;
  settings.table_friction = scene.table.friction;
  settings.finger_friction = scene.gripper.finger_friction;
  std::string error;
  impl.physics = PhysicsWorld::create(settings, &error);
  if (!impl.physics) {
    out.error = scene_name + ": <physics>: " + error;
    return out;
  }

  RobotSpec robot;
  robot.mode = scene.robot.mode == SceneRobotMode::arm ? RobotMode::arm : RobotMode::floating_gripper;
  robot.urdf_path = (scene.robot.urdf.empty() ? sim_data_dir() / "robots" / "agarre_arm.urdf" : scene.robot.urdf).string();
  robot.base_pose = planar_pose(scene.robot.base_xyz_m, scene.robot.base_yaw_rad);
  robot.initial_tcp_pose = RobotSpec::tool_down(scene.robot.start_tcp_m, scene.robot.start_yaw_rad);
  robot.initial_opening_m = scene.gripper.start_opening_m;
  if (!impl.physics->load_robot(robot, &error)) {
    out.error = scene_name + ": <robot>: " + error;
    return out;
  }
  impl.physics->open_gripper(scene.gripper.max_force_n);

  if (render) {
    SceneRendererOptions options;
    const auto backend = parse_render_backend(scene.stereo_head.backend);
    options.context.backend = backend.value_or(RenderBackend::automatic);
    options.context.llvmpipe_threads = scene.stereo_head.render_threads;
    options.msaa_samples = scene.stereo_head.msaa;
    auto created = SceneRenderer::create(options);
    if (!created.renderer) {
      out.error = scene_name + ": <stereo_head>: no offscreen renderer: " + created.error;
      return out;
    }
    impl.renderer = std::move(created.renderer);
    if (auto why = impl.add_static_meshes(scene); !why.empty()) {
      out.error = scene_name + ": " + why;
      return out;
    }
  }
  if (auto why = impl.add_objects(scene); !why.empty()) {
    out.error = why;
    return out;
  }
  out.world = std::move(world);
  return out;
}

void SimWorld::sync(std::uint64_t cycle, double time_s, double period_s) {
  std::lock_guard lock(mutex_);
  if (impl_->synced_cycle == cycle) return;
  impl_->synced_cycle = cycle;
  if (time_s > impl_->advanced_to_s) {
    impl_->physics->step(time_s - impl_->advanced_to_s);
    impl_->advanced_to_s = time_s;
  }
  impl_->next_cycle_s = time_s + period_s;
}

double SimWorld::next_cycle_time_s() const {
  std::lock_guard lock(mutex_);
  return impl_->next_cycle_s;
}

double SimWorld::time_s() const {
  std::lock_guard lock(mutex_);
  return impl_->physics->time_s();
}

void SimWorld::advance(double duration_s) {
  std::lock_guard lock(mutex_);
  impl_->physics->step(duration_s);
  impl_->advanced_to_s += duration_s;
  impl_->next_cycle_s = impl_->advanced_to_s;
}

void SimWorld::command_screw(const EndEffectorScrew& screw) {
  std::lock_guard lock(mutex_);
  impl_->physics->command_screw(screw);
}
void SimWorld::open_gripper(double force_n) {
  std::lock_guard lock(mutex_);
  impl_->physics->open_gripper(force_n);
}
void SimWorld::close_gripper(double force_n) {
  std::lock_guard lock(mutex_);
  impl_->physics->close_gripper(force_n);
}
void SimWorld::move_gripper_to(double width_m, double force_n) {
  std::lock_guard lock(mutex_);
  impl_->physics->move_gripper_to(width_m, force_n);
}

Eigen::Isometry3d SimWorld::tcp_pose() const {
  std::lock_guard lock(mutex_);
  return impl_->physics->tcp_pose();
}
Eigen::Matrix<double, 6, 1> SimWorld::tcp_velocity_in_e() const {
  std::lock_guard lock(mutex_);
  return impl_->physics->tcp_velocity_in_e();
}
JointState SimWorld::joint_state() const {
  std::lock_guard lock(mutex_);
  return impl_->physics->joint_state();
}
ResolvedRateResult SimWorld::last_resolved_rate() const {
  std::lock_guard lock(mutex_);
  return impl_->physics->last_resolved_rate();
}
GripperState SimWorld::gripper_state() const {
  std::lock_guard lock(mutex_);
  return impl_->physics->gripper_state();
}
std::vector<ContactPoint> SimWorld::contacts() const {
  std::lock_guard lock(mutex_);
  return impl_->physics->contacts();
}
int SimWorld::object_count() const { return static_cast<int>(impl_->objects.size()); }
const SimObjectInfo& SimWorld::object_info(int object) const { return impl_->objects.at(static_cast<std::size_t>(object)); }
Eigen::Isometry3d SimWorld::object_pose(int object) const {
  std::lock_guard lock(mutex_);
  return impl_->physics->object_pose(object);
}
Eigen::Isometry3d SimWorld::camera_pose(vision::CameraSide side) const {
  std::lock_guard lock(mutex_);
  return impl_->camera_pose(side);
}

std::optional<vision::Pixel> SimWorld::project(const Eigen::Vector3d& point_world, vision::CameraSide side) const {
  const Eigen::Isometry3d camera = camera_pose(side);
  const auto p = vision::project(calibration_.head.camera(side), camera.inverse() * point_world);
  if (!p.has_pixel()) return std::nullopt;
  return p.pixel;
}

bool SimWorld::can_render() const { return impl_->renderer != nullptr; }
std::string SimWorld::renderer_description() const {
  return impl_->renderer ? impl_->renderer->description() : std::string("no renderer");
}

std::string SimWorld::render_stereo(std::uint64_t frame_index, bool depth_and_mask, StereoFrame& out) {
  std::lock_guard lock(mutex_);
  Impl& impl = *impl_;
  if (!impl.renderer) return "this world was built without a renderer";
  impl.update_render_poses();
  RenderCamera left{calibration_.head.left, impl.camera_pose(vision::CameraSide::left)};
  RenderCamera right{calibration_.head.right, impl.camera_pose(vision::CameraSide::right)};
  const RenderRequest request{depth_and_mask, depth_and_mask};
  if (auto st = impl.renderer->render_stereo(left, right, request, impl.left_render, impl.right_render); !st.ok())
    return st.error;
  SensorEffects effects;
  effects.blur_sigma_px = scene_.stereo_head.blur_sigma_px;
  effects.gain = scene_.stereo_head.exposure;
  effects.noise_sigma_grey = scene_.stereo_head.noise_sigma;
  effects.seed = scene_.seed;
  int camera_index = 0;
  for (auto* pair : {&impl.left_render, &impl.right_render}) {
    cv::Mat& grey = camera_index == 0 ? out.left : out.right;
    pair->grey.copyTo(grey);
    if (auto why = apply_sensor_effects(effects, frame_index, camera_index, grey, &impl.sensor); !why.empty())
      return "<stereo_head>: " + why;
    if (depth_and_mask) {
      pair->depth_m.copyTo(camera_index == 0 ? out.left_depth : out.right_depth);
      cv::Mat& mask = camera_index == 0 ? out.left_mask : out.right_mask;
      cv::compare(pair->mask, cv::Scalar(kTargetMaskId), mask, cv::CMP_EQ);
    }
    ++camera_index;
  }
  return {};
}

}  // namespace agarre::sim

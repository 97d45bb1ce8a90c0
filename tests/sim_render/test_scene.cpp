#include "test_scene.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "agarre/vision/calibration_io_xml.hpp"
#include "test_meshes.hpp"

namespace agarre::sim::test {

vision::CameraIntrinsics head_camera(bool left) {
  const auto read = vision::read_stereo_calibration_xml(SIM_RENDER_STEREO_HEAD);
  INFO((read.errors().empty() ? std::string() : read.errors().front()));
  REQUIRE(read.ok());
  return left ? read.model->head.left : read.model->head.right;
}

RenderCamera looking_down(const vision::CameraIntrinsics& intrinsics, const Eigen::Vector3d& position_m) {
  RenderCamera camera;
  camera.intrinsics = intrinsics;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = -Eigen::Vector3d::UnitY();
  r.col(2) = -Eigen::Vector3d::UnitZ();
  camera.world_from_camera.linear() = r;
  camera.world_from_camera.translation() = position_m;
  return camera;
}

RenderCamera left_camera() { return looking_down(head_camera(true), {-0.03, 0.0, kCameraHeightM}); }
RenderCamera right_camera() { return looking_down(head_camera(false), {0.03, 0.0, kCameraHeightM}); }

KnownScene add_known_scene(SceneRenderer& renderer) {
  Lighting flat;
  flat.ambient = 1.0;
  flat.intensity = 0.0;
  REQUIRE(renderer.set_lighting(flat).ok());

  KnownScene scene;
  const MeshAdded table = renderer.add_mesh(plane(0.5), matte(kTableAlbedo), kTableId);
  REQUIRE(table.ok());
  scene.table = *table.id;

  auto add = [&](const TriangleMesh& mesh, std::uint16_t mask_id, const Eigen::Isometry3d& pose) {
    KnownObject object;
    const MeshAdded added = renderer.add_mesh(mesh, matte(kObjectAlbedo), mask_id);
    REQUIRE(added.ok());
    object.id = *added.id;
    object.mask_id = mask_id;
    object.world_from_mesh = pose;
    object.vertices_mesh = vertices(mesh);
    object.centre_depth_m = kCameraHeightM - kObjectThicknessM;
    REQUIRE(renderer.set_pose(object.id, pose).ok());
    return object;
  };
  Eigen::Isometry3d box_pose = Eigen::Isometry3d::Identity();
  box_pose.translate(Eigen::Vector3d(-0.06, 0.03, 0.0)).rotate(Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  scene.box = add(box({0.06, 0.03, kObjectThicknessM}), kBoxId, box_pose);
  Eigen::Isometry3d disk_pose = Eigen::Isometry3d::Identity();
  disk_pose.translate(Eigen::Vector3d(0.03, -0.035, 0.0));
  scene.disk = add(cylinder(0.02, kObjectThicknessM, 64), kDiskId, disk_pose);
  return scene;
}

std::unique_ptr<SceneRenderer> make_renderer(RenderBackend backend, int msaa_samples) {
  SceneRendererOptions options;
  options.context.backend = backend;
  options.msaa_samples = msaa_samples;
  SceneRenderer::Created created = SceneRenderer::create(options);
  INFO(created.error);
  REQUIRE(created.renderer);
  return std::move(created.renderer);
}

}  // namespace agarre::sim::test

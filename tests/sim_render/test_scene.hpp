// The known scene of the renderer's tests: the simulated stereo head (sim_stereo_head.xml) 0.3 m
// above a table (z = 0), looking straight down, over an extruded rectangle and an extruded disk.
// Flat lighting (ambient 1, no directional light) makes every grey level the surface's albedo,
// so an edge is where the image crosses the mean of the two albedos.
#pragma once

#include <memory>
#include <vector>

#include "agarre/sim/scene_renderer.hpp"
#include "agarre/vision/intrinsics.hpp"

namespace agarre::sim::test {

inline constexpr double kCameraHeightM = 0.3;
inline constexpr double kObjectThicknessM = 0.01;
inline constexpr double kTableAlbedo = 0.2;
inline constexpr double kObjectAlbedo = 0.8;
inline constexpr std::uint16_t kTableId = 9;
inline constexpr std::uint16_t kBoxId = 1;
inline constexpr std::uint16_t kDiskId = 2;

// The left and right cameras of plugins/vision/camera/data/sim_stereo_head.xml (REQUIREs the read).
vision::CameraIntrinsics head_camera(bool left);

// A camera at position_m looking down -Z of the world, its X along the world's X (Y along -Y).
RenderCamera looking_down(const vision::CameraIntrinsics& intrinsics, const Eigen::Vector3d& position_m);
// The two cameras of the head, 6 cm apart along X, centred above (x, y) = (0, 0).
RenderCamera left_camera();
RenderCamera right_camera();

struct KnownObject {
  MeshId id;
  std::uint16_t mask_id = 0;
  Eigen::Isometry3d world_from_mesh;
  std::vector<Eigen::Vector3d> vertices_mesh;  // the mesh's vertices in its own frame
  double centre_depth_m = 0.0;                 // depth of the top face below the left camera
};

struct KnownScene {
  MeshId table;
  KnownObject box;   // 6 x 3 x 1 cm, turned 20 degrees, above-left of the image centre
  KnownObject disk;  // radius 2 cm, 1 cm thick, 64 sides, right of the centre and below it
};

KnownScene add_known_scene(SceneRenderer& renderer);

// A plain grey material.
inline Material matte(double albedo) {
  Material m;
  m.albedo = albedo;
  return m;
}

// A renderer of the given backend and multisampling (REQUIREs success).
std::unique_ptr<SceneRenderer> make_renderer(RenderBackend backend = RenderBackend::automatic, int msaa_samples = 4);

}  // namespace agarre::sim::test

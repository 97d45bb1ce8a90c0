// The offscreen renderer of the simulated stereo head (issue 7 "Stereo head", thesis §4.1): a set
// of triangle meshes with poses, materials and ground-truth mask ids, rendered for a pinhole
// camera given by vision::CameraIntrinsics (no distortion) and its pose into
//   - a grey image, CV_8UC1, anti-aliased with msaa_samples (4: edges located to ~0.1 px; 0: a pixel
//     shows the surface at its centre, edges within half a pixel, at half the cost);
//   - optionally depth, CV_32FC1, metres along the optical axis (the camera's Z), 0 where no
//     surface is seen;
//   - optionally a mask, CV_16UC1, the mask id of the mesh seen at each pixel centre (no
//     anti-aliasing), 0 where no surface is seen.
// A stereo pair is two renders with the two cameras; render_stereo binds the context once and draws
// both views before reading either back (llvmpipe's threads rasterise one while the other is set up).
// A world point projects onto the pixel of vision::project() (render_projection.hpp).
//
// Thread safety: every member function may be called from any thread; calls are serialised by
// one mutex per renderer, and each call binds the OpenGL context to the calling thread and
// releases it before returning. Two renderers are independent (two contexts) and give the same
// bytes for the same scene.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "agarre/sim/material.hpp"
#include "agarre/sim/mesh.hpp"
#include "agarre/sim/render_backend.hpp"
#include "agarre/vision/intrinsics.hpp"

namespace agarre::sim {

struct SceneRendererOptions {
  RenderContextOptions context;
  int msaa_samples = 4;   // samples per pixel of the grey image; 0 or 1: no anti-aliasing
  double near_m = 0.005;  // clipping planes along the optical axis: nearer or farther surfaces are not drawn
  double far_m = 20.0;
};

struct MeshId {
  int value = -1;
  friend bool operator==(const MeshId&, const MeshId&) = default;
};

// The outcome of a call that can fail: empty error on success.
struct [[nodiscard]] RenderStatus {
  std::string error;
  bool ok() const { return error.empty(); }
};

struct MeshAdded {
  std::optional<MeshId> id;
  std::string error;
  bool ok() const { return id.has_value(); }
};

struct RenderCamera {
  vision::CameraIntrinsics intrinsics;  // width, height, fx, fy, u0, v0; no distortion
  // Camera frame: X right, Y down, Z forward (the optical axis), as vision::project() assumes.
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
};

struct RenderRequest {
  bool depth = false;
  bool mask = false;
};

// Filled by render(): the matrices are reused from one call to the next when their size does not
// change (no allocation per frame), so clone() what must outlive the next render. depth_m and mask
// are released when not requested.
struct RenderedImage {
  cv::Mat grey;     // CV_8UC1
  cv::Mat depth_m;  // CV_32FC1
  cv::Mat mask;     // CV_16UC1
};

class SceneRenderer final {
 public:
  struct Created {
    std::unique_ptr<SceneRenderer> renderer;
    std::string error;  // when no renderer: names each backend tried and why it failed
  };
  // Creates the OpenGL context (RenderContextOptions::backend) and the shaders; never throws.
  static Created create(const SceneRendererOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The backend in use (never automatic) and a sentence describing the context
  // ("egl-surfaceless: EGL 1.5 (Mesa Project); OpenGL 4.5 (Core Profile) Mesa 22.3.6; llvmpipe ...").
  RenderBackend backend() const;
  const std::string& description() const;

  // Uploads the mesh once (vertex and index buffers); it starts visible at the identity pose.
  // The first mesh of each kind of material (texture kind x highlight or not) compiles that
  // material's shader (a few tens of ms with llvmpipe); set_material may too. render() never does.
  // mask_id is written into the mask where the mesh is seen; 0 is the background's id (a mesh
  // with id 0 hides what is behind it in the mask without being an object).
  // Fails (no id) on an invalid mesh: normals not one per position, indices not a multiple of 3
  // or out of range, non-finite coordinates, invalid material.
  MeshAdded add_mesh(const TriangleMesh& mesh, const Material& material, std::uint16_t mask_id);
  RenderStatus remove_mesh(MeshId id);
  RenderStatus set_pose(MeshId id, const Eigen::Isometry3d& world_from_mesh);
  RenderStatus set_visible(MeshId id, bool visible);
  RenderStatus set_material(MeshId id, const Material& material);
  RenderStatus set_mask_id(MeshId id, std::uint16_t mask_id);
  RenderStatus set_lighting(const Lighting& lighting);
  Lighting lighting() const;
  std::size_t mesh_count() const;

  RenderStatus render(const RenderCamera& camera, const RenderRequest& request, RenderedImage& out);
  RenderStatus render_stereo(const RenderCamera& left, const RenderCamera& right, const RenderRequest& request,
                             RenderedImage& left_out, RenderedImage& right_out);

 private:
  struct Impl;
  explicit SceneRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace agarre::sim

#include "agarre/sim/scene_renderer.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <vector>

#include "agarre/sim/render_projection.hpp"
#include "framebuffers.hpp"
#include "gl_context.hpp"
#include "shaders.hpp"

namespace agarre::sim {
namespace {

using detail::GlContext;
using detail::GlFunctions;

struct MeshRecord {
  GLuint vertex_array = 0;
  GLuint vertices = 0;  // interleaved position, normal (6 floats)
  GLuint indices = 0;
  GLsizei index_count = 0;
  Material material;
  std::uint16_t mask_id = 0;
  Eigen::Isometry3d world_from_mesh = Eigen::Isometry3d::Identity();
  bool visible = true;
};

// Matrices of one mesh for one camera, in float for the shaders.
struct Draw {
  const MeshRecord* mesh = nullptr;
  Eigen::Matrix4f clip_from_mesh;
  Eigen::Matrix4f world_from_mesh;
  Eigen::Matrix4f camera_from_mesh;
};

std::string join(const std::vector<std::string>& sentences) {
  std::string out;
  for (const std::string& s : sentences) out += (out.empty() ? "" : "; ") + s;
  return out;
}

std::string mesh_problem(const TriangleMesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size()) {
    return "the mesh has " + std::to_string(mesh.normals.size()) + " normals for " +
           std::to_string(mesh.positions.size()) + " positions (one normal per position is needed)";
  }
  if (mesh.indices.size() % 3 != 0) {
    return "the mesh has " + std::to_string(mesh.indices.size()) + " indices, not a multiple of 3";
  }
  if (mesh.indices.size() > static_cast<std::size_t>(std::numeric_limits<GLsizei>::max())) return "the mesh has too many indices";
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      return "index " + std::to_string(i) + " of the mesh is " + std::to_string(mesh.indices[i]) + ", beyond its " +
             std::to_string(mesh.positions.size()) + " positions";
    }
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!mesh.positions[i].allFinite() || !mesh.normals[i].allFinite()) {
      return "position or normal " + std::to_string(i) + " of the mesh is not finite";
    }
  }
  return {};
}

void ensure(cv::Mat& image, int height, int width, int type) {
  if (!image.isContinuous()) image.release();  // glReadPixels writes rows back to back
  image.create(height, width, type);
}

void set_transform(const GlFunctions& gl, const detail::TransformUniforms& u, const Draw& d) {
  gl.UniformMatrix4fv(u.clip_from_mesh, 1, GL_FALSE, d.clip_from_mesh.data());
  gl.UniformMatrix4fv(u.world_from_mesh, 1, GL_FALSE, d.world_from_mesh.data());
  gl.UniformMatrix4fv(u.camera_from_mesh, 1, GL_FALSE, d.camera_from_mesh.data());
}

void draw_mesh(const GlFunctions& gl, const MeshRecord& mesh) {
  gl.BindVertexArray(mesh.vertex_array);
  gl.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
}

}  // namespace

struct SceneRenderer::Impl {
  SceneRendererOptions options;
  std::unique_ptr<GlContext> context;
  detail::Programs programs;
  // One set of targets per view of a stereo pair, so that both are drawn before either is read
  // back: llvmpipe's threads rasterise the left view while the right one is set up.
  std::array<detail::Framebuffers, 2> framebuffers;
  GLint max_size_px = 0;
  std::map<int, MeshRecord> meshes;  // ordered by id: the same drawing order every time
  int next_id = 0;
  Lighting lighting;
  std::vector<Draw> draws;  // reused by every render
  mutable std::mutex mutex;  // scene state; taken before the context's own mutex

  RenderStatus draw_view(const GlFunctions& gl, const RenderCamera& camera, const RenderRequest& request,
                         detail::Framebuffers& targets);
  RenderStatus read_view(const GlFunctions& gl, const RenderCamera& camera, const RenderRequest& request,
                         const detail::Framebuffers& targets, RenderedImage& out);
  void set_shading_uniforms(const GlFunctions& gl, const detail::ShadeProgram& s, const Eigen::Vector3d& camera_position);
  void delete_mesh(const GlFunctions& gl, MeshRecord& mesh);
  RenderStatus with_mesh(MeshId id, const std::function<void(MeshRecord&)>& change);
};

SceneRenderer::SceneRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SceneRenderer::Created SceneRenderer::create(const SceneRendererOptions& options) {
  if (!(options.near_m > 0.0 && options.far_m > options.near_m && std::isfinite(options.far_m))) {
    return {nullptr, "the clipping planes need 0 < near_m < far_m (finite), got near_m " + std::to_string(options.near_m) +
                         " and far_m " + std::to_string(options.far_m)};
  }
  GlContext::Created created = GlContext::create(options.context);
  if (!created.context) return {nullptr, created.error};
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->context = std::move(created.context);
  {
    GlContext::Scope scope(*impl->context);
    if (!scope.ok()) return {nullptr, impl->context->description() + ": " + scope.error()};
    const GlFunctions& gl = scope.gl();
    GLint max_samples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &impl->max_size_px);
    if (options.msaa_samples > max_samples) {
      return {nullptr, "msaa_samples is " + std::to_string(options.msaa_samples) + " but the context (" +
                           impl->context->description() + ") supports at most " + std::to_string(max_samples)};
    }
    if (std::string error = detail::build_id_program(gl, impl->programs); !error.empty()) {
      return {nullptr, impl->context->description() + ": " + error};
    }
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.FrontFace(GL_CW);  // the projection mirrors y (render_projection.hpp)
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  }
  return {std::unique_ptr<SceneRenderer>(new SceneRenderer(std::move(impl))), {}};
}

SceneRenderer::~SceneRenderer() {
  const std::lock_guard lock(impl_->mutex);
  GlContext::Scope scope(*impl_->context);
  if (!scope.ok()) return;  // destroying the context frees its objects anyway
  const GlFunctions& gl = scope.gl();
  for (auto& [id, mesh] : impl_->meshes) impl_->delete_mesh(gl, mesh);
  for (detail::Framebuffers& targets : impl_->framebuffers) targets.destroy(gl);
  detail::delete_programs(gl, impl_->programs);
}

RenderBackend SceneRenderer::backend() const { return impl_->context->backend(); }
const std::string& SceneRenderer::description() const { return impl_->context->description(); }

MeshAdded SceneRenderer::add_mesh(const TriangleMesh& mesh, const Material& material, std::uint16_t mask_id) {
  if (std::string problem = mesh_problem(mesh); !problem.empty()) return {std::nullopt, problem};
  if (const auto problems = material.problems(); !problems.empty()) return {std::nullopt, "material: " + join(problems)};
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    interleaved.insert(interleaved.end(), mesh.positions[i].data(), mesh.positions[i].data() + 3);
    interleaved.insert(interleaved.end(), mesh.normals[i].data(), mesh.normals[i].data() + 3);
  }
  const std::lock_guard lock(impl_->mutex);
  GlContext::Scope scope(*impl_->context);
  if (!scope.ok()) return {std::nullopt, scope.error()};
  const GlFunctions& gl = scope.gl();
  if (std::string error = detail::ensure_shade_program(gl, impl_->programs, material); !error.empty()) {
    return {std::nullopt, error};
  }
  MeshRecord record;
  record.material = material;
  record.mask_id = mask_id;
  record.index_count = static_cast<GLsizei>(mesh.indices.size());
  gl.GenVertexArrays(1, &record.vertex_array);
  gl.BindVertexArray(record.vertex_array);
  gl.GenBuffers(1, &record.vertices);
  gl.BindBuffer(GL_ARRAY_BUFFER, record.vertices);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
                GL_STATIC_DRAW);
  gl.GenBuffers(1, &record.indices);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, record.indices);  // recorded in the vertex array
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                mesh.indices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(6 * sizeof(float));
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
  gl.BindVertexArray(0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    impl_->delete_mesh(gl, record);
    return {std::nullopt, "uploading the mesh failed (OpenGL error " + std::to_string(error) + ", out of memory?)"};
  }
  const int id = impl_->next_id++;
  impl_->meshes.emplace(id, record);
  return {MeshId{id}, {}};
}

void SceneRenderer::Impl::delete_mesh(const GlFunctions& gl, MeshRecord& mesh) {
  if (mesh.vertex_array != 0) gl.DeleteVertexArrays(1, &mesh.vertex_array);
  if (mesh.vertices != 0) gl.DeleteBuffers(1, &mesh.vertices);
  if (mesh.indices != 0) gl.DeleteBuffers(1, &mesh.indices);
  mesh.vertex_array = mesh.vertices = mesh.indices = 0;
}

RenderStatus SceneRenderer::remove_mesh(MeshId id) {
  const std::lock_guard lock(impl_->mutex);
  const auto found = impl_->meshes.find(id.value);
  if (found == impl_->meshes.end()) return {"no mesh has id " + std::to_string(id.value)};
  GlContext::Scope scope(*impl_->context);
  if (scope.ok()) impl_->delete_mesh(scope.gl(), found->second);
  impl_->meshes.erase(found);
  return {};
}

RenderStatus SceneRenderer::Impl::with_mesh(MeshId id, const std::function<void(MeshRecord&)>& change) {
  const std::lock_guard lock(mutex);
  const auto found = meshes.find(id.value);
  if (found == meshes.end()) return {"no mesh has id " + std::to_string(id.value)};
  change(found->second);
  return {};
}

RenderStatus SceneRenderer::set_pose(MeshId id, const Eigen::Isometry3d& world_from_mesh) {
  if (!world_from_mesh.matrix().allFinite()) return {"the pose of mesh " + std::to_string(id.value) + " is not finite"};
  return impl_->with_mesh(id, [&](MeshRecord& m) { m.world_from_mesh = world_from_mesh; });
}

RenderStatus SceneRenderer::set_visible(MeshId id, bool visible) {
  return impl_->with_mesh(id, [&](MeshRecord& m) { m.visible = visible; });
}

RenderStatus SceneRenderer::set_material(MeshId id, const Material& material) {
  if (const auto problems = material.problems(); !problems.empty()) return {"material: " + join(problems)};
  const std::lock_guard lock(impl_->mutex);
  const auto found = impl_->meshes.find(id.value);
  if (found == impl_->meshes.end()) return {"no mesh has id " + std::to_string(id.value)};
  GlContext::Scope scope(*impl_->context);
  if (!scope.ok()) return {scope.error()};
  if (std::string error = detail::ensure_shade_program(scope.gl(), impl_->programs, material); !error.empty()) {
    return {error};
  }
  found->second.material = material;
  return {};
}

RenderStatus SceneRenderer::set_mask_id(MeshId id, std::uint16_t mask_id) {
  return impl_->with_mesh(id, [&](MeshRecord& m) { m.mask_id = mask_id; });
}

RenderStatus SceneRenderer::set_lighting(const Lighting& lighting) {
  if (const auto problems = lighting.problems(); !problems.empty()) return {"lighting: " + join(problems)};
  const std::lock_guard lock(impl_->mutex);
  impl_->lighting = lighting;
  return {};
}

Lighting SceneRenderer::lighting() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->lighting;
}

std::size_t SceneRenderer::mesh_count() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->meshes.size();
}

RenderStatus SceneRenderer::render(const RenderCamera& camera, const RenderRequest& request, RenderedImage& out) {
  const std::lock_guard lock(impl_->mutex);
  GlContext::Scope scope(*impl_->context);
  if (!scope.ok()) return {scope.error()};
  const GlFunctions& gl = scope.gl();
  if (RenderStatus status = impl_->draw_view(gl, camera, request, impl_->framebuffers[0]); !status.ok()) return status;
  return impl_->read_view(gl, camera, request, impl_->framebuffers[0], out);
}

RenderStatus SceneRenderer::render_stereo(const RenderCamera& left, const RenderCamera& right,
                                          const RenderRequest& request, RenderedImage& left_out,
                                          RenderedImage& right_out) {
  const std::lock_guard lock(impl_->mutex);
  GlContext::Scope scope(*impl_->context);
  if (!scope.ok()) return {scope.error()};
  const GlFunctions& gl = scope.gl();
  auto& [left_targets, right_targets] = impl_->framebuffers;
  if (RenderStatus st = impl_->draw_view(gl, left, request, left_targets); !st.ok()) return {"left camera: " + st.error};
  if (RenderStatus st = impl_->draw_view(gl, right, request, right_targets); !st.ok()) return {"right camera: " + st.error};
  if (RenderStatus st = impl_->read_view(gl, left, request, left_targets, left_out); !st.ok())
    return {"left camera: " + st.error};
  if (RenderStatus st = impl_->read_view(gl, right, request, right_targets, right_out); !st.ok())
    return {"right camera: " + st.error};
  return {};
}

void SceneRenderer::Impl::set_shading_uniforms(const GlFunctions& gl, const detail::ShadeProgram& s,
                                               const Eigen::Vector3d& camera_position) {
  const Eigen::Vector3f towards = (-lighting.direction.normalized()).cast<float>();
  const Eigen::Vector3f eye = camera_position.cast<float>();
  gl.Uniform3fv(s.light_towards, 1, towards.data());
  gl.Uniform1f(s.light_intensity, static_cast<float>(lighting.intensity));
  gl.Uniform1f(s.ambient, static_cast<float>(lighting.ambient));
  gl.Uniform1f(s.exposure, static_cast<float>(lighting.exposure));
  gl.Uniform3fv(s.camera_position, 1, eye.data());
}

RenderStatus SceneRenderer::Impl::draw_view(const GlFunctions& gl, const RenderCamera& camera,
                                            const RenderRequest& request, detail::Framebuffers& targets) {
  const vision::CameraIntrinsics& k = camera.intrinsics;
  if (const auto problems = k.problems(); !problems.empty()) return {"camera intrinsics: " + join(problems)};
  if (k.width_px > max_size_px || k.height_px > max_size_px) {
    return {"the image of " + std::to_string(k.width_px) + "x" + std::to_string(k.height_px) +
            " pixels exceeds the context's limit of " + std::to_string(max_size_px)};
  }
  if (!camera.world_from_camera.matrix().allFinite()) return {"the camera pose is not finite"};
  const bool ids = request.depth || request.mask;
  const int w = k.width_px;
  const int h = k.height_px;
  if (std::string error = targets.prepare(gl, w, h, options.msaa_samples > 1 ? options.msaa_samples : 0, ids);
      !error.empty()) {
    return {error};
  }

  // Matrices in double, then float: clip_from_mesh = clip_from_camera camera_from_world world_from_mesh.
  const Eigen::Matrix4d clip = clip_from_camera(k, options.near_m, options.far_m);
  const Eigen::Isometry3d camera_from_world = camera.world_from_camera.inverse(Eigen::Isometry);
  draws.clear();
  for (const auto& [id, mesh] : meshes) {
    if (!mesh.visible || mesh.index_count == 0) continue;
    const Eigen::Matrix4d camera_from_mesh = (camera_from_world * mesh.world_from_mesh).matrix();
    draws.push_back({&mesh, (clip * camera_from_mesh).cast<float>(), mesh.world_from_mesh.matrix().cast<float>(),
                     camera_from_mesh.cast<float>()});
  }

  // The grey image: multisampled, then resolved.
  const GLfloat background[4] = {static_cast<GLfloat>(lighting.background), 0.0F, 0.0F, 1.0F};
  const GLfloat far_depth = 1.0F;
  gl.BindFramebuffer(GL_FRAMEBUFFER, targets.shade());
  gl.Viewport(0, 0, w, h);
  gl.ClearBufferfv(GL_COLOR, 0, background);
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  if (programs.noise_texture != 0) {
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, programs.noise_texture);
  }
  int in_use = -1;
  for (const Draw& d : draws) {
    const Material& m = d.mesh->material;
    const int variant = detail::shade_variant(m);
    const detail::ShadeProgram& s = programs.shade[static_cast<std::size_t>(variant)];
    if (variant != in_use) {  // uniforms are per program: the light goes to each one used
      gl.UseProgram(s.program);
      set_shading_uniforms(gl, s, camera.world_from_camera.translation());
      in_use = variant;
    }
    set_transform(gl, s.transform, d);
    gl.Uniform1f(s.albedo, static_cast<float>(m.albedo));
    gl.Uniform1f(s.texture_contrast, static_cast<float>(m.texture.contrast));
    gl.Uniform1f(s.texture_scale, static_cast<float>(m.texture.scale_m));
    const Eigen::Vector2f offset = m.texture.offset_m.cast<float>();
    gl.Uniform2fv(s.texture_offset, 1, offset.data());
    gl.Uniform1i(s.texture_in_mesh, m.texture.frame == TextureFrame::mesh ? 1 : 0);
    gl.Uniform1f(s.specular, static_cast<float>(m.specular));
    gl.Uniform1f(s.shininess, static_cast<float>(m.shininess));
    draw_mesh(gl, *d.mesh);
  }
  if (targets.multisampled()) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, targets.shade());
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, targets.resolved());
    gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }

  // Depth along Z and mask ids: one sample per pixel centre, no blending of ids at edges.
  if (ids) {
    const GLfloat no_depth[4] = {0.0F, 0.0F, 0.0F, 0.0F};
    const GLuint no_id[4] = {0, 0, 0, 0};
    gl.BindFramebuffer(GL_FRAMEBUFFER, targets.ids());
    gl.ClearBufferfv(GL_COLOR, 0, no_depth);
    gl.ClearBufferuiv(GL_COLOR, 1, no_id);
    gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
    gl.UseProgram(programs.id.program);
    for (const Draw& d : draws) {
      set_transform(gl, programs.id.transform, d);
      gl.Uniform1ui(programs.id.mask_id, d.mesh->mask_id);
      draw_mesh(gl, *d.mesh);
    }
  }
  gl.BindVertexArray(0);
  return {};
}

RenderStatus SceneRenderer::Impl::read_view(const GlFunctions& gl, const RenderCamera& camera,
                                            const RenderRequest& request, const detail::Framebuffers& targets,
                                            RenderedImage& out) {
  const int w = camera.intrinsics.width_px;
  const int h = camera.intrinsics.height_px;
  // GL's row j is image row j (render_projection.hpp): read straight into the images.
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, targets.resolved());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  ensure(out.grey, h, w, CV_8UC1);
  gl.ReadPixels(0, 0, w, h, GL_RED, GL_UNSIGNED_BYTE, out.grey.data);
  if (request.depth) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, targets.ids());
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    ensure(out.depth_m, h, w, CV_32FC1);
    gl.ReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, out.depth_m.data);
  } else {
    out.depth_m.release();
  }
  if (request.mask) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, targets.ids());
    gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
    ensure(out.mask, h, w, CV_16UC1);
    gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, out.mask.data);
  } else {
    out.mask.release();
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
    return {"rendering failed with OpenGL error 0x" + [&] {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%x", error);
      return std::string(hex);
    }()};
  }
  return {};
}

}  // namespace agarre::sim

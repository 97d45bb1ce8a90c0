// Rendering time of the simulated stereo head (issue 7, docs/benchmarks.md): one stereo pair of
// 640x480 images of a table and eight extruded disks (~2000 triangles), grey only and grey +
// depth + mask, 4x multisampled or not, with llvmpipe on 0, 1 and 2 threads (LP_NUM_THREADS; 0
// rasterises on the calling thread, whose CPU time is then the whole cost even on a loaded
// machine); the fixed cost of one call (binding and releasing the context, an 8x8 image); the
// sensor model on one image. Wall-clock time: llvmpipe's threads do the work, not the caller.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <opencv2/core.hpp>
#include <string>

#include "agarre/sim/scene_renderer.hpp"
#include "agarre/sim/sensor_model.hpp"
#include "test_meshes.hpp"

namespace {

using namespace agarre::sim;

agarre::vision::CameraIntrinsics head_intrinsics(int width, int height) {
  // The cameras of sim_stereo_head.xml: f = 4 mm, 6 um pixels, principal point at the centre.
  return agarre::vision::CameraIntrinsics::centred(0.004, 6e-6, width, height);
}

RenderCamera looking_down(int width, int height, double x) {
  RenderCamera camera;
  camera.intrinsics = head_intrinsics(width, height);
  camera.world_from_camera.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  camera.world_from_camera.translation() = Eigen::Vector3d(x, 0.0, 0.3);
  return camera;
}

// The table (a 1 m slab with a value-noise texture) and eight disks of 64 sides (252 triangles each).
std::unique_ptr<SceneRenderer> make_scene(benchmark::State& state, int llvmpipe_threads, int msaa_samples = 4) {
  // Every renderer of the previous benchmark is gone, so the EGL display starts again and
  // llvmpipe reads the new LP_NUM_THREADS.
  setenv("LP_NUM_THREADS", std::to_string(llvmpipe_threads).c_str(), 1);
  SceneRendererOptions options;
  options.msaa_samples = msaa_samples;
  SceneRenderer::Created created = SceneRenderer::create(options);
  if (!created.renderer) {
    state.SkipWithError(created.error.c_str());
    return nullptr;
  }
  SceneRenderer& r = *created.renderer;
  Material table;
  table.albedo = 0.5;
  table.texture.kind = TextureKind::value_noise;
  table.texture.contrast = 0.4;
  const MeshAdded slab = r.add_mesh(test::box({1.0, 1.0, 0.02}), table, 100);
  (void)r.set_pose(*slab.id, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.02)));
  std::size_t triangles = 12;
  for (int i = 0; i < 8; ++i) {
    Material object;
    object.albedo = 0.6 + 0.04 * i;
    object.specular = 0.1;
    const MeshAdded disk = r.add_mesh(test::cylinder(0.015 + 0.003 * i, 0.01, 64), object, static_cast<std::uint16_t>(i + 1));
    (void)r.set_pose(*disk.id, Eigen::Isometry3d(Eigen::Translation3d(-0.09 + 0.05 * (i % 4), -0.04 + 0.08 * (i / 4), 0)));
    triangles += 252;
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  return std::move(created.renderer);
}

void BM_StereoPair(benchmark::State& state) {
  const bool ids = state.range(0) != 0;
  auto renderer = make_scene(state, static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  if (!renderer) return;
  const RenderCamera left = looking_down(640, 480, -0.03);
  const RenderCamera right = looking_down(640, 480, 0.03);
  RenderedImage l, r;
  for (auto _ : state) {
    const RenderStatus status = renderer->render_stereo(left, right, {ids, ids}, l, r);
    if (!status.ok()) state.SkipWithError(status.error.c_str());
    benchmark::DoNotOptimize(l.grey.data);
  }
  state.SetLabel(std::string(ids ? "grey+depth+mask" : "grey") + ", LP_NUM_THREADS=" + std::to_string(state.range(1)) +
                 ", msaa " + std::to_string(state.range(2)));
}
BENCHMARK(BM_StereoPair)
    ->ArgNames({"ids", "lp_threads", "msaa"})
    ->Args({0, 0, 4})
    ->Args({1, 0, 4})
    ->Args({0, 1, 4})
    ->Args({1, 1, 4})
    ->Args({0, 2, 4})
    ->Args({1, 2, 4})
    ->Args({0, 0, 0})  // without anti-aliasing: what multisampling costs
    ->Args({0, 2, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The cost of a call that renders (almost) nothing: bind, clear, resolve, read back, release.
void BM_CallOverhead(benchmark::State& state) {
  auto renderer = make_scene(state, 2);
  if (!renderer) return;
  const RenderCamera camera = looking_down(8, 8, 0.0);
  RenderCamera empty = camera;
  empty.world_from_camera.linear() = Eigen::Matrix3d::Identity();  // looking up: nothing in view
  RenderedImage image;
  for (auto _ : state) {
    (void)renderer->render(empty, {}, image);
    benchmark::DoNotOptimize(image.grey.data);
  }
}
BENCHMARK(BM_CallOverhead)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SensorEffects(benchmark::State& state) {
  cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(120));
  SensorWorkspace work;  // the noise bank is drawn in the first iteration
  SensorEffects effects;
  effects.noise_sigma_grey = 2.0;
  effects.blur_sigma_px = state.range(0) != 0 ? 0.8 : 0.0;
  std::uint64_t frame = 0;
  for (auto _ : state) {
    (void)apply_sensor_effects(effects, frame++, 0, grey, &work);
    benchmark::DoNotOptimize(grey.data);
  }
  state.SetLabel(effects.blur_sigma_px > 0 ? "noise + blur" : "noise");
}
BENCHMARK(BM_SensorEffects)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

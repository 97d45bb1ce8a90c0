// Context creation with each backend that exists on this machine, the report of which one is in
// use, and the sentence returned when none works.
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "test_scene.hpp"

namespace agarre::sim::test {
namespace {

bool library_missing(const std::string& error) { return error.find("cannot load") != std::string::npos; }

}  // namespace

TEST_CASE("backend names round-trip") {
  for (const RenderBackend b : {RenderBackend::automatic, RenderBackend::egl_surfaceless, RenderBackend::egl_device,
                                RenderBackend::osmesa}) {
    CHECK(parse_render_backend(to_string(b)) == b);
  }
  CHECK_FALSE(parse_render_backend("glx").has_value());
}

TEST_CASE("each installed backend gives a context that renders the known scene alike") {
  // The reference: whatever "auto" picks (egl-surfaceless on this machine).
  auto reference = make_renderer();
  CHECK(reference->backend() != RenderBackend::automatic);
  add_known_scene(*reference);
  RenderedImage expected;
  REQUIRE(reference->render(left_camera(), {true, true}, expected).ok());

  for (const RenderBackend backend : {RenderBackend::egl_surfaceless, RenderBackend::egl_device, RenderBackend::osmesa}) {
    {
      INFO("backend " << to_string(backend));
      SceneRendererOptions options;
      options.context.backend = backend;
      SceneRenderer::Created created = SceneRenderer::create(options);
      if (!created.renderer && library_missing(created.error)) {
        WARN("skipped: " << to_string(backend) << " is not installed here: " << created.error);
        continue;
      }
      INFO(created.error);
      REQUIRE(created.renderer);
      CHECK(created.renderer->backend() == backend);
      CHECK(created.renderer->description().rfind(to_string(backend), 0) == 0);
      add_known_scene(*created.renderer);
      RenderedImage image;
      REQUIRE(created.renderer->render(left_camera(), {true, true}, image).ok());
      // Every backend here is llvmpipe; another rasteriser may round an edge sample differently.
      CHECK(cv::norm(image.grey, expected.grey, cv::NORM_INF) <= 1.0);
      CHECK(cv::countNonZero(image.mask != expected.mask) < 50);
    }
  }
}

TEST_CASE("with no usable library, creation fails with a sentence naming each backend tried") {
  SceneRendererOptions options;
  options.context.egl_library = "libagarre-no-such-egl.so.1";
  options.context.osmesa_library = "libagarre-no-such-osmesa.so.8";
  const SceneRenderer::Created created = SceneRenderer::create(options);
  REQUIRE_FALSE(created.renderer);
  INFO(created.error);
  CHECK(created.error.find("no offscreen OpenGL 3.3 context could be created") != std::string::npos);
  CHECK(created.error.find("egl-surfaceless: cannot load libagarre-no-such-egl.so.1") != std::string::npos);
  CHECK(created.error.find("egl-device: cannot load libagarre-no-such-egl.so.1") != std::string::npos);
  CHECK(created.error.find("osmesa: cannot load libOSMesa") != std::string::npos);
  CHECK(created.error.find("libagarre-no-such-osmesa.so.8") != std::string::npos);

  options = {};
  options.msaa_samples = 1000;
  const SceneRenderer::Created too_many = SceneRenderer::create(options);
  CHECK_FALSE(too_many.renderer);
  CHECK(too_many.error.find("msaa_samples is 1000") != std::string::npos);

  options = {};
  options.near_m = 0.0;
  CHECK(SceneRenderer::create(options).error.find("near_m") != std::string::npos);
}

}  // namespace agarre::sim::test

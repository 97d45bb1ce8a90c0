// The scene renderer: determinism, threads, shading and winding, meshes behind the camera and
// bad input.
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>
#include <thread>

#include "test_meshes.hpp"
#include "test_scene.hpp"

namespace agarre::sim::test {
namespace {

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

bool same_images(const RenderedImage& a, const RenderedImage& b) {
  return same_bytes(a.grey, b.grey) && same_bytes(a.depth_m, b.depth_m) && same_bytes(a.mask, b.mask);
}

// A textured, lit scene, so that determinism covers the shading and the noise texture.
void add_textured_scene(SceneRenderer& renderer) {
  const KnownScene scene = add_known_scene(renderer);
  REQUIRE(renderer.set_lighting(Lighting{}).ok());
  Material table = matte(0.6);
  table.texture.kind = TextureKind::value_noise;
  table.texture.contrast = 0.7;
  table.texture.scale_m = 0.01;
  REQUIRE(renderer.set_material(scene.table, table).ok());
  Material box = matte(0.7);
  box.texture.kind = TextureKind::checker;
  box.texture.frame = TextureFrame::mesh;
  box.specular = 0.3;
  REQUIRE(renderer.set_material(scene.box.id, box).ok());
}

}  // namespace

TEST_CASE("rendering is deterministic: twice, and with two renderers, the same bytes") {
  auto first = make_renderer();
  auto second = make_renderer();
  add_textured_scene(*first);
  add_textured_scene(*second);
  RenderedImage a_left, a_right, b_left, b_right, c_left, c_right;
  REQUIRE(first->render_stereo(left_camera(), right_camera(), {true, true}, a_left, a_right).ok());
  REQUIRE(first->render_stereo(left_camera(), right_camera(), {true, true}, b_left, b_right).ok());
  REQUIRE(second->render_stereo(left_camera(), right_camera(), {true, true}, c_left, c_right).ok());
  CHECK(same_images(a_left, b_left));
  CHECK(same_images(a_right, b_right));
  CHECK(same_images(a_left, c_left));
  CHECK(same_images(a_right, c_right));
  CHECK_FALSE(same_bytes(a_left.grey, a_right.grey));  // two different viewpoints
}

TEST_CASE("a renderer may be used from several threads, one after the other or at once") {
  auto renderer = make_renderer();
  add_textured_scene(*renderer);
  RenderedImage reference;
  REQUIRE(renderer->render(left_camera(), {true, true}, reference).ok());

  // Catch2's assertions are not thread-safe (two threads checking at once corrupt its string
  // streams, seen under ASan): the threads only render and count, the main thread checks.
  const RenderCamera camera = left_camera();
  RenderedImage from_thread;
  bool thread_ok = false;
  std::thread([&] { thread_ok = renderer->render(camera, {true, true}, from_thread).ok(); }).join();
  CHECK(thread_ok);
  CHECK(same_images(reference, from_thread));

  RenderedImage a, b;
  int a_ok = 0, b_ok = 0;
  std::thread first([&] {
    for (int i = 0; i < 3; ++i) a_ok += renderer->render(camera, {true, true}, a).ok();
  });
  std::thread second([&] {
    for (int i = 0; i < 3; ++i) b_ok += renderer->render(camera, {true, true}, b).ok();
  });
  first.join();
  second.join();
  CHECK(a_ok == 3);
  CHECK(b_ok == 3);
  CHECK(same_images(reference, a));
  CHECK(same_images(reference, b));
}

TEST_CASE("Lambertian shading: a plane lit from straight above has grey albedo * (ambient + intensity)") {
  auto renderer = make_renderer();
  const MeshAdded table = renderer->add_mesh(plane(1.0), matte(0.5), 1);
  REQUIRE(table.ok());
  Lighting light;
  light.direction = {0, 0, -1};
  light.intensity = 0.8;
  light.ambient = 0.2;
  REQUIRE(renderer->set_lighting(light).ok());
  RenderedImage image;
  REQUIRE(renderer->render(left_camera(), {}, image).ok());
  // Also proves the winding: a plane taken for its back would get the ambient term only.
  CHECK(image.grey.at<std::uint8_t>(240, 320) == 128);  // 0.5 * 1.0 * 255 = 127.5

  light.direction = Eigen::Vector3d(1, 0, -1);  // 45 degrees: cos = 0.707
  light.exposure = 1.5;
  REQUIRE(renderer->set_lighting(light).ok());
  REQUIRE(renderer->render(left_camera(), {}, image).ok());
  CHECK(image.grey.at<std::uint8_t>(240, 320) == Approx(1.5 * 0.5 * (0.2 + 0.8 * std::sqrt(0.5)) * 255).margin(1));

  // Seen from below (a camera under the plane looking up), the plane is lit alike (two-sided).
  RenderCamera below = left_camera();
  below.world_from_camera = Eigen::Translation3d(0, 0, -0.3);  // identity rotation: Z (optical axis) up
  light.direction = {0, 0, 1};
  light.exposure = 1.0;
  REQUIRE(renderer->set_lighting(light).ok());
  REQUIRE(renderer->render(below, {}, image).ok());
  CHECK(image.grey.at<std::uint8_t>(240, 320) == 128);
}

TEST_CASE("a checker texture has the given contrast and square size") {
  auto renderer = make_renderer();
  Material material = matte(0.8);
  material.texture.kind = TextureKind::checker;
  material.texture.contrast = 0.5;
  material.texture.scale_m = 0.05;
  material.texture.offset_m = {0.025, 0.025};  // a square centred under the camera
  REQUIRE(renderer->add_mesh(plane(1.0), material, 1).ok());
  Lighting flat;
  flat.ambient = 1.0;
  flat.intensity = 0.0;
  REQUIRE(renderer->set_lighting(flat).ok());
  RenderedImage image;
  REQUIRE(renderer->render(looking_down(head_camera(true), {0, 0, 0.3}), {}, image).ok());
  // 5 cm at 0.3 m with fx = 666.7 px: squares of 111 px, one centred on (319.5, 239.5).
  const int centre = image.grey.at<std::uint8_t>(240, 320);
  const int next = image.grey.at<std::uint8_t>(240, 320 + 111);
  CHECK(std::max(centre, next) == 204);                      // 0.8 * 255
  CHECK(std::min(centre, next) == Approx(102).margin(1));   // 0.8 * (1 - 0.5) * 255
}

TEST_CASE("the baked value-noise texture shows the pattern at the given contrast and scale") {
  auto renderer = make_renderer();
  Material material = matte(0.8);
  material.texture.kind = TextureKind::value_noise;
  material.texture.contrast = 0.6;
  material.texture.scale_m = 0.02;
  material.texture.offset_m = {0.3, -0.1};
  REQUIRE(renderer->add_mesh(plane(3.0), material, 1).ok());
  Lighting flat;
  flat.ambient = 1.0;
  flat.intensity = 0.0;
  REQUIRE(renderer->set_lighting(flat).ok());
  // Near and far: the texture is magnified at 0.3 m (44 px per cell) and minified at 5 m
  // (2.7 px per cell); both point-sample it, as the procedural shader did.
  for (const double height : {0.3, 5.0}) {
    const RenderCamera camera = looking_down(head_camera(true), {0.01, 0.02, height});
    RenderedImage image;
    REQUIRE(renderer->render(camera, {}, image).ok());
    double worst = 0.0, sum = 0.0;
    int count = 0, lowest = 255, highest = 0;
    for (int v = 4; v < 480; v += 7) {
      for (int u = 4; u < 640; u += 7) {
        // The pixel centre's point on the plane z = 0 (camera X along world X, Y along -Y).
        const auto& k = camera.intrinsics;
        const Eigen::Vector2d xy(0.01 + height * (u - k.u0_px) / k.fx_px(), 0.02 - height * (v - k.v0_px) / k.fy_px());
        const double expected = 255.0 * 0.8 * (1.0 - 0.6 * (1.0 - texture_pattern(material.texture, xy)));
        const int got = image.grey.at<std::uint8_t>(v, u);
        worst = std::max(worst, std::abs(got - expected));
        sum += std::abs(got - expected);
        lowest = std::min(lowest, got);
        highest = std::max(highest, got);
        ++count;
      }
    }
    INFO("height " << height << " m: worst " << worst << ", mean " << sum / count << " grey levels, range " << lowest
                   << ".." << highest);
    // The nearest of 32 texels per cell: the pattern's slope times 1/64 cell, here with a swing of
    // 122 grey levels (contrast 0.6, albedo 0.8); the default table's swing is 19.
    CHECK(worst < 4.0);
    CHECK(sum / count < 1.0);
    // The contrast: the pattern's extremes (~0.1 and ~0.9 for two octaves) reach 0.46 and 0.76 of the albedo.
    CHECK(highest > 0.8 * 255 * 0.9);
    CHECK(lowest < 0.8 * 255 * 0.55);
  }
}

TEST_CASE("meshes behind the camera or across its plane are clipped, not a crash") {
  auto renderer = make_renderer();
  const KnownScene scene = add_known_scene(*renderer);
  const MeshAdded behind = renderer->add_mesh(box({0.1, 0.1, 0.05}), matte(1.0), 40);
  const MeshAdded across = renderer->add_mesh(box({0.02, 0.02, 0.2}), matte(1.0), 41);
  REQUIRE(behind.ok());
  REQUIRE(across.ok());
  const RenderCamera camera = left_camera();
  REQUIRE(renderer->set_pose(*behind.id, Eigen::Isometry3d(Eigen::Translation3d(-0.03, 0, 0.4))).ok());
  // From z = 0.2 to 0.4, across the camera's plane (z = 0.3): the part below it is seen.
  REQUIRE(renderer->set_pose(*across.id, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0, 0.2))).ok());
  RenderedImage image;
  REQUIRE(renderer->render(camera, {true, true}, image).ok());
  CHECK(cv::countNonZero(image.mask == 40) == 0);
  CHECK(cv::countNonZero(image.mask == 41) > 0);
  CHECK(cv::countNonZero(image.mask == kBoxId) > 0);
  double min_depth = 0;
  cv::minMaxLoc(image.depth_m, &min_depth);
  CHECK(min_depth >= 0.0);

  // A camera inside a box sees its inside faces (two-sided) and nothing breaks.
  REQUIRE(renderer->set_pose(*behind.id, Eigen::Isometry3d(Eigen::Translation3d(-0.03, 0, 0.28))).ok());
  REQUIRE(renderer->render(camera, {true, true}, image).ok());
  CHECK(cv::countNonZero(image.mask == 40) == static_cast<int>(image.mask.total()));
  (void)scene;
}

TEST_CASE("bad meshes, materials, poses and cameras are refused with a sentence") {
  auto renderer = make_renderer();
  TriangleMesh mesh = box({0.1, 0.1, 0.1});
  mesh.indices.push_back(0);
  CHECK(renderer->add_mesh(mesh, Material{}, 1).error.find("not a multiple of 3") != std::string::npos);
  mesh.indices.push_back(1);
  mesh.indices.push_back(1000);
  CHECK(renderer->add_mesh(mesh, Material{}, 1).error.find("beyond its 24 positions") != std::string::npos);
  mesh = box({0.1, 0.1, 0.1});
  mesh.normals.pop_back();
  CHECK(renderer->add_mesh(mesh, Material{}, 1).error.find("one normal per position") != std::string::npos);
  mesh = box({0.1, 0.1, 0.1});
  mesh.positions[3].x() = std::numeric_limits<float>::quiet_NaN();
  CHECK(renderer->add_mesh(mesh, Material{}, 1).error.find("not finite") != std::string::npos);
  CHECK(renderer->add_mesh(box({0.1, 0.1, 0.1}), matte(1.5), 1).error.find("albedo must be in [0, 1], got 1.5") !=
        std::string::npos);
  CHECK(renderer->mesh_count() == 0);

  // An empty mesh is valid and draws nothing.
  const MeshAdded empty = renderer->add_mesh(TriangleMesh{}, Material{}, 1);
  REQUIRE(empty.ok());
  CHECK(renderer->set_pose(MeshId{99}, Eigen::Isometry3d::Identity()).error == "no mesh has id 99");
  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation().x() = std::numeric_limits<double>::infinity();
  CHECK_FALSE(renderer->set_pose(*empty.id, nan_pose).ok());
  Lighting light;
  light.direction.setZero();
  CHECK(renderer->set_lighting(light).error.find("direction") != std::string::npos);

  RenderCamera camera = left_camera();
  camera.intrinsics.width_px = 0;
  RenderedImage image;
  CHECK(renderer->render(camera, {}, image).error.find("camera intrinsics") != std::string::npos);
  camera = left_camera();
  camera.intrinsics.width_px = 100000;
  CHECK(renderer->render(camera, {}, image).error.find("exceeds") != std::string::npos);
  CHECK(renderer->remove_mesh(*empty.id).ok());
  CHECK_FALSE(renderer->remove_mesh(*empty.id).ok());
  // Still usable after all that.
  CHECK(renderer->render(left_camera(), {}, image).ok());
  CHECK(image.grey.size() == cv::Size(640, 480));
}

}  // namespace agarre::sim::test

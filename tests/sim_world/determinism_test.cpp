// Determinism (issue 7): the same scene and seed give the same images and trajectory, bit for
// bit, with the arm moving, the gripper closing and the stereo head rendering along the way; a
// different seed gives a different variation and different camera noise.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <vector>

#include "world_fixture.hpp"

namespace agarre::sim::test {
namespace {

std::string scene_xml() {
  return R"(<?xml version="1.0"?>
<scene version="1" name="determinism test" seed="11">
  <physics time_step_s="0.004" solver_iterations="60"/>
  <robot mode="arm" start_tcp_m="0.45 0 0.25"/>
  <stereo_head noise_sigma="2"/>
  <object file=")" + object_file("floppy_disk") + R"(" x_m="0.45" y_m="0.05"/>
  <variation position_m="0.02" yaw_rad="0.5" distractors="1 2" light_intensity="-0.1 0.1" noise_sigma="0 1">
    <distractor file=")" + object_file("disk_40") + R"("/>
    <distractor file=")" + object_file("l_shape") + R"("/>
  </variation>
</scene>)";
}

struct Run {
  std::vector<double> trajectory;  // per cycle: tcp pose, joints, gripper width, every object's pose
  std::vector<cv::Mat> images;     // left and right of every rendered frame
  int objects = 0;
};

void append(std::vector<double>& out, const Eigen::Isometry3d& pose) {
  out.insert(out.end(), pose.matrix().data(), pose.matrix().data() + 16);
}

// 2 s at 25 Hz through the lock-step sync: descend and turn, then close the gripper; a stereo
// pair every fifth cycle.
Run run(const Scene& scene, std::uint64_t seed) {
  auto world = build_world(scene, seed);
  Run out;
  out.objects = world->object_count();
  StereoFrame frame;
  constexpr double period = 0.04;
  for (std::uint64_t cycle = 0; cycle < 50; ++cycle) {
    const double t = static_cast<double>(cycle) * period;
    world->sync(cycle, t, period);
    EndEffectorScrew screw;
    screw.linear_m_s = {0.02 * std::sin(3.0 * t), 0.01, t < 1.2 ? 0.05 : 0.0};
    screw.angular_rad_s = {0.0, 0.0, 0.3};
    screw.four_dof = true;
    world->command_screw(screw);
    if (cycle == 30) world->close_gripper(5.0);
    append(out.trajectory, world->tcp_pose());
    const JointState joints = world->joint_state();
    out.trajectory.insert(out.trajectory.end(), joints.position.data(), joints.position.data() + joints.position.size());
    out.trajectory.push_back(world->gripper_state().width_m);
    for (int i = 0; i < world->object_count(); ++i) append(out.trajectory, world->object_pose(i));
    if (cycle % 5 == 0) {
      REQUIRE(world->render_stereo(cycle, false, frame).empty());
      out.images.push_back(frame.left.clone());
      out.images.push_back(frame.right.clone());
    }
  }
  return out;
}

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("the same scene and seed give bit-identical images and trajectories, another seed does not",
          "[determinism]") {
  const Scene scene = scene_from_text(scene_xml());
  const Run a = run(scene, 11);
  const Run b = run(scene, 11);
  REQUIRE(a.images.size() == 20);
  CHECK(a.objects >= 2);  // the floppy disk and at least one distractor
  CHECK(same_bits(a.trajectory, b.trajectory));
  REQUIRE(a.images.size() == b.images.size());
  int identical = 0;
  for (std::size_t i = 0; i < a.images.size(); ++i) identical += same_bytes(a.images[i], b.images[i]) ? 1 : 0;
  CHECK(identical == static_cast<int>(a.images.size()));

  // The trajectory is not trivially constant: the arm moved and the gripper closed.
  CHECK(a.trajectory.front() != a.trajectory[a.trajectory.size() / 2]);

  const Run c = run(scene, 12);
  CHECK_FALSE(same_bits(a.trajectory, c.trajectory));  // other object placement
  int differing = 0;
  for (std::size_t i = 0; i < a.images.size() && i < c.images.size(); ++i)
    differing += same_bytes(a.images[i], c.images[i]) ? 0 : 1;
  CHECK(differing == static_cast<int>(a.images.size()));
}

TEST_CASE("camera noise depends on the seed, the frame and the camera", "[determinism]") {
  // No variation at all: two seeds build the same physics and the same noiseless render; only
  // the noise drawn from the seed differs.
  const Scene scene = scene_from_text(R"(<?xml version="1.0"?>
<scene version="1" name="noise test" seed="1">
  <robot mode="floating" start_tcp_m="0.45 0 0.25"/>
  <stereo_head noise_sigma="3"/>
  <object file=")" + object_file("disk_40") + R"(" x_m="0.45" y_m="0.05"/>
</scene>)");
  auto one = build_world(scene, 1);
  auto two = build_world(scene, 2);
  StereoFrame f1, f1_again, f1_next, f2;
  REQUIRE(one->render_stereo(0, false, f1).empty());
  REQUIRE(one->render_stereo(0, false, f1_again).empty());
  REQUIRE(one->render_stereo(1, false, f1_next).empty());
  REQUIRE(two->render_stereo(0, false, f2).empty());
  CHECK(same_bytes(f1.left, f1_again.left));
  CHECK_FALSE(same_bytes(f1.left, f1_next.left));   // a new frame, new noise
  CHECK_FALSE(same_bytes(f1.left, f2.left));        // another seed
  CHECK_FALSE(same_bytes(f1.left, f1.right));       // each camera its own noise
  // The noise is small: the same scene seen with two seeds differs by about sigma * sqrt(2).
  cv::Mat diff;
  cv::absdiff(f1.left, f2.left, diff);
  CHECK(cv::mean(diff)[0] < 6.0);
  CHECK(cv::mean(diff)[0] > 1.0);
}

}  // namespace agarre::sim::test

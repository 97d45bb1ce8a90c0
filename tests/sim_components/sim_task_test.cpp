// Every sim component in one task on the lock-step clock (docs/sim.md "Components"): the world
// drives the task's time; the stereo head gives images at the calibration's size; the ground
// truth puts the block on the table and its outline on the images; the arm follows a constant
// screw played by core.replay; the gripper closes when told to and the finger contacts report.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <opencv2/core.hpp>

#include "agarre/types/image.hpp"
#include "recordings.hpp"
#include "test_support.hpp"

namespace agarre::sim::test {
namespace {

constexpr double kPeriodS = 0.04;
constexpr int kCycles = 40;
constexpr int kCloseAtCycle = 10;

std::string scene_file(const std::string& dir) {
  return agarre::test::write_file(dir + "/scene.xml", R"(<?xml version="1.0"?>
<scene version="1" name="sim components test" seed="4">
  <physics time_step_s="0.004" solver_iterations="80"/>
  <robot mode="arm" start_tcp_m="0.45 0 0.25"/>
  <gripper start_opening_m="0.09" max_force_n="6"/>
  <stereo_head noise_sigma="1"/>
  <object file=")" AGARRE_SIM_DIR_FOR_TESTS R"(/objects/rectangle_80x40.xml" x_m="0.45" y_m="0.05" yaw_rad="0.2"/>
</scene>
)");
}

std::string task_xml(const std::string& dir) {
  // A 4-d.o.f. screw in e: 2 cm/s along X_e, 3 cm/s down the approach axis, 0.2 rad/s about it.
  write_vector_recording(dir + "/velocity.agrec", {{0.02, 0.0, 0.03, 0.2}});
  std::vector<std::string> commands(kCloseAtCycle, "open");
  commands.push_back("close");  // then absent: the gripper keeps closing
  write_string_recording(dir + "/gripper.agrec", commands);
  return R"(<task name="sim_components">
  <clock mode="lockstep" source="sim" period="0.04"/>
  <component id="sim" type="sim.world"><param name="scene" value=")" + scene_file(dir) + R"("/></component>
  <component id="head" type="sim.stereo_head"/>
  <component id="velocity" type="core.replay">
    <param name="file" value=")" + dir + R"(/velocity.agrec"/><param name="loop" value="true"/>
  </component>
  <component id="gripper_script" type="core.replay"><param name="file" value=")" + dir + R"(/gripper.agrec"/></component>
  <component id="arm" type="sim.arm"><param name="command_timeout_s" value="0"/></component>  <!-- a one-value replay in a loop keeps its first stamp -->
  <component id="gripper" type="sim.gripper"/>
  <component id="contacts" type="sim.finger_contacts"/>
  <component id="truth" type="sim.ground_truth"/>
  <connect from="velocity.out" to="arm.velocity"/>
  <connect from="gripper_script.out" to="gripper.command"/>
</task>)";
}

template <class T>
T value(const Task& task, const std::string& path, const std::string& port) {
  const T* v = agarre::test::output_value<T>(task, path, port);
  INFO(path << "." << port);
  REQUIRE(v);
  return *v;
}

Eigen::Isometry3d pose_of(const std::vector<double>& p) {
  REQUIRE(p.size() == 7);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  out.linear() = Eigen::Quaterniond(p[6], p[3], p[4], p[5]).normalized().toRotationMatrix();
  return out;
}

// What the test looks at in some cycles.
struct Seen {
  double time_s = 0;
  Eigen::Isometry3d tcp, object;
  std::vector<double> tcp_velocity, outline_left;
  double width_m = 0;
  std::string arm_status, gripper_status;
  cv::Mat left, right;
};

}  // namespace

TEST_CASE("every sim component in one lock-step task", "[task]") {
  const std::string dir = agarre::test::scratch_dir("sim_components_task");
  auto loaded = agarre::test::load_text(task_xml(dir), dir + "/task.xml");
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  loaded.task->settings().cycles = kCycles;
  const Task& task = *loaded.task;
  std::map<std::uint64_t, Seen> seen;
  Executor executor(*loaded.task);
  const RunResult result = executor.run([&](const CycleReport& r) {
    if (r.cycle != 1 && r.cycle != kCloseAtCycle && r.cycle != kCycles - 1) return;
    Seen s;
    s.time_s = value<double>(task, "sim", "time_s");
    s.tcp = pose_of(value<std::vector<double>>(task, "arm", "tcp_pose"));
    s.object = pose_of(value<std::vector<double>>(task, "truth", "object_pose"));
    s.tcp_velocity = value<std::vector<double>>(task, "arm", "tcp_velocity");
    s.outline_left = value<std::vector<double>>(task, "truth", "outline_left");
    s.width_m = value<double>(task, "gripper", "width_m");
    s.arm_status = value<std::string>(task, "arm", "status");
    s.gripper_status = value<std::string>(task, "gripper", "status");
    s.left = value<Image>(task, "head", "left").pixels.clone();
    s.right = value<Image>(task, "head", "right").pixels.clone();
    CHECK(value<Image>(task, "head", "left").camera == "left");
    CHECK(value<Image>(task, "head", "right").camera == "right");
    CHECK(value<std::string>(task, "head", "calibration").empty());  // the built-in simulated head
    CHECK(value<double>(task, "contacts", "left_force_n") >= 0.0);
    CHECK_FALSE(value<bool>(task, "contacts", "holding"));  // nothing between the fingers
    CHECK_FALSE(value<bool>(task, "contacts", "table_contact"));
    seen[r.cycle] = s;
  });
  INFO("stop: " << result.stop_reason);
  CHECK(result.failures.empty());
  REQUIRE(result.cycles == kCycles);
  REQUIRE(seen.size() == 3);
  const Seen& first = seen.at(1);
  const Seen& last = seen.at(kCycles - 1);

  {  // the world is the task's clock
    CHECK(first.time_s == Approx(kPeriodS));
    CHECK(last.time_s == Approx((kCycles - 1) * kPeriodS));
    CHECK(result.time_s == Approx(last.time_s).margin(kPeriodS + 1e-9));
  }
  {  // the stereo head gives grey images at the calibration's size, with something in them
    for (const cv::Mat* image : {&first.left, &first.right, &last.left}) {
      CHECK(image->size() == cv::Size(640, 480));
      CHECK(image->type() == CV_8UC1);
      cv::Scalar mean, stddev;
      cv::meanStdDev(*image, mean, stddev);
      CHECK(stddev[0] > 10.0);  // the bright block on the darker table
    }
    CHECK(cv::norm(first.left, first.right, cv::NORM_L1) > 0.0);
  }
  {  // the ground truth puts the block on the table and its outline on the left image
    INFO("object at " << last.object.translation().transpose());
    CHECK(std::abs(last.object.translation().z()) < 2e-3);
    CHECK(last.object.linear().col(2).z() > std::cos(1e-3));  // lying flat
    CHECK(last.object.translation().head<2>().isApprox(Eigen::Vector2d(0.45, 0.05), 0.01));
    REQUIRE(first.outline_left.size() == 8);  // four corners, u v each
    for (std::size_t i = 0; i < 8; i += 2) {
      CHECK(first.outline_left[i] > 0.0);
      CHECK(first.outline_left[i] < 640.0);
      CHECK(first.outline_left[i + 1] > 0.0);
      CHECK(first.outline_left[i + 1] < 480.0);
    }
  }
  {  // the arm follows the constant screw
    // Cycles 1 to kCycles - 1: the command acted over kCycles - 2 periods.
    const double duration = (kCycles - 2) * kPeriodS;
    const Eigen::Vector3d moved_in_e = first.tcp.linear().transpose() * (last.tcp.translation() - first.tcp.translation());
    const double turned = Eigen::AngleAxisd(first.tcp.linear().transpose() * last.tcp.linear()).angle();
    INFO("moved " << moved_in_e.transpose() << " m in e over " << duration << " s, turned " << turned << " rad");
    CHECK(last.arm_status == "ok");
    REQUIRE(last.tcp_velocity.size() == 6);
    CHECK(last.tcp_velocity[2] == Approx(0.03).margin(1e-3));
    CHECK(last.tcp_velocity[5] == Approx(0.2).margin(5e-3));
    CHECK(turned == Approx(0.2 * duration).margin(0.01));
    // Down the approach axis the frame turning about it changes nothing.
    CHECK(moved_in_e.z() == Approx(0.03 * duration).margin(2e-3));
    // Along the turning X_e the chord is shorter than the arc: 2 v/w sin(w T / 2).
    const double chord = 2 * 0.02 / 0.2 * std::sin(0.2 * duration / 2);
    CHECK(moved_in_e.head<2>().norm() == Approx(chord).margin(2e-3));
  }
  {  // the gripper opens, then closes when told to
    CHECK(first.gripper_status == "open");
    CHECK(first.width_m > 0.088);  // opening from the start opening (0.09 m) to the widest
    CHECK(last.gripper_status == "close");
    CHECK(last.width_m < 0.01);
  }
}

}  // namespace agarre::sim::test

// control.visual_servo (thesis §6.5): its velocity and error are the control law's on the
// closed-loop scene of the servo library's tests, in four and six d.o.f.; the stops (infeasible
// target, lost grasp, no target) and their signals, raised once per episode; diverging; bad
// parameters refused naming them.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "agarre/control/control_law.hpp"
#include "agarre/vision/calibration_io_xml.hpp"
#include "control_fixture.hpp"
#include "control_scene.hpp"
#include "kinematic_plant.hpp"

using namespace agarre;
using namespace agarre::control;
using namespace agarre::control::test;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const Wiring kWiring = {{"left_grasp", "left_grasp"}, {"right_grasp", "right_grasp"}, {"target", "target"}};

GraspTarget scene_grasp_target(std::uint64_t computation = 1) {
  const vision::StereoCalibration truth = testing::sim_calibration();
  GraspTarget t;
  t.servo = testing::scene_target(truth, truth, kGraspPointCount);
  t.computation = computation;
  return t;
}

ServoFeatures observed(const vision::RigidTransform& pose) {
  const vision::StereoCalibration truth = testing::sim_calibration();
  const testing::KinematicPlant plant(truth, testing::grasp_scene_points(truth), pose);
  return plant.observe(kGraspPointCount);
}

void feed_features(Feeder& feeder, const ServoFeatures& f) {
  feeder.left_grasp = grasp_at(f.points[0].left, f.points[1].left);
  feeder.right_grasp = grasp_at(f.points[0].right, f.points[1].right);
}

std::string status(const Rig& rig) {
  const std::string* s = rig.out<std::string>("status");
  return s ? *s : std::string("(absent)");
}

bool all_zero(const std::vector<double>& v) {
  for (double x : v)
    if (x != 0.0) return false;
  return v.size() == 6;
}

}  // namespace

TEST_CASE("the visual servo's velocity and error are the control law's", "[visual_servo]") {
  const int dof = GENERATE(4, 6);
  INFO(dof << " d.o.f.");
  Rig rig("control.visual_servo", kWiring, {{"dof", std::to_string(dof)}, {"gain", "1.5"}});
  ControlLawParams params;
  params.dof = dof == 6 ? DofMode::six : DofMode::four;
  params.gain = 1.5;
  ControlLaw law(testing::sim_calibration(), params);
  const GraspTarget target = scene_grasp_target();
  rig.feed().target = target;
  // Three poses in a row: the second and third steps use the smoothed features (eq. 6.33).
  for (const vision::RigidTransform& pose :
       {testing::pose_offset(0.01, -0.005, 0.02, 3, -2, 10), testing::pose_offset(0.008, -0.004, 0.018, 2, -1, 9),
        testing::pose_offset(0.006, -0.003, 0.015, 1, -1, 8)}) {
    const ServoFeatures f = observed(pose);
    feed_features(rig.feed(), f);
    rig.cycle();
    const ControlOutput& expected = law.step(f, target.servo);
    REQUIRE(expected.status == ServoStatus::running);
    const std::vector<double>* velocity = rig.out<std::vector<double>>("velocity");
    REQUIRE(velocity);
    REQUIRE(velocity->size() == 6);
    for (int i = 0; i < 6; ++i) CHECK((*velocity)[static_cast<std::size_t>(i)] == expected.command(i));
    if (dof == 4) CHECK(((*velocity)[3] == 0.0 && (*velocity)[4] == 0.0));
    const std::vector<double>* error = rig.out<std::vector<double>>("error");
    REQUIRE(error);
    REQUIRE(error->size() == 8);
    CHECK((*error)[0] == f.points[0].left.u_px - target.servo.points[0].pixels.left.u_px);
    CHECK((*error)[3] == f.points[1].left.v_px - target.servo.points[1].pixels.left.v_px);
    CHECK((*error)[4] == f.points[0].right.u_px - target.servo.points[0].pixels.right.u_px);
    CHECK((*error)[7] == f.points[1].right.v_px - target.servo.points[1].pixels.right.v_px);
    REQUIRE(rig.out<double>("max_error_px"));
    CHECK(*rig.out<double>("max_error_px") == expected.max_error_px);
    CHECK_THAT(status(rig), StartsWith("running: error "));
    if (dof == 6) CHECK_THAT(status(rig), Contains("the rotation about the grasp line"));
    CHECK(rig.signals().empty());
  }
}

TEST_CASE("an infeasible target stops the servo and raises infeasible once per episode", "[visual_servo]") {
  Rig rig("control.visual_servo", kWiring);
  GraspTarget target = scene_grasp_target();
  target.servo.feasible = false;
  target.reasons = "the grasp is 50 mm wide, wider than the landmark segment (40 mm, the gripper's largest opening)";
  rig.feed().target = target;
  feed_features(rig.feed(), observed(testing::pose_offset(0.01, 0, 0.01, 0, 0, 5)));
  rig.cycle();
  REQUIRE(rig.out<std::vector<double>>("velocity"));
  CHECK(all_zero(*rig.out<std::vector<double>>("velocity")));
  CHECK_THAT(status(rig), StartsWith("infeasible_target: the target is infeasible") &&
                              Contains("the grasp is 50 mm wide") && Contains("zero command"));
  REQUIRE(count_signals(rig.signals(), "infeasible") == 1);
  CHECK_THAT(rig.signals().front(), Contains("the grasp is 50 mm wide"));
  rig.cycle();
  CHECK(rig.signals().empty());  // the same episode
  CHECK_THAT(status(rig), StartsWith("infeasible_target:"));

  // The generator's next computation (another episode), feasible: the servo moves.
  target.servo.feasible = true;
  target.reasons.clear();
  target.computation = 2;
  rig.feed().target = target;
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("running:"));
  CHECK_FALSE(all_zero(*rig.out<std::vector<double>>("velocity")));
  // Infeasible again, in a third episode: raised again.
  target.servo.feasible = false;
  target.computation = 3;
  rig.feed().target = target;
  rig.cycle();
  CHECK(count_signals(rig.signals(), "infeasible") == 1);
}

TEST_CASE("a lost grasp stops the servo and raises lost once per episode", "[visual_servo]") {
  Rig rig("control.visual_servo", kWiring);
  rig.feed().target = scene_grasp_target();
  const ServoFeatures f = observed(testing::pose_offset(0.01, 0, 0.01, 0, 0, 5));
  feed_features(rig.feed(), f);
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("running:"));

  rig.feed().right_grasp.reset();
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("features_lost: input 'right_grasp' has no grasp this cycle"));
  CHECK(all_zero(*rig.out<std::vector<double>>("velocity")));
  REQUIRE(count_signals(rig.signals(), "lost") == 1);
  rig.cycle();
  CHECK(rig.signals().empty());

  // Back, then off the image: the law's own features_lost, not raised again in this episode.
  feed_features(rig.feed(), f);
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("running:"));
  ServoFeatures off = f;
  off.points[1].left.u_px = 700.0;
  feed_features(rig.feed(), off);
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("features_lost:"));
  CHECK(all_zero(*rig.out<std::vector<double>>("velocity")));
  CHECK(rig.signals().empty());

  // A new target: a new episode, where it is raised again.
  rig.feed().target = scene_grasp_target(2);
  rig.cycle();
  CHECK(count_signals(rig.signals(), "lost") == 1);
  CHECK_THAT(rig.signals().front(), Contains("off"));
}

TEST_CASE("without a target there is no command", "[visual_servo]") {
  Rig rig("control.visual_servo", kWiring);
  feed_features(rig.feed(), observed(testing::pose_offset(0.01, 0, 0.01, 0, 0, 5)));
  rig.cycle();
  CHECK_FALSE(rig.out<std::vector<double>>("velocity"));
  CHECK_FALSE(rig.out<std::vector<double>>("error"));
  CHECK_THAT(status(rig), StartsWith("no_target:"));
  CHECK(rig.signals().empty());
}

TEST_CASE("grasp points moving away raise diverging once, and the command goes on", "[visual_servo]") {
  Rig rig("control.visual_servo", kWiring, {{"diverging_cycles", "4"}});
  rig.feed().target = scene_grasp_target();
  int raised = 0;
  int first_raised_at = -1;
  for (int i = 0; i < 12; ++i) {
    // The end effector pushed away a little more every cycle, whatever the command.
    feed_features(rig.feed(), observed(testing::pose_offset(0.002 * i, 0.0, 0.0, 0, 0, 0.5 * i)));
    rig.cycle();
    const int n = count_signals(rig.signals(), "diverging");
    if (n > 0 && first_raised_at < 0) first_raised_at = i;
    raised += n;
  }
  CHECK(raised == 1);
  CHECK(first_raised_at >= 4);
  CHECK_THAT(status(rig), StartsWith("diverging:") && Contains("the error has grown"));
  CHECK_FALSE(all_zero(*rig.out<std::vector<double>>("velocity")));
}

TEST_CASE("bad visual servo parameters are refused, naming the parameter and the file", "[visual_servo]") {
  const std::string type = "control.visual_servo";
  CHECK(refusal(type, {}).empty());
  CHECK(refusal(type, {{"dof", "6"}}).empty());
  CHECK_THAT(refusal(type, {{"dof", "5"}}), Contains("parameter 'dof' must be 4 or 6, got 5"));
  CHECK_THAT(refusal(type, {{"dof", "3"}}), Contains("dof"));
  CHECK_THAT(refusal(type, {{"gain", "-1"}}), Contains("gain"));
  CHECK_THAT(refusal(type, {{"converged_cycles", "0"}}), Contains("converged_cycles"));
  CHECK_THAT(refusal(type, {{"adaptive_gain", "true"}, {"gain_at_zero", "0.1"}, {"gain_at_infinity", "1"}}),
             Contains("gain_at_zero") && Contains("gain_at_infinity"));
  CHECK(refusal(type, {{"adaptive_gain", "true"}}).empty());
  CHECK_THAT(refusal(type, {{"calibration", "/nonexistent/head.xml"}}),
             Contains("parameter 'calibration'") && Contains("/nonexistent/head.xml"));
  // A head without the cameras' configurations cannot map screws to the end effector.
  vision::StereoCalibration unmounted = testing::sim_calibration();
  unmounted.left_configuration.reset();
  unmounted.right_configuration.reset();
  const std::string file = agarre::test::scratch_dir("control_components_servo_parameters") + "/unmounted.xml";
  REQUIRE(vision::write_stereo_calibration_xml(unmounted, file));
  CHECK_THAT(refusal(type, {{"calibration", file}}),
             Contains("parameter 'calibration'") && Contains(file) && Contains("no camera configuration"));
  CHECK(refusal(type, {{"calibration", AGARRE_SIM_STEREO_HEAD_CALIBRATION}}).empty());
}

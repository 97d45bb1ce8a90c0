// control.target_generator (thesis §6.4): on the target library's hand-computed scene seen by
// the simulated head, its outputs are the library's TargetGenerator's; the rule of §6.4 per
// tracking status (computed, held, dropped); infeasible and unobservable targets reported;
// missing inputs; bad parameters refused naming them.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "agarre/control/servo_target_from_generator.hpp"
#include "agarre/control/target_generator.hpp"
#include "agarre/vision/calibration_io_xml.hpp"
#include "control_fixture.hpp"
#include "control_scene.hpp"

using namespace agarre;
using namespace agarre::control;
using namespace agarre::control::test;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const Wiring kWiring = {{"left_grasp", "left_grasp"},
                        {"right_grasp", "right_grasp"},
                        {"left_object", "left_object"},
                        {"right_object", "right_object"},
                        {"tracking_status", "tracking_status"}};

Settings with_landmark(const std::string& name) { return {{"landmark", landmark_file(name)}}; }

std::vector<double> pixels_of(const vision::Projection* p, std::size_t n) {
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(p[i].pixel.u_px);
    out.push_back(p[i].pixel.v_px);
  }
  return out;
}

// The component's outputs equal the library generator's `expected` (computed the same way).
void check_outputs(const Rig& rig, const TargetGeneratorOutput& expected, std::uint64_t computation) {
  const GraspTarget* target = rig.out<GraspTarget>("target");
  REQUIRE(target);
  const std::optional<ServoTarget> servo = servo_target_from(expected);
  REQUIRE(servo);
  CHECK(target->servo == *servo);
  CHECK(target->computation == computation);
  REQUIRE(rig.out<std::vector<double>>("left_points"));
  CHECK(*rig.out<std::vector<double>>("left_points") == pixels_of(expected.left.grasp.data(), 2));
  CHECK(*rig.out<std::vector<double>>("right_points") == pixels_of(expected.right.grasp.data(), 2));
  CHECK(*rig.out<std::vector<double>>("left_box") == pixels_of(expected.left.box.data(), 4));
  CHECK(*rig.out<std::vector<double>>("right_box") == pixels_of(expected.right.box.data(), 4));
  REQUIRE(rig.out<bool>("feasible"));
  CHECK(*rig.out<bool>("feasible") == expected.feasibility.feasible());
}

std::string status(const Rig& rig) {
  const std::string* s = rig.out<std::string>("status");
  return s ? *s : std::string("(absent)");
}

}  // namespace

TEST_CASE("the target generator's outputs are the library's on a synthetic stereo grasp", "[target_generator]") {
  Rig rig("control.target_generator", kWiring, with_landmark("library"));
  const auto views = testing::observe(testing::scene_object());
  feed_views(rig.feed(), *views, "new: searched on the first object");
  rig.cycle();

  TargetGenerator library(testing::sim_head(), testing::scene_landmark());
  const TargetGeneratorOutput& expected = library.step({views->view, GraspTrackingStatus::new_grasp});
  REQUIRE(expected.status == TargetStatus::computed);
  check_outputs(rig, expected, 1);
  CHECK_THAT(status(rig), StartsWith("computed: for the grasp the tracker reports new (30.0 mm wide, 10.0 mm"));
  REQUIRE(rig.out<std::string>("feasibility"));
  CHECK_THAT(*rig.out<std::string>("feasibility"),
             StartsWith("feasible: the grasp (30.0 mm) fits the landmark segment (40.0 mm)"));
  CHECK(rig.out<GraspTarget>("target")->servo.feasible);
  CHECK(rig.out<GraspTarget>("target")->reasons.empty());
  // The hand values of the library's test: P_g1* = (0.045, 0.05, 0.2) in the left frame.
  CHECK((*rig.out<std::vector<double>>("left_points"))[0] == Approx(319.5 + 2000.0 / 3.0 * 0.045 / 0.2));
  CHECK(rig.out<GraspTarget>("target")->servo.points[0].left_depth_m == Approx(0.2));
}

TEST_CASE("the target is recomputed on a new grasp and held while tracked, per the tracking status",
          "[target_generator]") {
  Rig rig("control.target_generator", kWiring, with_landmark("rule"));
  TargetGenerator library(testing::sim_head(), testing::scene_landmark());
  const auto first = testing::observe(testing::scene_object());
  // Another object (another grasp size and extent), so that a recomputed target differs.
  testing::PlanarObject other = testing::rectangle(-0.025, 0.02, -0.015, 0.03);
  other.g1 = {-0.01, 0.0};
  other.g2 = {0.01, 0.0};
  other.angle_deg = -20.0;
  const auto second = testing::observe(other);

  feed_views(rig.feed(), *first, "new: searched");
  rig.cycle();
  const TargetGeneratorOutput first_target = library.step({first->view, GraspTrackingStatus::new_grasp});
  check_outputs(rig, first_target, 1);

  SECTION("tracked and unstable grasps hold the target") {
    for (const char* line : {"tracked: translated", "unstable: kept", "tracked: translated"}) {
      INFO(line);
      feed_views(rig.feed(), *second, line);
      rig.cycle();
      check_outputs(rig, first_target, 1);
      CHECK_THAT(status(rig), StartsWith("held: the target computed at cycle 0 for the"));
    }
  }
  SECTION("a new grasp, or one from the tracking window, recomputes it") {
    for (const char* line : {"new: searched again", "recovered_from_window: from the window"}) {
      INFO(line);
      feed_views(rig.feed(), *second, line);
      rig.cycle();
      CHECK_THAT(status(rig), StartsWith("computed:"));
    }
    TargetGenerator fresh(testing::sim_head(), testing::scene_landmark());
    check_outputs(rig, fresh.step({second->view, GraspTrackingStatus::new_grasp}), 3);
  }
  SECTION("none drops the target; the next tracked grasp gets one computed") {
    feed_views(rig.feed(), *second, "none: no grasp on this object");
    rig.feed().left_grasp.reset();  // the tracker writes no grasp with none
    rig.feed().right_grasp.reset();
    rig.cycle();
    CHECK_THAT(status(rig), StartsWith("no_grasp: the grasp tracker has no grasp"));
    CHECK_FALSE(rig.out<GraspTarget>("target"));
    CHECK_FALSE(rig.out<std::vector<double>>("left_points"));
    CHECK_FALSE(rig.out<bool>("feasible"));
    feed_views(rig.feed(), *second, "tracked: translated");
    rig.cycle();
    CHECK_THAT(status(rig), StartsWith("computed: for the grasp the tracker reports tracked"));
    TargetGenerator fresh(testing::sim_head(), testing::scene_landmark());
    check_outputs(rig, fresh.step({second->view, GraspTrackingStatus::tracked}), 2);
  }
  SECTION("without grasps and without none, nothing is known: no outputs, the target kept") {
    rig.feed().left_grasp.reset();
    rig.feed().tracking_status.reset();
    rig.cycle();
    CHECK_FALSE(rig.out<std::string>("status"));
    CHECK_FALSE(rig.out<GraspTarget>("target"));
    feed_views(rig.feed(), *second, "tracked: translated");
    rig.cycle();
    check_outputs(rig, first_target, 1);
  }
}

TEST_CASE("without a tracking status the first grasp's target is computed, then held", "[target_generator]") {
  // The status input left unconnected.
  Rig rig("control.target_generator",
          {{"left_grasp", "left_grasp"},
           {"right_grasp", "right_grasp"},
           {"left_object", "left_object"},
           {"right_object", "right_object"}},
          with_landmark("no_status"));
  const auto first = testing::observe(testing::scene_object());
  testing::PlanarObject moved = testing::scene_object();
  moved.origin_left_m.x() += 0.01;
  const auto second = testing::observe(moved);
  feed_views(rig.feed(), *first, std::nullopt);
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("computed: for the grasp the tracker reports without a status"));
  const GraspTarget computed = *rig.out<GraspTarget>("target");
  feed_views(rig.feed(), *second, std::nullopt);
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("held:"));
  CHECK(*rig.out<GraspTarget>("target") == computed);
}

TEST_CASE("a grasp wider than the landmark and an unobservable target are reported infeasible", "[target_generator]") {
  Rig rig("control.target_generator", kWiring, with_landmark("infeasible"));
  SECTION("too wide") {
    testing::PlanarObject wide = testing::rectangle(-0.03, 0.03, -0.01, 0.03);
    wide.g1 = {-0.025, 0.0};
    wide.g2 = {0.025, 0.0};
    feed_views(rig.feed(), *testing::observe(wide), "new: searched");
    rig.cycle();
    REQUIRE(rig.out<bool>("feasible"));
    CHECK_FALSE(*rig.out<bool>("feasible"));
    CHECK_THAT(*rig.out<std::string>("feasibility"),
               StartsWith("infeasible: the grasp is 50 mm wide, wider than the landmark segment (40 mm"));
    const GraspTarget* target = rig.out<GraspTarget>("target");
    REQUIRE(target);
    CHECK_FALSE(target->servo.feasible);
    CHECK_THAT(target->reasons, Contains("the grasp is 50 mm wide"));
  }
  SECTION("too tall to be seen whole at the target") {
    feed_views(rig.feed(), *testing::observe(testing::rectangle(-0.02, 0.03, -0.01, 0.19)), "new: searched");
    rig.cycle();
    CHECK_FALSE(*rig.out<bool>("feasible"));
    CHECK_THAT(*rig.out<std::string>("feasibility"),
               Contains("target bounding box corner P_bb2* projects outside the left image") &&
                   Contains("P_bb3* projects outside the right image"));
    CHECK_FALSE(rig.out<GraspTarget>("target")->servo.feasible);
  }
}

TEST_CASE("a target that cannot be computed fails naming the missing input, and a bad status is a failure",
          "[target_generator]") {
  Rig rig("control.target_generator", kWiring, with_landmark("failed"));
  const auto views = testing::observe(testing::scene_object());
  feed_views(rig.feed(), *views, "new: searched");
  rig.feed().left_object.reset();
  rig.cycle();
  CHECK_THAT(status(rig), StartsWith("failed: no object contour in the left image") &&
                              Contains("input 'left_object' has no object this cycle"));
  CHECK_FALSE(rig.out<GraspTarget>("target"));

  feed_views(rig.feed(), *views, "found: something");
  rig.cycle();
  const std::vector<std::string> signals = rig.signals();
  REQUIRE(count_signals(signals, "failed") == 1);
  CHECK_THAT(signals.front(), Contains("input 'tracking_status': 'found: something' does not start with a grasp "
                                       "tracker's status"));
  CHECK_FALSE(rig.out<std::string>("status"));
}

TEST_CASE("bad target generator parameters are refused, naming the parameter and the file", "[target_generator]") {
  const std::string type = "control.target_generator";
  CHECK_THAT(refusal(type, {}), Contains("parameter 'landmark' is empty") && Contains("agarre-landmark"));
  CHECK_THAT(refusal(type, {{"landmark", "/nonexistent/landmark.xml"}}),
             Contains("parameter 'landmark'") && Contains("/nonexistent/landmark.xml"));
  const std::string dir = agarre::test::scratch_dir("control_components_generator_parameters");
  const std::string broken = agarre::test::write_file(
      dir + "/broken.xml",
      "<?xml version=\"1.0\"?>\n<landmark version=\"1\" finger_border=\"sideways\">\n</landmark>\n");
  CHECK_THAT(refusal(type, {{"landmark", broken}}), Contains("parameter 'landmark'") && Contains(broken + ":2:"));
  // A segment running towards the finger border cannot tell the free-space side.
  const std::string vertical =
      landmark_file("vertical", testing::landmark_image({0.01, 0.02, 0.2}, {0.01, 0.06, 0.2}, ImageBorder::bottom));
  CHECK_THAT(refusal(type, {{"landmark", vertical}}),
             Contains("parameter 'landmark'") && Contains("the landmark cannot be recovered"));
  const std::string good = landmark_file("parameters_good");
  CHECK(refusal(type, {{"landmark", good}}).empty());
  CHECK(refusal(type, {{"landmark", AGARRE_SIM_LANDMARK}}).empty());
  CHECK_THAT(refusal(type, {{"landmark", good}, {"calibration", "/nonexistent/head.xml"}}),
             Contains("parameter 'calibration'") && Contains("/nonexistent/head.xml"));
  CHECK(refusal(type, {{"landmark", good}, {"calibration", AGARRE_SIM_STEREO_HEAD_CALIBRATION}}).empty());
}

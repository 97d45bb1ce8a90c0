// Tests of the final close's descent (issue 24; plugins/mission/motion descent.hpp): a finger that
// lands on the object or presses too hard stops the descent, and each retry goes down wider,
// then beside the first line, never beyond the gripper's opening; the component's refusal of
// inconsistent force parameters.
#include <catch2/catch.hpp>

#include "agarre/mission/descent.hpp"
#include "test_support.hpp"

using namespace agarre::mission;

namespace {

FingerReading feel(double left_n, double right_n, bool table = false) {
  FingerReading r;
  r.left_force_n = left_n;
  r.right_force_n = right_n;
  r.table_contact = table;
  return r;
}

}  // namespace

TEST_CASE("the descent goes on while the fingers feel nothing") {
  const DescentCheck c = check_descent(feel(0.0, 0.4), {});
  CHECK(c.verdict == Descent::clear);
  CHECK(c.fingers == 0);
}

TEST_CASE("a finger on the object stops the descent, whichever finger, however lightly") {
  // The l_shape arm mission of issue 24: the right finger at 73 N, then 280 N, the table untouched.
  DescentCheck c = check_descent(feel(0.0, 73.1), {});
  CHECK(c.verdict == Descent::landed);
  CHECK(c.fingers == kRightFinger);
  CHECK(c.force_n == Approx(73.1));
  CHECK(finger_names(c.fingers) == "the right finger");
  c = check_descent(feel(1.5, 0.0), {});
  CHECK(c.verdict == Descent::landed);
  CHECK(finger_names(c.fingers) == "the left finger");
  c = check_descent(feel(10.8, 10.0), {});  // mpeg7_tree: both fingers on the branches
  CHECK(c.fingers == (kLeftFinger | kRightFinger));
  CHECK(finger_names(c.fingers) == "both fingers");
}

TEST_CASE("a light touch of the table is the table; pressing it harder than the bound stops the descent") {
  DescentLimits limits;
  limits.max_force_n = 20.0;
  CHECK(check_descent(feel(4.0, 0.0, true), limits).verdict == Descent::table);
  CHECK(check_descent(feel(0.0, 20.0, true), limits).verdict == Descent::table);
  CHECK(check_descent(feel(0.0, 25.0, true), limits).verdict == Descent::landed);
  limits.contact_force_n = 5.0;
  CHECK(check_descent(feel(4.0, 0.0), limits).verdict == Descent::clear);
}

TEST_CASE("the first retry opens wider on the landed finger's side and keeps the other finger where it was") {
  RealignParams params;  // 3 mm wider each side, 10 mm sideways, 100 mm at most
  DescentTry plan;
  plan.opening_m = 0.034;
  const DescentTry right = realign(plan, kRightFinger, 1, params);
  CHECK(right.opening_m == Approx(0.040));
  CHECK(right.offset_e_m.x() == Approx(-0.003));
  CHECK(right.offset_e_m.y() == Approx(0.0).margin(1e-15));
  // The inner faces: the right one (-X_e) 6 mm further out, the left one unmoved.
  CHECK(right.offset_e_m.x() - right.opening_m / 2 == Approx(-0.017 - 0.006));
  CHECK(right.offset_e_m.x() + right.opening_m / 2 == Approx(0.017));
  const DescentTry left = realign(plan, kLeftFinger, 1, params);
  CHECK(left.offset_e_m.x() == Approx(0.003));
  const DescentTry both = realign(plan, kLeftFinger | kRightFinger, 1, params);
  CHECK(both.opening_m == Approx(0.040));
  CHECK(both.offset_e_m.x() == Approx(0.0).margin(1e-15));
}

TEST_CASE("later retries go down beside the grasp line, one side then the other, further each pair") {
  // An L grasped by its short arm next to the corner: the finger's 20 mm width lies on the long
  // arm, which no opening clears; half a finger's width along Y_e does, on one side or the other.
  RealignParams params;
  CHECK(params.sideways_m == Approx(0.010));
  DescentTry t;
  t.opening_m = 0.034;
  t = realign(t, kRightFinger, 1, params);
  t = realign(t, kRightFinger, 2, params);
  CHECK(t.offset_e_m.y() == Approx(0.010));
  CHECK(t.opening_m == Approx(0.046));
  t = realign(t, kRightFinger, 3, params);
  CHECK(t.offset_e_m.y() == Approx(-0.010));
  t = realign(t, kLeftFinger | kRightFinger, 4, params);
  CHECK(t.offset_e_m.y() == Approx(0.020));
  CHECK(realign(t, kRightFinger, 5, params).offset_e_m.y() == Approx(-0.020));
}

TEST_CASE("a retry never opens beyond the gripper, and a single finger's move shrinks with the room left") {
  RealignParams params;
  params.max_opening_m = 0.10;
  DescentTry t;
  t.opening_m = 0.098;
  const DescentTry one = realign(t, kLeftFinger, 1, params);
  CHECK(one.opening_m == Approx(0.10));
  CHECK(one.offset_e_m.x() == Approx(0.001));  // half the 2 mm left, so the right finger stays
  t.opening_m = 0.10;
  const DescentTry none = realign(t, kLeftFinger | kRightFinger, 1, params);
  CHECK(none.opening_m == Approx(0.10));
  CHECK(none.offset_e_m.x() == Approx(0.0).margin(1e-15));
}

TEST_CASE("the final close refuses a touch threshold at or above its force bound, naming both parameters", "[refusal]") {
  const auto loaded = agarre::test::load_text(R"(<task name="t">
  <clock mode="free" period="0.04"/>
  <component id="close" type="mission.final_close"><param name="contact_force_n" value="25"/></component>
</task>)");
  CHECK_FALSE(loaded.task);
  CHECK_THAT(loaded.errors(), Catch::Contains("component 'close' (mission.final_close) refused its configuration: parameter "
                                              "'contact_force_n' (25.00 N) must be below 'max_descent_force_n' (20.00 N)"));
}

// The issue's mission test: the grasp translation of a running grasp tracker swapped mid-run
// (moments -> homography, then -> bspline) on a synthetic stereo sequence of a moving plate; the
// grasp keeps being tracked and the run ends without a failure or a lost grasp.
#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <vector>

#include "hot_swap_support.hpp"

namespace {
using namespace agarre;
using agarre::hot_swap_test::Rig;
using agarre::hot_swap_test::RigOptions;

// The plate of make_stereo_sequence.xml (sliding and turning, uneven light, noise), rendered
// live; the left view's primary perception feeds the tracker of grasp_tracking_sequence.xml.
const char* const kTask = R"(<?xml version="1.0"?>
<task name="grasp_tracking_swap">
  <clock mode="free" period="0.1"/>
  <component id="head" type="vision.synthetic_stereo">
    <param name="shape" value="rectangle_with_hole"/>
    <param name="size_m" value="0.08"/>
    <param name="depth_m" value="0.4"/>
    <param name="x_m" value="-0.06"/>
    <param name="y_m" value="0.01"/>
    <param name="vx_mps" value="0.02"/>
    <param name="omega_radps" value="0.3"/>
    <param name="object_grey" value="70"/>
    <param name="background_grey" value="190"/>
    <param name="light_gradient" value="40"/>
    <param name="noise_sigma" value="4"/>
  </component>
  <behavior id="perception" file="../behaviors/primary_perception.xml">
    <param name="polarity" value="dark_objects"/>
  </behavior>
  <connect from="head.left" to="perception.image"/>
  <component id="tracker" type="tracking.grasp_tracker">
    <param name="translation" value="moments"/>
    <param name="evaluation_tolerance" value="1"/>
    <param name="window_size" value="10"/>
  </component>
  <connect from="perception.object" to="tracker.object"/>
</task>
)";

std::string word(const std::string& status) { return status.substr(0, status.find(':')); }

}  // namespace

TEST_CASE("the grasp tracker's translation swapped mid-run: the grasp keeps being tracked", "[tracking][mission]") {
  RigOptions options;
  options.discover = true;  // vision, grasp and tracking from the in-tree plugin folder
  options.task_path = agarre::test::source_dir() + "/tasks/grasp_tracking_swap.xml";  // anchors ../behaviors
  Rig rig(kTask, options);

  std::map<std::string, int> seen;  // status word -> cycles
  std::vector<std::string> statuses;
  std::vector<std::string> lost;
  const std::map<int, std::string> swaps = {{15, "set tracker translation homography"},
                                            {30, "set tracker translation bspline"}};
  for (int cycle = 0; cycle < 45; ++cycle) {
    if (auto s = swaps.find(cycle); s != swaps.end()) {
      const std::string reply = rig.command(s->second);
      INFO(reply);
      REQUIRE(reply == "ok: tracker.translation = " + s->second.substr(s->second.rfind(' ') + 1));
    }
    rig.cycle();
    const std::string* status = rig.output<std::string>("tracker", "status");
    REQUIRE(status);
    statuses.push_back(std::to_string(cycle) + " " + *status);
    ++seen[word(*status)];
    for (const Signal& sig : rig.executor().last_cycle_signals())
      if (sig.name == signal::lost) lost.push_back(sig.component + ": " + sig.detail);
  }
  std::string all;
  for (const auto& s : statuses) all += s + "\n";
  INFO(all);
  CHECK(std::get<std::string>(rig.component("tracker")->parameter("translation")) == "bspline");
  CHECK(rig.executor().failures().empty());
  CHECK(lost.empty());
  CHECK(seen["unstable"] == 0);
  CHECK(seen["none"] == 0);
  CHECK(seen["new"] + seen["tracked"] + seen["recovered_from_window"] == 45);
  // Tracked, not searched afresh each cycle. The tracker hands no state over, so the new
  // instance searches once (status new) at each swap; with the B-spline translation the first
  // translated grasp fails its evaluation once and is searched again (cycle 31).
  CHECK(seen["new"] <= 4);
  CHECK(seen["tracked"] >= 40);
  // The issue's swap (moments -> homography): tracked on every cycle after the new search.
  for (int cycle = 16; cycle < 30; ++cycle) CHECK(word(statuses[cycle].substr(statuses[cycle].find(' ') + 1)) == "tracked");
  const auto records = rig.swap().records();
  REQUIRE(records.size() == 2);
  CHECK(records[0].cycle == 15);
  CHECK(records[1].cycle == 30);
}

// A learned grasp quality named in a task's XML (docs/grasp-search.md, "Learned quality"): the
// grasp search's `quality_model` parameter, through the grasp determination behavior, reads the
// data file and ranks the candidates by it; a bad file is refused when the task is loaded, with
// the file, the line and what is wrong.
#include <catch2/catch.hpp>

#include <filesystem>

#include "agarre/grasp/port_types.hpp"
#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
using namespace agarre;

// The still-image task's perception and search, without the viewer; `model` is the behavior's
// quality_model parameter (empty: not given).
std::string task_xml(const std::string& model) {
  const std::string list = agarre::test::source_dir() + "/tasks/data/grasp_examples.txt";
  std::string xml = R"(<task name="quality_model_test">
  <clock mode="free" period="0.1"/>
  <component id="camera" type="vision.stereo_sequence">
    <param name="left" value=")" + list + R"("/>
    <param name="right" value=""/>
  </component>
  <behavior id="grasping" file="../behaviors/grasp_determination.xml">
    <param name="polarity" value="light_objects"/>
)";
  if (!model.empty()) xml += "    <param name=\"quality_model\" value=\"" + model + "\"/>\n";
  xml += R"(  </behavior>
  <connect from="camera.left" to="grasping.image"/>
</task>
)";
  return xml;
}

struct Run {
  std::vector<double> q_gamma;       // the selected grasp's, per cycle
  std::vector<std::string> statuses;
};

Run run(const std::string& model) {
  auto loaded = agarre::test::load_text(task_xml(model), agarre::test::source_dir() + "/tasks/quality_model_test.xml");
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  Executor ex(*loaded.task);
  Run out;
  const RunResult result = ex.run([&](const CycleReport&) {
    const auto* grasp = agarre::test::output_value<grasp::SelectedGrasp>(*loaded.task, "grasping/search", "grasp");
    const auto* status = agarre::test::output_value<std::string>(*loaded.task, "grasping/search", "status");
    out.q_gamma.push_back(grasp ? grasp->evaluation.q_gamma : -1.0);
    out.statuses.push_back(status ? *status : "");
  });
  REQUIRE(result.ok());
  return out;
}

// The errors of loading the task with `model` and of starting it.
std::string refusal(const std::string& model) {
  auto loaded = agarre::test::load_text(task_xml(model), agarre::test::source_dir() + "/tasks/quality_model_test.xml");
  std::string errors = loaded.errors();
  if (loaded.task) {
    Executor ex(*loaded.task);
    const Status started = ex.start();
    errors += started ? std::string() : started.message;
  }
  return errors;
}

}  // namespace

TEST_CASE("a task names a learned quality's data file and the search ranks by it", "[quality_model]") {
  const fs::path dir = agarre::test::scratch_dir("quality_model");
  // Prefers the candidate farthest from the centroid: the opposite of the hand-set weights.
  const std::string far = agarre::test::write_file(
      (dir / "far.xml").string(),
      "<quality_model version=\"1\">\n  <intercept value=\"0\"/>\n"
      "  <term feature=\"q_gamma\" mean=\"0\" scale=\"1\" weight=\"1\"/>\n</quality_model>\n");
  const Run hand = run("");
  const Run learned = run(far);
  REQUIRE(hand.q_gamma.size() == learned.q_gamma.size());
  REQUIRE(hand.q_gamma.size() >= 5);
  int farther = 0;
  for (std::size_t i = 0; i < hand.q_gamma.size(); ++i) {
    INFO("cycle " << i << ": " << hand.statuses[i] << " | " << learned.statuses[i]);
    CHECK(learned.q_gamma[i] >= hand.q_gamma[i]);
    farther += learned.q_gamma[i] > hand.q_gamma[i];
    CHECK_THAT(learned.statuses[i], Catch::Contains("learned P(held)"));
    CHECK_THAT(hand.statuses[i], !Catch::Contains("learned"));
  }
  CHECK(farther >= 3);
}

TEST_CASE("a bad quality model file is refused with its line, through the task", "[quality_model]") {
  const fs::path dir = agarre::test::scratch_dir("quality_model_bad");
  const std::string bad = agarre::test::write_file(
      (dir / "bad.xml").string(),
      "<quality_model version=\"1\">\n  <intercept value=\"0\"/>\n"
      "  <term feature=\"q_gama\" mean=\"0\" scale=\"1\" weight=\"1\"/>\n</quality_model>\n");
  const std::string errors = refusal(bad);
  CHECK_THAT(errors, Catch::Contains("quality_model"));
  CHECK_THAT(errors, Catch::Contains(bad + ":3: <term> feature=\"q_gama\" is not a measure"));
  const std::string missing = (dir / "missing.xml").string();
  const std::string none_errors = refusal(missing);
  CHECK_THAT(none_errors, Catch::Contains(missing + ": cannot open the quality model file"));
}

TEST_CASE("the committed learned quality loads and ranks the still images", "[quality_model]") {
  const Run learned = run(agarre::test::source_dir() + "/plugins/grasp/data/learned_quality.xml");
  REQUIRE(learned.statuses.size() >= 5);
  for (const std::string& status : learned.statuses) CHECK_THAT(status, Catch::Contains("learned P(held)"));
}

// The learned grasp quality (thesis §7.3, docs/grasp-search.md "Learned quality"): the data
// file's loader and its refusals (file:line and what is wrong), the model's logit and ranking on
// handmade evaluations, and the search ranking its candidates by a model.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/learned_quality.hpp"
#include "shapes.hpp"

namespace {
using namespace agarre;
using namespace agarre::grasp;

const char* const kGood = R"(<?xml version="1.0"?>
<quality_model version="1">
  <intercept value="0.5"/>
  <term feature="q_beta" mean="1" scale="2" weight="-3"/>
  <term feature="opening_rel" mean="0.5" scale="0.25" weight="1"/>
  <split train="Bone apple" test="Heart"/>
  <fit trials="12" anything="free"/>
</quality_model>
)";

std::vector<std::string> refusal(const std::string& xml) { return parse_quality_model(xml, "m.xml").errors; }

std::string model_with(const std::string& body) {
  return "<quality_model version=\"1\">\n  <intercept value=\"0\"/>\n" + body + "\n</quality_model>\n";
}

GraspEvaluation evaluation(double q_alpha, double q_beta, double q_gamma, int failing, double opening_px = 100.0) {
  GraspEvaluation e;
  e.q_alpha = q_alpha;
  e.q_beta = q_beta;
  e.q_gamma = q_gamma;
  e.quality = q_alpha + q_beta + q_gamma;
  e.failing = failing;
  e.opening_px = opening_px;
  e.feasible = true;
  return e;
}

}  // namespace

TEST_CASE("a quality model file is read with its terms", "[learned]") {
  const QualityModelLoad load = parse_quality_model(kGood, "m.xml");
  INFO(load.errors.size());
  REQUIRE(load.model);
  const LearnedQuality& m = *load.model;
  CHECK(m.intercept == 0.5);
  REQUIRE(m.terms.size() == 2);
  CHECK(m.terms[0].feature == QualityFeature::q_beta);
  CHECK(m.terms[1].feature == QualityFeature::opening_rel);
  CHECK(m.source == "m.xml");
  // logit = 0.5 - 3 (q_beta - 1) / 2 + (opening / max - 0.5) / 0.25
  const QualityContext context{200.0, 400.0};
  const GraspEvaluation e = evaluation(0.0, 2.0, 0.0, 0, 300.0);
  CHECK(m.logit(e, context) == Approx(0.5 - 1.5 + 1.0));
  CHECK(m.probability(e, context) == Approx(1.0 / (1.0 + std::exp(-0.0))));
}

TEST_CASE("the writer's text reads back as the same model", "[learned]") {
  LearnedQuality m;
  m.intercept = -0.123456789012345;
  m.terms = {{QualityFeature::failing, 0.7, 0.45, -1.25}, {QualityFeature::size_rel, 0.3, 0.1, 2.0 / 3.0}};
  const std::string xml = quality_model_xml(m, "a -- comment", "Bone apple", "Heart", {{"trials", "12"}});
  const QualityModelLoad load = parse_quality_model(xml, "w.xml");
  REQUIRE(load.errors.empty());
  CHECK(load.model->intercept == m.intercept);
  REQUIRE(load.model->terms.size() == 2);
  CHECK(load.model->terms[1].weight == m.terms[1].weight);
  CHECK(load.model->terms[0].scale == m.terms[0].scale);
}

TEST_CASE("bad quality model files are refused with the file, the line and what is wrong", "[learned]") {
  CHECK(refusal("<quality_model") == std::vector<std::string>{"m.xml:1: not well-formed XML (XML_ERROR_PARSING_ELEMENT)"});
  CHECK(refusal("<model/>") == std::vector<std::string>{"m.xml:1: the root element is <model>, expected <quality_model>"});
  CHECK(refusal("<quality_model version=\"2\"><intercept value=\"0\"/><term feature=\"q_beta\" mean=\"0\" scale=\"1\" "
                "weight=\"1\"/></quality_model>") ==
        std::vector<std::string>{"m.xml:1: <quality_model> version=\"2\" is not supported; this build reads version=\"1\""});
  CHECK(refusal(model_with("  <term feature=\"q_beeta\" mean=\"0\" scale=\"1\" weight=\"1\"/>")) ==
        std::vector<std::string>{
            "m.xml:3: <term> feature=\"q_beeta\" is not a measure; expected one of q_alpha, q_beta, q_gamma, failing, "
            "opening_rel, size_rel, opening_over_size"});
  CHECK(refusal(model_with("  <term feature=\"q_beta\" mean=\"0\" scale=\"0\" weight=\"1\"/>")) ==
        std::vector<std::string>{"m.xml:3: <term> scale=\"0\" must be positive"});
  CHECK(refusal(model_with("  <term feature=\"q_beta\" mean=\"x\" scale=\"1\" weight=\"1\" sign=\"+\"/>")) ==
        std::vector<std::string>{"m.xml:3: <term> has no attribute sign; expected feature, mean, scale, weight",
                                 "m.xml:3: <term> mean=\"x\" is not a finite number"});
  CHECK(refusal(model_with("  <term feature=\"q_beta\" mean=\"0\" scale=\"1\"/>")) ==
        std::vector<std::string>{"m.xml:3: <term> needs weight=\"...\" (a number)"});
  CHECK(refusal(model_with("  <term feature=\"q_beta\" mean=\"0\" scale=\"1\" weight=\"1\"/>\n"
                           "  <term feature=\"q_beta\" mean=\"0\" scale=\"1\" weight=\"2\"/>\n  <weights/>")) ==
        std::vector<std::string>{
            "m.xml:4: <term> feature=\"q_beta\" a second time: each feature has one term",
            "m.xml:5: unknown element <weights>; expected <intercept>, <term>, <split> or <fit>"});
  CHECK(refusal("<quality_model version=\"1\">\n<term feature=\"q_beta\" mean=\"0\" scale=\"1\" weight=\"inf\"/>\n</quality_model>") ==
        std::vector<std::string>{"m.xml:2: <term> weight=\"inf\" is not a finite number",
                                 "m.xml:1: <quality_model> needs an <intercept value=\"...\"/>"});
  CHECK(refusal("<quality_model version=\"1\"><intercept value=\"0\"/></quality_model>") ==
        std::vector<std::string>{"m.xml:1: <quality_model> needs at least one <term feature=\"...\"/>"});
  const QualityModelLoad missing = load_quality_model("no/such/model.xml");
  CHECK_FALSE(missing.model);
  CHECK(missing.errors ==
        std::vector<std::string>{"no/such/model.xml: cannot open the quality model file (a path relative to the current directory)"});
}

TEST_CASE("a model ranks feasible candidates first, then by its logit, ties in the hand-set order", "[learned]") {
  LearnedQuality m;
  m.terms = {{QualityFeature::q_gamma, 0.0, 1.0, -2.0}, {QualityFeature::failing, 0.0, 1.0, -0.5}};
  const QualityContext context{100.0, 200.0};
  // The hand-set order puts `central` after `flat` (higher quality); the model weighs only the
  // distance to the centroid and a failing test less than a unit of q_gamma.
  const GraspEvaluation flat = evaluation(0.0, 0.1, 0.9, 0);      // logit -1.8
  const GraspEvaluation central = evaluation(0.8, 0.9, 0.1, 1);  // logit -0.7
  CHECK(better(flat, central));
  CHECK(learned_better(central, flat, m, context));
  CHECK_FALSE(learned_better(flat, central, m, context));
  GraspEvaluation unreachable = evaluation(0.0, 0.0, 0.0, 0);
  unreachable.feasible = false;
  CHECK(learned_better(flat, unreachable, m, context));
  // Equal logits: the hand-set order decides.
  const GraspEvaluation same_gamma = evaluation(0.5, 0.5, 0.9, 0);
  CHECK(learned_better(flat, same_gamma, m, context));
  CHECK_FALSE(learned_better(same_gamma, flat, m, context));
}

TEST_CASE("the search ranks its candidates by a learned model when it has one", "[learned]") {
  // An L shape: candidates across either arm and farther from or nearer to the centroid.
  const vision::ObjectDescription object =
      grasp::test::polygon({{100, 100}, {160, 100}, {160, 260}, {300, 260}, {300, 320}, {100, 320}});
  SearchParams params;
  SearchResult hand;
  REQUIRE(GraspSearcher(params).search(object, hand) == SearchStatus::ok);
  REQUIRE(hand.candidates.size() >= 2);

  // A model that prefers the candidate farthest from the centroid: the hand-set order's last
  // feasible candidate by q_gamma comes first.
  auto far = std::make_shared<LearnedQuality>();
  far->terms = {{QualityFeature::q_gamma, 0.0, 1.0, 1.0}};
  params.learned_quality = far;
  SearchResult learned;
  REQUIRE(GraspSearcher(params).search(object, learned) == SearchStatus::ok);
  REQUIRE(learned.candidates.size() == hand.candidates.size());
  double farthest = -1.0;
  for (const GraspCandidate& c : hand.candidates)
    if (c.evaluation.feasible) farthest = std::max(farthest, c.evaluation.q_gamma);
  CHECK(learned.candidates.front().evaluation.q_gamma == farthest);
  CHECK(learned.candidates.front().evaluation.q_gamma > hand.candidates.front().evaluation.q_gamma);
  REQUIRE(learned.best);
  CHECK(learned.best->point1() == learned.candidates.front().point1);

  // A model that is the hand-set order (failing first, then the equal-weight sum) ranks alike.
  auto hand_like = std::make_shared<LearnedQuality>();
  hand_like->terms = {{QualityFeature::failing, 0.0, 1.0, -1e6},
                      {QualityFeature::q_alpha, 0.0, 1.0, -1.0},
                      {QualityFeature::q_beta, 0.0, 1.0, -1.0},
                      {QualityFeature::q_gamma, 0.0, 1.0, -1.0}};
  params.learned_quality = hand_like;
  SearchResult same;
  REQUIRE(GraspSearcher(params).search(object, same) == SearchStatus::ok);
  for (std::size_t i = 0; i < hand.candidates.size(); ++i) {
    CHECK(same.candidates[i].point1 == hand.candidates[i].point1);
    CHECK(same.candidates[i].point2 == hand.candidates[i].point2);
  }
}

// grasp.search as a component (thesis §5.2.7): the grasp the library gives, absent outputs
// without an object, a clear status without a grasp, `infeasible` raised once per loss, and
// parameters refused with their names.
#include <catch2/catch.hpp>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/vision/port_types.hpp"
#include "grasp_fixture.hpp"
#include "test_support.hpp"

namespace {
using namespace agarre;
using namespace agarre::grasp;
using agarre::test::output_value;
using agarre::grasp::test::GraspPipeline;

const SelectedGrasp* grasp_out(GraspPipeline& p) { return output_value<SelectedGrasp>(p.task(), "search", "grasp"); }
const GraspCandidates* candidates_out(GraspPipeline& p) {
  return output_value<GraspCandidates>(p.task(), "search", "candidates");
}
const std::string* status_out(GraspPipeline& p) { return output_value<std::string>(p.task(), "search", "status"); }

std::size_t count_signals(const std::vector<std::string>& signals, const std::string& name) {
  std::size_t n = 0;
  for (const std::string& s : signals) n += s.rfind(name + ":", 0) == 0 ? 1 : 0;
  return n;
}

// A 200x80 plate, within the default gripper's opening (1000 px) but wider than 40 px.
const cv::Rect kPlate(100, 150, 200, 80);

}  // namespace

TEST_CASE("the component selects the grasp the library selects", "[search]") {
  const vision::ObjectDescription plate = grasp::test::rectangle_object(kPlate);
  GraspPipeline p;
  p.cycle(plate);

  SearchParams params;  // the component's defaults are the library's
  GraspSearcher searcher(params);
  SearchResult expected;
  REQUIRE(searcher.search(plate, expected) == SearchStatus::ok);

  const SelectedGrasp* grasp = grasp_out(p);
  REQUIRE(grasp);
  CHECK(grasp->location1 == expected.best->location1());
  CHECK(grasp->location2 == expected.best->location2());
  CHECK(grasp->rrp1 == expected.best->rrp1());
  CHECK(grasp->rrp2 == expected.best->rrp2());
  CHECK(grasp->point1 == expected.best->point1());
  CHECK(grasp->point2 == expected.best->point2());
  CHECK(grasp->type == GraspType::squeezing);
  CHECK(grasp->relative.dist_c == expected.best->relative().dist_c);
  CHECK(grasp->evaluation.quality == expected.candidates.front().evaluation.quality);
  CHECK(grasp->evaluation.failing == 0);
  CHECK(grasp->gripper == params.evaluation.gripper);
  // Across the plate's long sides, through the centroid.
  CHECK(std::abs(grasp->point1.y - grasp->point2.y) == Approx(kPlate.height - 1).margin(2.0));
  CHECK(grasp->evaluation.gamma_px < 2.0);

  const GraspCandidates* candidates = candidates_out(p);
  REQUIRE(candidates);
  CHECK(candidates->status == SearchStatus::ok);
  REQUIRE(candidates->candidates.size() == expected.candidates.size());
  CHECK(candidates->candidates.front().point1 == expected.candidates.front().point1);
  REQUIRE(candidates->regions.size() == expected.regions.size());
  for (const RegionTrace& trace : candidates->regions) {
    REQUIRE(trace.points.size() == static_cast<std::size_t>(trace.region.count));
    CHECK(trace.points.front() == plate.contours[static_cast<std::size_t>(trace.region.contour)]
                                      .points[static_cast<std::size_t>(trace.region.first)]);
  }
  const std::string* status = status_out(p);
  REQUIRE(status);
  CHECK_THAT(*status, Catch::StartsWith("ok: squeezing grasp, quality"));
  CHECK(p.signals().empty());
}

TEST_CASE("no object gives no grasp, no candidates and no status", "[search]") {
  GraspPipeline p;
  p.cycle(std::nullopt);
  CHECK_FALSE(grasp_out(p));
  CHECK_FALSE(candidates_out(p));
  CHECK_FALSE(status_out(p));
  // Nor after an object: outputs are per cycle.
  p.cycle(grasp::test::rectangle_object(kPlate));
  REQUIRE(grasp_out(p));
  p.cycle(std::nullopt);
  CHECK_FALSE(grasp_out(p));
  CHECK_FALSE(candidates_out(p));
  CHECK(p.signals().empty());  // nothing was looked at: not a loss
}

TEST_CASE("a triangle gives a status, the candidates and no grasp", "[search]") {
  GraspPipeline p;
  p.cycle(grasp::test::triangle_object());
  CHECK_FALSE(grasp_out(p));
  const GraspCandidates* candidates = candidates_out(p);
  REQUIRE(candidates);
  CHECK(candidates->status == SearchStatus::no_compatible_pair);
  CHECK_FALSE(candidates->regions.empty());  // its three sides
  CHECK(candidates->candidates.empty());
  const std::string* status = status_out(p);
  REQUIRE(status);
  CHECK_THAT(*status, Catch::StartsWith("no compatible pair of regions: ") && Catch::Contains("opposed normals"));
  CHECK(p.signals().empty());  // no grasp was found before: nothing lost
}

TEST_CASE("infeasible is raised once when a grasp is lost", "[search]") {
  const vision::ObjectDescription plate = grasp::test::rectangle_object(kPlate);
  const vision::ObjectDescription triangle = grasp::test::triangle_object();
  GraspPipeline p;
  p.cycle(plate);
  CHECK(p.signals().empty());
  p.cycle(triangle);
  REQUIRE(count_signals(p.signals(), "infeasible") == 1);
  CHECK_THAT(p.signals().front(), Catch::Contains("no compatible pair of regions"));
  p.cycle(triangle);
  CHECK(p.signals().empty());
  p.cycle(std::nullopt);  // an absent object neither loses nor finds
  CHECK(p.signals().empty());
  p.cycle(plate);
  CHECK(p.signals().empty());
  p.cycle(triangle);
  CHECK(count_signals(p.signals(), "infeasible") == 1);
}

TEST_CASE("a gripper that opens too little finds no feasible grasp", "[search]") {
  GraspPipeline p(grasp::test::Settings{{"search.max_opening_px", "40"}});
  p.cycle(grasp::test::rectangle_object(kPlate));
  CHECK_FALSE(grasp_out(p));
  const GraspCandidates* candidates = candidates_out(p);
  REQUIRE(candidates);
  CHECK(candidates->status == SearchStatus::none_feasible);
  CHECK_FALSE(candidates->candidates.empty());  // still listed
  REQUIRE(status_out(p));
  CHECK_THAT(*status_out(p), Catch::StartsWith("no feasible grasp: "));
}

TEST_CASE("the finger width comes from metres, depth and focal length when not given in pixels", "[search]") {
  GraspPipeline p(grasp::test::Settings{{"search.finger_width_px", "0"},
                   {"search.finger_width_m", "0.02"},
                   {"search.depth_m", "0.5"},
                   {"search.focal_length_px", "400"}});
  p.cycle(grasp::test::rectangle_object(kPlate));
  const SelectedGrasp* grasp = grasp_out(p);
  REQUIRE(grasp);
  CHECK(grasp->gripper.finger_width_px == Approx(16.0));  // 0.02 m * 400 px / 0.5 m
}

TEST_CASE("bad grasp search parameters are refused with the parameter's name", "[search]") {
  CHECK_THAT(grasp::test::search_refusal("min_opening_px", "2000"), Catch::Contains("max_opening_px"));
  CHECK_THAT(grasp::test::search_refusal("beta_deg", "60"), Catch::Contains("out of range [0.1, 44.9]"));
  CHECK_THAT(grasp::test::search_refusal("curvature", "k_sine"), Catch::Contains("curvature") || Catch::Contains("k_sine"));
  CHECK(grasp::test::search_refusal("curvature", "k_cosine").empty());
  CHECK(grasp::test::search_refusal("alpha_deg", "150").empty());
}

TEST_CASE("all three quality weights at zero are refused", "[search]") {
  PluginHost host;
  host.add_search_path(agarre::test::plugin_dir());
  Diagnostics diags;
  host.discover(diags);
  std::string error;
  ComponentHandle search = host.create("grasp.search", error);
  REQUIRE(search);
  for (const char* weight : {"weight_alpha", "weight_beta", "weight_gamma"}) REQUIRE_FALSE(search->set_parameter_text(weight, "0"));
  const Status st = search->configure();
  REQUIRE_FALSE(st);
  CHECK_THAT(st.message, Catch::Contains("weight_alpha"));
}

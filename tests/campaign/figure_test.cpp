// The campaign's figure (bench/campaign campaign_figure.hpp): three panels, and the rates drawn.
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "agarre/campaign/campaign_figure.hpp"

using namespace agarre::campaign;

namespace {

MissionResult mission(const std::string& object, const std::string& method, bool ok, double wall) {
  MissionResult r;
  r.mission.object = object;
  r.mission.method = method;
  r.outcome = ok ? "succeeded" : "failed";
  r.reason = ok ? "object lifted and verified" : "'timeout' in grasp_approach";
  r.wall_time_s = wall;
  return r;
}

}  // namespace

TEST_CASE("the campaign figure has its three panels and shows the rates it is given") {
  const std::vector<std::string> methods{"thesis", "naive"};
  const std::vector<MissionResult> good{mission("disk_40", "thesis", true, 9), mission("l_shape", "thesis", true, 12),
                                        mission("disk_40", "naive", false, 20), mission("l_shape", "naive", true, 15)};
  std::vector<MissionResult> bad = good;
  for (auto& r : bad) r.outcome = "failed";
  const cv::Mat a = campaign_figure("campaign", summarize(good, methods), good, methods);
  const cv::Mat b = campaign_figure("campaign", summarize(bad, methods), bad, methods);
  REQUIRE(a.type() == CV_8UC3);
  CHECK(a.cols == 1100);
  CHECK(a.rows > 3 * 330);
  CHECK(a.size() == b.size());
  // Not a blank page, and other rates draw another picture.
  CHECK(cv::countNonZero(a.reshape(1) != 255) > 1000);
  CHECK(cv::norm(a, b, cv::NORM_L1) > 0.0);
}

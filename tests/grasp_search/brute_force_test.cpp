// The fast search against the brute-force reference (every pair of contour points, the same
// criteria and ordering) on the MPEG-7 dev silhouettes (issue 4). The default run takes every
// 35th image (20 images, a few seconds in Release); [.campaign] runs all 700 and prints the
// numbers recorded in docs/grasp-search.md.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/brute_force_search.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

std::vector<std::filesystem::path> mpeg7_images() {
  std::vector<std::filesystem::path> paths;
  const std::filesystem::path folder = AGARRE_MPEG7_DIR;
  if (!std::filesystem::is_directory(folder)) return paths;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".png") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  return paths;
}

struct Comparison {
  int images = 0;
  int both_ok = 0;
  int optimum_found = 0;    // same failing count and the same quality (1e-9)
  int within_0_1 = 0;       // same failing count, quality within 0.1 of the optimum
  int more_failing = 0;     // the fast search's best fails more tests than the optimum
  int fast_without = 0;     // brute force found a feasible grasp, the fast search none
  double sum_gap = 0.0;     // over same-failing cases
  double max_gap = 0.0;
  int gap_count = 0;

  void add(const SearchResult& result, const BruteForceResult& brute) {
    ++images;
    if (result.status != SearchStatus::ok) {
      fast_without += brute.status == SearchStatus::ok;
      return;
    }
    REQUIRE(brute.status == SearchStatus::ok);
    const GraspEvaluation& fast = result.candidates.front().evaluation;
    const GraspEvaluation& best = brute.best->evaluation;
    // The reference covers every pair the fast search can try: it is never beaten.
    CHECK(!better(fast, best));
    CHECK(fast.quality >= 0.0);
    ++both_ok;
    if (fast.failing > best.failing) {
      ++more_failing;
      return;
    }
    const double gap = fast.quality - best.quality;
    optimum_found += gap <= 1e-9;
    within_0_1 += gap <= 0.1;
    sum_gap += gap;
    max_gap = std::max(max_gap, gap);
    ++gap_count;
  }

  void print(const char* name) const {
    std::cout << std::fixed << std::setprecision(3) << "grasp search (" << name << " refinement) vs brute force on "
              << images << " MPEG-7 images: both found a grasp " << both_ok << ", optimum found " << optimum_found
              << ", within 0.1 " << within_0_1 << ", more failing tests " << more_failing
              << ", fast search found none " << fast_without << ", mean quality gap "
              << (gap_count ? sum_gap / gap_count : 0.0) << ", max gap " << max_gap << "\n";
  }
};

struct Comparisons {
  Comparison neighbourhood, exhaustive;
};

// Every `step`-th image: the largest object, the search with both refinements, the brute force
// over all pairs of points.
Comparisons compare(int step) {
  const auto paths = mpeg7_images();
  INFO("MPEG-7 folder (data/mpeg7-dev): " << AGARRE_MPEG7_DIR);
  REQUIRE(paths.size() >= 700);
  // A gripper that opens to any size: the comparison is about the criteria, not the reach.
  const SearchParams params = test::params_for(1e4);
  SearchParams exhaustive_params = params;
  exhaustive_params.exhaustive_refinement = true;
  GraspSearcher searcher(params), exhaustive(exhaustive_params);
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  SearchResult result;
  Comparisons c;
  for (std::size_t i = 0; i < paths.size(); i += static_cast<std::size_t>(step)) {
    INFO(paths[i].filename().string());
    cv::Mat binary = cv::imread(paths[i].string(), cv::IMREAD_GRAYSCALE);
    REQUIRE(!binary.empty());
    binary = binary > 0;
    REQUIRE(extractor.extract(binary, objects).ok);
    const auto largest = std::max_element(objects.objects.begin(), objects.objects.end(), [](const auto& a, const auto& b) {
      return a.moments.area_px2 < b.moments.area_px2;
    });
    const BruteForceResult brute = brute_force_search(*largest, params);
    searcher.search(*largest, result);
    c.neighbourhood.add(result, brute);
    exhaustive.search(*largest, result);
    c.exhaustive.add(result, brute);
  }
  c.neighbourhood.print("neighbourhood");
  c.exhaustive.print("exhaustive");
  return c;
}

}  // namespace

TEST_CASE("the fast search against the brute force on 20 MPEG-7 images", "[brute_force]") {
  const Comparisons c = compare(35);
  CHECK(c.neighbourhood.images == 20);
  // Regression floors, a little below the numbers measured when this was written
  // (docs/grasp-search.md).
  CHECK(c.neighbourhood.both_ok == 20);
  CHECK(c.neighbourhood.within_0_1 >= 13);
  CHECK(c.exhaustive.optimum_found >= 15);
  CHECK(c.exhaustive.optimum_found >= c.neighbourhood.optimum_found);
}

TEST_CASE("the fast search against the brute force on all 700 MPEG-7 images", "[brute_force][.campaign]") {
  const Comparisons c = compare(1);
  CHECK(c.neighbourhood.images == 700);
}

TEST_CASE("the brute force finds the analytic optimum of a rectangle", "[brute_force]") {
  const auto object = test::rectangle({100, 100, 120, 50});
  const BruteForceResult brute = brute_force_search(object, test::params_for(100.0), 1);
  REQUIRE(brute.status == SearchStatus::ok);
  const GraspEvaluation& e = brute.best->evaluation;
  CHECK(e.failing == 0);
  CHECK(e.opening_px == Approx(49.0).margin(1.0));
  CHECK(e.gamma_px < 1.0);
  const int n = object.external().point_count();
  CHECK(brute.pairs_evaluated == static_cast<std::int64_t>(n) * (n - 1) / 2);
  const BruteForceResult strided = brute_force_search(object, test::params_for(100.0), 3);
  CHECK(strided.pairs_evaluated < brute.pairs_evaluated / 8);
  CHECK_THROWS_WITH(brute_force_search(object, test::params_for(100.0), 0), Catch::Contains("stride"));
}


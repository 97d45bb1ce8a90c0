// --silhouettes (silhouette_objects.hpp): a folder of images becomes object files by the rule,
// those too wide for the gripper are made smaller, and an image with no object is refused with
// a sentence naming it; files that are not images are left alone.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/campaign/silhouette_objects.hpp"
#include "agarre/sim/object_file.hpp"

namespace fs = std::filesystem;
using namespace agarre;

namespace {

fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("agarre_silhouettes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("silhouette images become objects by one rule", "[campaign][silhouettes]") {
  const fs::path images = fresh_folder("images"), objects = fresh_folder("objects");
  cv::Mat bar = cv::Mat::zeros(200, 400, CV_8UC1);
  cv::rectangle(bar, {50, 80}, {350, 120}, 255, cv::FILLED);  // 300 x 40 px: 10 cm x 1.3 cm
  cv::imwrite((images / "bar.png").string(), bar);
  cv::Mat disk = cv::Mat::zeros(300, 300, CV_8UC1);
  cv::circle(disk, {150, 150}, 120, 255, cv::FILLED);  // 10 cm across every way: too wide
  cv::imwrite((images / "big disk.png").string(), disk);
  cv::imwrite((images / "empty.png").string(), cv::Mat::zeros(50, 50, CV_8UC1));
  std::ofstream(images / "notes.txt") << "not an image";

  const campaign::SilhouetteObjects made = campaign::write_silhouette_objects(images, objects);
  REQUIRE(made.objects == std::vector<std::string>{"bar", "big_disk"});
  REQUIRE(made.rejected.size() == 1);
  CHECK_THAT(made.rejected[0], Catch::StartsWith("empty.png: "));
  REQUIRE(made.scaled_down.size() == 1);
  CHECK_THAT(made.scaled_down[0], Catch::StartsWith("big disk.png: longest side 8 cm"));
  CHECK_FALSE(fs::exists(objects / "empty.xml"));

  const sim::ObjectLoad bar_object = sim::load_object_file(objects / "bar.xml");
  REQUIRE(bar_object.model);
  CHECK(bar_object.model->size_m.head<2>().maxCoeff() == Approx(0.10).margin(0.002));
  CHECK(bar_object.model->thickness_m == Approx(campaign::SilhouetteRule{}.thickness_m));
  const sim::ObjectLoad disk_object = sim::load_object_file(objects / "big_disk.xml");
  REQUIRE(disk_object.model);
  CHECK(disk_object.model->min_width_m <= campaign::SilhouetteRule{}.max_min_width_m + 1e-9);
  CHECK(disk_object.model->min_width_m > campaign::SilhouetteRule{}.max_min_width_m - 0.005);
  fs::remove_all(images);
  fs::remove_all(objects);
}

TEST_CASE("a missing silhouette folder is refused by name", "[campaign][silhouettes]") {
  CHECK_THROWS_WITH(campaign::write_silhouette_objects("/nonexistent/silhouettes", fresh_folder("unused")),
                    Catch::Contains("/nonexistent/silhouettes"));
}

// The viewers' drawing library (thesis §6.6): each layer colours the pixels it should and
// leaves the rest alone; side-by-side composition; the frame sink's files, video and refusals.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "agarre/vision/drawing.hpp"
#include "agarre/vision/frame_sink.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/side_by_side.hpp"
#include "test_support.hpp"

namespace {
using namespace agarre::vision;

const cv::Vec3b kBackground(40, 40, 40);

cv::Vec3b bgr(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

bool close_to(const cv::Vec3b& a, const cv::Vec3b& b, int tolerance = 40) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int{a[k]} - int{b[k]}) > tolerance) return false;
  return true;
}

cv::Vec3b at(const cv::Mat& image, const cv::Point2d& p) {
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
}

// Fraction of a contour's points whose pixel has (about) the given colour.
double fraction_coloured(const cv::Mat& image, const Contour& contour, const cv::Scalar& colour) {
  int hits = 0;
  for (const cv::Point2d& p : contour.points) hits += close_to(at(image, p), bgr(colour)) ? 1 : 0;
  return static_cast<double>(hits) / contour.point_count();
}

ObjectList extract(const cv::Mat& binary) {
  ObjectExtractor extractor;
  ObjectList objects;
  const ExtractionResult r = extractor.extract(binary, objects);
  INFO(r.reason);
  REQUIRE(r.ok);
  return objects;
}

cv::Mat canvas(cv::Size size) { return cv::Mat(size, CV_8UC3, cv::Scalar(40, 40, 40)); }

int frames_in_video(const std::string& path, cv::Size& size) {
  cv::VideoCapture capture(path);
  REQUIRE(capture.isOpened());
  int n = 0;
  cv::Mat frame;
  while (capture.read(frame)) {
    size = frame.size();
    ++n;
  }
  return n;
}

std::vector<std::string> index_lines(const std::string& folder) {
  std::ifstream in(folder + "/times.txt");
  REQUIRE(in);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

// Unsets an environment variable for the scope of a test, then puts the old value back.
class ScopedUnsetEnv {
 public:
  explicit ScopedUnsetEnv(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
    ::unsetenv(name);
  }
  ~ScopedUnsetEnv() {
    if (!old_.empty()) ::setenv(name_, old_.c_str(), 1);
  }
  ScopedUnsetEnv(const ScopedUnsetEnv&) = delete;
  ScopedUnsetEnv& operator=(const ScopedUnsetEnv&) = delete;

 private:
  const char* name_;
  std::string old_;
};

}  // namespace

TEST_CASE("to_colour turns grey and BGRA into BGR and refuses other types", "[drawing]") {
  cv::Mat grey(3, 4, CV_8UC1, cv::Scalar(77));
  cv::Mat out;
  to_colour(grey, out);
  REQUIRE(out.type() == CV_8UC3);
  CHECK(out.at<cv::Vec3b>(2, 3) == cv::Vec3b(77, 77, 77));
  const uchar* buffer = out.data;
  to_colour(cv::Mat(3, 4, CV_8UC4, cv::Scalar(1, 2, 3, 4)), out);
  CHECK(out.at<cv::Vec3b>(0, 0) == cv::Vec3b(1, 2, 3));
  CHECK(out.data == buffer);  // same size: the buffer is reused
  CHECK_THROWS_WITH(to_colour(cv::Mat(3, 4, CV_16UC1), out), Catch::Contains("unsupported image type CV_16UC1"));
  CHECK_THROWS_WITH(to_colour(cv::Mat(), out), Catch::Contains("empty"));
}

TEST_CASE("objects are drawn on their contours and nowhere far from them", "[drawing]") {
  cv::Mat binary(120, 160, CV_8UC1, cv::Scalar(0));
  cv::rectangle(binary, cv::Rect(40, 20, 60, 50), cv::Scalar(255), cv::FILLED);  // with a hole
  cv::rectangle(binary, cv::Rect(60, 35, 20, 20), cv::Scalar(0), cv::FILLED);
  cv::rectangle(binary, cv::Rect(0, 85, 30, 25), cv::Scalar(255), cv::FILLED);  // cut by the left border
  const ObjectList objects = extract(binary);
  REQUIRE(objects.objects.size() == 2);
  const ObjectDescription& holed = objects.objects[0];
  const ObjectDescription& cut = objects.objects[1];
  REQUIRE(holed.holes().size() == 1);
  REQUIRE(cut.touches_border);

  DrawingStyle style;
  style.draw_reference_points = false;
  cv::Mat image = canvas(binary.size());
  draw_objects(image, objects, style);
  // Smoothing rounds the corners off the pixel grid: their pixels are only partly coloured.
  CHECK(fraction_coloured(image, holed.external(), style.external_contour) > 0.85);
  CHECK(fraction_coloured(image, holed.holes()[0], style.hole_contour) > 0.85);
  CHECK(fraction_coloured(image, cut.external(), style.border_object) > 0.85);
  CHECK(image.at<cv::Vec3b>(45, 50) == kBackground);   // inside the object, away from its contours
  CHECK(image.at<cv::Vec3b>(10, 150) == kBackground);  // far from every object

  SECTION("reference points are dots on top of the contour") {
    style.draw_reference_points = true;
    draw_objects(image, objects, style);
    const Contour& c = holed.external();
    int dots = 0;
    for (int ref = 0; ref < c.reference_count(); ++ref) dots += close_to(at(image, c.reference_point(ref)), bgr(style.reference_point)) ? 1 : 0;
    CHECK(dots > 0.9 * c.reference_count());
    CHECK(image.at<cv::Vec3b>(10, 150) == kBackground);
  }
}

TEST_CASE("the selected object shows its centroid and inertia axes", "[drawing]") {
  cv::Mat binary(120, 160, CV_8UC1, cv::Scalar(0));
  cv::rectangle(binary, cv::Rect(30, 50, 100, 20), cv::Scalar(255), cv::FILLED);  // long along u
  const ObjectDescription object = extract(binary).objects.at(0);
  REQUIRE(object.moments.axes_defined);
  const cv::Point2d c = object.moments.centroid;
  REQUIRE(c.x == Approx(79.5));
  REQUIRE(c.y == Approx(59.5));

  DrawingStyle style;
  style.draw_reference_points = false;
  cv::Mat image = canvas(binary.size());
  draw_selected_object(image, object, style);
  CHECK(fraction_coloured(image, object.external(), style.selected_object) > 0.8);
  // The minimum-inertia axis runs along u, 2 standard deviations (100 / sqrt(12) px) each
  // way: beyond the ends of the rectangle.
  CHECK(close_to(image.at<cv::Vec3b>(59, 100), bgr(style.min_inertia_axis)));
  CHECK(close_to(image.at<cv::Vec3b>(60, 24), bgr(style.min_inertia_axis)));
  CHECK(image.at<cv::Vec3b>(59, 16) == kBackground);  // 63.5 px from the centroid: past its end
  // The maximum-inertia axis runs along v, 2 * 20 / sqrt(12) = 11.5 px each way.
  CHECK(close_to(image.at<cv::Vec3b>(64, 79), bgr(style.max_inertia_axis)));
  // The cross is an x, 45 degrees from the axes: (83, 63) is 3.5 px along each from the centroid.
  CHECK(close_to(image.at<cv::Vec3b>(63, 83), bgr(style.centroid)));
  CHECK(image.at<cv::Vec3b>(10, 10) == kBackground);

  SECTION("reference points stay visible on top of the highlight") {
    style.draw_reference_points = true;
    draw_selected_object(image, object, style);
    const Contour& outline = object.external();
    int dots = 0;
    for (int ref = 0; ref < outline.reference_count(); ++ref)
      dots += close_to(at(image, outline.reference_point(ref)), bgr(style.reference_point)) ? 1 : 0;
    CHECK(dots > 0.9 * outline.reference_count());
  }
  SECTION("without axes only the cross marks the centroid") {
    DrawingStyle no_axes;
    no_axes.draw_axes = false;
    cv::Mat plain = canvas(binary.size());
    draw_selected_object(plain, object, no_axes);
    CHECK(plain.at<cv::Vec3b>(59, 100) == kBackground);
    CHECK(close_to(plain.at<cv::Vec3b>(63, 83), bgr(style.centroid)));
  }
}

TEST_CASE("the region of interest is outlined, and an empty one draws nothing", "[drawing]") {
  const DrawingStyle style;
  cv::Mat image = canvas({100, 80});
  draw_region_of_interest(image, {}, style);
  CHECK(cv::countNonZero(image.reshape(1) != 40) == 0);
  draw_region_of_interest(image, cv::Rect(10, 20, 50, 30), style);
  CHECK(image.at<cv::Vec3b>(35, 10) == bgr(style.region_of_interest));  // left edge
  CHECK(image.at<cv::Vec3b>(49, 40) == bgr(style.region_of_interest));  // bottom edge: row 20 + 30 - 1
  CHECK(image.at<cv::Vec3b>(35, 35) == kBackground);                     // inside
  CHECK(image.at<cv::Vec3b>(50, 40) == kBackground);                     // just outside
  cv::Mat grey(10, 10, CV_8UC1);
  CHECK_THROWS_WITH(draw_region_of_interest(grey, cv::Rect(1, 1, 3, 3), style), Catch::Contains("must be BGR"));
}

TEST_CASE("the caption is written on a translucent band at the top-left corner", "[drawing]") {
  const DrawingStyle style;
  cv::Mat image(120, 200, CV_8UC3, cv::Scalar(200, 200, 200));
  const std::vector<std::string> lines{"left  cycle 3", "objects: 2"};
  draw_caption(image, lines, style);
  const cv::Vec3b dimmed = image.at<cv::Vec3b>(1, 1);
  CHECK(int{dimmed[0]} == Approx(200 * (1 - style.caption_band_opacity)).margin(1));
  CHECK(image.at<cv::Vec3b>(110, 190) == cv::Vec3b(200, 200, 200));
  cv::Mat band = image(cv::Rect(0, 0, 100, 30));
  cv::Mat text_mask;
  cv::inRange(band, cv::Scalar(180, 180, 180), cv::Scalar(255, 255, 255), text_mask);
  CHECK(cv::countNonZero(text_mask) > 20);  // white text on the dark band
}

TEST_CASE("side_by_side places the views left to right, gap and padding in the background", "[drawing]") {
  const cv::Mat grey(30, 40, CV_8UC1, cv::Scalar(100));
  const cv::Mat colour(20, 50, CV_8UC3, cv::Scalar(1, 2, 3));
  const std::vector<cv::Mat> views{grey, colour};
  cv::Mat out;
  side_by_side(views, 4, out);
  REQUIRE(out.size() == cv::Size(94, 30));
  REQUIRE(out.type() == CV_8UC3);
  CHECK(out.at<cv::Vec3b>(29, 39) == cv::Vec3b(100, 100, 100));
  CHECK(out.at<cv::Vec3b>(10, 41) == cv::Vec3b(64, 64, 64));  // the gap
  CHECK(out.at<cv::Vec3b>(19, 44) == cv::Vec3b(1, 2, 3));
  CHECK(out.at<cv::Vec3b>(19, 93) == cv::Vec3b(1, 2, 3));
  CHECK(out.at<cv::Vec3b>(25, 60) == cv::Vec3b(64, 64, 64));  // below the shorter view
  const uchar* buffer = out.data;
  side_by_side(views, 4, out);
  CHECK(out.data == buffer);

  const std::vector<cv::Mat> greys{grey, grey};
  side_by_side(greys, 0, out);
  CHECK(out.type() == CV_8UC1);
  CHECK(out.size() == cv::Size(80, 30));
  const std::vector<cv::Mat> left_only{grey, cv::Mat()};
  side_by_side(left_only, 4, out);
  CHECK(out.size() == cv::Size(40, 30));
  CHECK_THROWS_WITH(side_by_side(views, -1, out), Catch::Contains("gap_px must be >= 0"));
  const std::vector<cv::Mat> wrong{cv::Mat(4, 4, CV_32FC1)};
  CHECK_THROWS_WITH(side_by_side(wrong, 0, out), Catch::Contains("image 0 has unsupported type CV_32FC1"));
}

TEST_CASE("the frame sink writes numbered PNGs, their times and a video of the same frames", "[drawing][frame sink]") {
  const std::string dir = agarre::test::scratch_dir("frame_sink");
  FrameSinkOptions options;
  options.folder = dir + "/frames";
  options.video = dir + "/video/run.avi";
  options.window = WindowMode::off;
  FrameSink sink;
  const auto problem = sink.open(options);
  REQUIRE_FALSE(problem);
  constexpr int kFrames = 7;
  for (int k = 0; k < kFrames; ++k) {
    cv::Mat frame(48, 64, CV_8UC1, cv::Scalar(20 * k));
    CHECK(sink.write(frame, 0.25 * k).empty());
  }
  CHECK(sink.write(cv::Mat(48, 64, CV_8UC1), 1.0).find("not after the previous frame's") != std::string::npos);
  CHECK(sink.frames_written() == kFrames);
  const std::string summary = sink.summary();
  sink.close();
  CHECK_THAT(summary, Catch::StartsWith("wrote 7 frame(s): PNG files"));

  const std::vector<std::string> lines = index_lines(options.folder);
  REQUIRE(lines.size() == kFrames);
  CHECK(lines[0] == "frame_000000.png 0.000000");
  CHECK(lines[6] == "frame_000006.png 1.500000");
  const cv::Mat back = cv::imread(options.folder + "/frame_000003.png", cv::IMREAD_UNCHANGED);
  REQUIRE(back.type() == CV_8UC1);
  CHECK(back.at<uchar>(10, 10) == 60);

  cv::Size size;
  CHECK(frames_in_video(options.video, size) == kFrames);
  CHECK(size == cv::Size(64, 48));
  CHECK_FALSE(std::filesystem::exists(dir + "/video/.run.probe.avi"));  // the codec probe is removed
}

TEST_CASE("an .mp4 video is written with the mp4v codec", "[drawing][frame sink]") {
  const std::string dir = agarre::test::scratch_dir("frame_sink_mp4");
  FrameSinkOptions options;
  options.video = dir + "/run.MP4";  // the extension is read case-insensitively
  options.window = WindowMode::off;
  FrameSink sink;
  const auto problem = sink.open(options);
  INFO((problem ? problem->message : std::string()));
  REQUIRE_FALSE(problem);
  for (int k = 0; k < 4; ++k) CHECK(sink.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(40 * k, 0, 0)), k).empty());
  sink.close();
  cv::Size size;
  CHECK(frames_in_video(options.video, size) == 4);
  CHECK(size == cv::Size(64, 48));
}

TEST_CASE("a frame of another size is resized into the video's size", "[drawing][frame sink]") {
  const std::string dir = agarre::test::scratch_dir("frame_sink_resize");
  FrameSinkOptions options;
  options.video = dir + "/run.avi";
  options.window = WindowMode::off;
  FrameSink sink;
  REQUIRE_FALSE(sink.open(options));
  CHECK(sink.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 255)), 0.0).empty());
  CHECK(sink.write(cv::Mat(100, 30, CV_8UC4, cv::Scalar(0, 255, 0, 255)), 0.1).empty());
  CHECK(sink.resized_frames() == 1);
  CHECK_THAT(sink.summary(), Catch::Contains("1 frame(s) of another size resized to fit"));
  sink.close();
  cv::Size size;
  CHECK(frames_in_video(options.video, size) == 2);
  CHECK(size == cv::Size(64, 48));
}

TEST_CASE("the frame sink refuses bad options, naming the option and the path", "[drawing][frame sink][bad input]") {
  const std::string dir = agarre::test::scratch_dir("frame_sink_bad");
  FrameSinkOptions options;
  options.window = WindowMode::off;

  // check() writes nothing (agarre validate): a folder under a file is refused from the path alone.
  const std::string file = agarre::test::write_file(dir + "/a_file", "x");
  options.folder = file + "/frames";
  auto problem = FrameSink::check(options);
  REQUIRE(problem);
  CHECK(problem->option == "folder");
  CHECK(problem->message == "cannot create the frame folder '" + file + "/frames': '" + file + "' is not a folder");
  CHECK_FALSE(std::filesystem::exists(dir + "/never"));
  options.folder = dir + "/never/made";
  CHECK_FALSE(FrameSink::check(options));
  CHECK_FALSE(std::filesystem::exists(dir + "/never"));
  // Only open() creates folders, and finds what only trying tells (/proc takes no folder, even for root).
  options.folder = "/proc/agarre";
  FrameSink trial;
  problem = trial.open(options);
  REQUIRE(problem);
  CHECK(problem->option == "folder");
  CHECK_THAT(problem->message, Catch::StartsWith("cannot create the frame folder '/proc/agarre'"));

  options.folder = dir;
  options.video = dir + "/run.xyz";
  problem = FrameSink::check(options);
  REQUIRE(problem);
  CHECK(problem->option == "video");
  CHECK(problem->message == "'" + dir + "/run.xyz' has the extension '.xyz': use .avi (MJPG) or .mp4 (mp4v)");

  options.video = "/proc/agarre/run.avi";
  problem = trial.open(options);
  REQUIRE(problem);
  CHECK(problem->option == "video");
  CHECK_THAT(problem->message, Catch::StartsWith("cannot create the video folder '/proc/agarre'"));

  options.video.clear();
  options.prefix = "sub/frame_";
  problem = FrameSink::check(options);
  REQUIRE(problem);
  CHECK(problem->option == "prefix");

  options.prefix = "frame_";
  options.window = WindowMode::on;
  {
    ScopedUnsetEnv display("DISPLAY");
    ScopedUnsetEnv wayland("WAYLAND_DISPLAY");
    problem = FrameSink::check(options);
    REQUIRE(problem);
    CHECK(problem->option == "window");
    CHECK_THAT(problem->message, Catch::Contains("neither DISPLAY nor WAYLAND_DISPLAY is set"));
    options.window = WindowMode::automatic;
    FrameSink sink;
    REQUIRE_FALSE(sink.open(options));  // auto without a display: files only
    CHECK_FALSE(sink.window_open());
  }

  FrameSink closed;
  CHECK(closed.write(cv::Mat(4, 4, CV_8UC1), 0.0) == "the frame sink is not open");
}

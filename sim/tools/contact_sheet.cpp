// agarre-sim-contact-sheet: draws every object of an object library (thesis §1.2.1 shapes) in a
// grid, all at one scale, with its name, size, mass and convex piece count, to a PNG.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/sim/object_file.hpp"
#include "agarre/sim/polygon_ops.hpp"

namespace {

using agarre::sim::ObjectModel;
using agarre::sim::Ring;

struct Layout {
  int columns = 6;
  int cell_px = 220;        // square drawing area of one object
  int caption_px = 44;      // two text lines under it
  double cell_m = 0.16;     // the drawing area's side in metres (every object at the same scale)
  int header_px = 40;
};

std::vector<cv::Point> to_pixels(const Ring& ring, const cv::Point2d& centre, double px_per_m) {
  std::vector<cv::Point> points;
  for (const Eigen::Vector2d& p : ring) {
    // Image rows go down, the object's y goes up: flip so that the drawing is not mirrored.
    points.emplace_back(static_cast<int>(std::lround(centre.x + p.x() * px_per_m)),
                        static_cast<int>(std::lround(centre.y - p.y() * px_per_m)));
  }
  return points;
}

void draw_object(cv::Mat& sheet, const ObjectModel& object, cv::Rect cell, const Layout& layout) {
  const double px_per_m = layout.cell_px / layout.cell_m;
  // The bounding box in the middle of the cell; the object frame's origin (the centre of mass's
  // projection) is marked.
  const agarre::sim::BoundingBox box = agarre::sim::bounding_box(object.shape.outer);
  const Eigen::Vector2d middle = (box.min + box.max) / 2.0;
  const cv::Point2d centre(cell.x + layout.cell_px / 2.0 - middle.x() * px_per_m,
                           cell.y + layout.cell_px / 2.0 + middle.y() * px_per_m);
  // The shape: filled outline, holes cut out (fillPoly's even-odd rule), then the collision pieces.
  std::vector<std::vector<cv::Point>> rings{to_pixels(object.shape.outer, centre, px_per_m)};
  for (const Ring& hole : object.shape.holes) rings.push_back(to_pixels(hole, centre, px_per_m));
  cv::fillPoly(sheet, rings, cv::Scalar(150, 190, 225), cv::LINE_AA);
  for (const auto& piece : object.pieces) {
    const std::vector<std::vector<cv::Point>> edges{to_pixels(piece.vertices, centre, px_per_m)};
    cv::polylines(sheet, edges, true, cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
  }
  cv::polylines(sheet, rings, true, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  cv::drawMarker(sheet, centre, cv::Scalar(40, 40, 200), cv::MARKER_CROSS, 8, 1);  // centre of mass
  char line[160];
  const int text_y = cell.y + layout.cell_px + 16;
  cv::putText(sheet, object.name, {cell.x + 6, text_y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  std::snprintf(line, sizeof line, "%.1f x %.1f x %.1f cm, %.0f g, %zu pc", object.size_m.x() * 100, object.size_m.y() * 100,
                object.size_m.z() * 100, object.mass.mass_kg * 1000, object.pieces.size());
  cv::putText(sheet, line, {cell.x + 6, text_y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(70, 70, 70), 1, cv::LINE_AA);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Draws the simulation's object library to a PNG (name, size, mass, collision pieces)"};
  std::string objects_dir = AGARRE_SIM_OBJECTS_DIR;
  std::string output = "sim_objects.png";
  Layout layout;
  app.add_option("--objects", objects_dir, "folder of object files")->check(CLI::ExistingDirectory)->capture_default_str();
  app.add_option("-o,--output", output, "PNG file to write")->capture_default_str();
  app.add_option("--columns", layout.columns, "objects per row")->check(CLI::Range(1, 20))->capture_default_str();
  app.add_option("--cell-px", layout.cell_px, "side of one object's drawing, pixels")->check(CLI::Range(60, 1000))->capture_default_str();
  app.add_option("--cell-m", layout.cell_m, "side of one object's drawing, metres")->check(CLI::Range(0.01, 2.0))->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const agarre::sim::ObjectLibrary library = agarre::sim::load_object_library(objects_dir);
  for (const std::string& error : library.errors) std::cerr << error << "\n";
  if (library.objects.empty()) {
    std::cerr << objects_dir << ": no object to draw\n";
    return 1;
  }
  const int count = static_cast<int>(library.objects.size());
  const int rows = (count + layout.columns - 1) / layout.columns;
  const int cell_h = layout.cell_px + layout.caption_px;
  cv::Mat sheet(layout.header_px + rows * cell_h, layout.columns * layout.cell_px, CV_8UC3, cv::Scalar(255, 255, 255));
  char header[200];
  std::snprintf(header, sizeof header, "agarre sim object library: %d objects, each cell %.0f x %.0f cm (+: centre of mass, light lines: collision pieces)",
                count, layout.cell_m * 100, layout.cell_m * 100);
  cv::putText(sheet, header, {8, 26}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (int i = 0; i < count; ++i) {
    const cv::Rect cell((i % layout.columns) * layout.cell_px, layout.header_px + (i / layout.columns) * cell_h,
                        layout.cell_px, cell_h);
    cv::rectangle(sheet, cell, cv::Scalar(220, 220, 220), 1);
    draw_object(sheet, library.objects[static_cast<std::size_t>(i)], cell, layout);
  }
  if (!cv::imwrite(output, sheet, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    std::cerr << output << ": cannot write the image\n";
    return 1;
  }
  std::cout << "wrote " << output << " (" << count << " objects)\n";
  return library.errors.empty() ? 0 : 1;
}

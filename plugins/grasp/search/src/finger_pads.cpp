#include "agarre/grasp/finger_pads.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace agarre::grasp {

namespace {
// cv::fillPoly's fixed point: contour points are sub-pixel (pixel centres at integers).
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;
// The grid's cell side, px: a pad of a few tens of pixels spans a few cells each way.
constexpr int kCell = 8;
}  // namespace

void PadChecker::set_object(const vision::ObjectDescription& object) {
  double low_x = 0.0, low_y = 0.0, high_x = -1.0, high_y = -1.0;
  bool first = true;
  for (const vision::Contour& contour : object.contours)
    for (const cv::Point2d& p : contour.points) {
      low_x = first ? p.x : std::min(low_x, p.x), high_x = first ? p.x : std::max(high_x, p.x);
      low_y = first ? p.y : std::min(low_y, p.y), high_y = first ? p.y : std::max(high_y, p.y);
      first = false;
    }
  origin_ = {static_cast<int>(std::floor(low_x)) - 1, static_cast<int>(std::floor(low_y)) - 1};
  const cv::Size size(static_cast<int>(std::ceil(high_x)) - origin_.x + 2,
                      static_cast<int>(std::ceil(high_y)) - origin_.y + 2);
  mask_.create(first ? cv::Size(0, 0) : size);
  mask_.setTo(0);
  points_.clear();
  cell_start_.assign(1, 0);
  cells_x_ = cells_y_ = 0;
  if (first) return;
  // One fillPoly over every contour: its crossing rule leaves the holes empty.
  std::vector<std::vector<cv::Point>> polygons(object.contours.size());
  for (std::size_t c = 0; c < object.contours.size(); ++c)
    for (const cv::Point2d& p : object.contours[c].points)
      polygons[c].emplace_back(static_cast<int>(std::lround((p.x - origin_.x) * kScale)),
                               static_cast<int>(std::lround((p.y - origin_.y) * kScale)));
  cv::fillPoly(mask_, polygons, cv::Scalar(255), cv::LINE_8, kShift);
  // fillPoly leaves out part of the outline's own pixels; the contour points are the object's.
  cv::polylines(mask_, polygons, true, cv::Scalar(255), 1, cv::LINE_8, kShift);

  // A counting sort of the contour points by cell.
  cells_x_ = size.width / kCell + 1;
  cells_y_ = size.height / kCell + 1;
  const auto cell_of = [&](const cv::Point2d& p) {
    const int x = std::clamp(static_cast<int>(p.x - origin_.x) / kCell, 0, cells_x_ - 1);
    const int y = std::clamp(static_cast<int>(p.y - origin_.y) / kCell, 0, cells_y_ - 1);
    return y * cells_x_ + x;
  };
  cell_start_.assign(static_cast<std::size_t>(cells_x_) * cells_y_ + 1, 0);
  for (const vision::Contour& contour : object.contours)
    for (const cv::Point2d& p : contour.points) ++cell_start_[cell_of(p) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  points_.resize(cell_start_.back());
  std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
  for (const vision::Contour& contour : object.contours)
    for (const cv::Point2d& p : contour.points) points_[next[cell_of(p)]++] = p;
}

bool PadChecker::covers(cv::Point2d p) const {
  const int x = static_cast<int>(std::lround(p.x)) - origin_.x;
  const int y = static_cast<int>(std::lround(p.y)) - origin_.y;
  return x >= 0 && y >= 0 && x < mask_.cols && y < mask_.rows && mask_(y, x) != 0;
}

bool PadChecker::pad_clear(cv::Point2d contact, cv::Point2d other, const GripperModel& gripper) const {
  cv::Point2d out = contact - other;  // the finger closes along -out onto the contact
  const double length = std::hypot(out.x, out.y);
  if (!(length > 0.0)) return false;
  out /= length;
  const cv::Point2d across(-out.y, out.x);
  const double near = kPadContactDepth_px, far = gripper.pad_reach_px, half = 0.5 * gripper.pad_width_px;
  if (far <= near) return true;
  // No contour point in the rectangle: it is all outside the silhouette or all inside.
  if (covers(contact + out * (0.5 * (near + far)))) return false;
  const cv::Point2d corners[] = {contact + out * near + across * half, contact + out * near - across * half,
                                 contact + out * far + across * half, contact + out * far - across * half};
  double low_x = corners[0].x, high_x = low_x, low_y = corners[0].y, high_y = low_y;
  for (const cv::Point2d& c : corners) {
    low_x = std::min(low_x, c.x), high_x = std::max(high_x, c.x);
    low_y = std::min(low_y, c.y), high_y = std::max(high_y, c.y);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor((low_x - origin_.x) / kCell)));
  const int x1 = std::min(cells_x_ - 1, static_cast<int>(std::floor((high_x - origin_.x) / kCell)));
  const int y0 = std::max(0, static_cast<int>(std::floor((low_y - origin_.y) / kCell)));
  const int y1 = std::min(cells_y_ - 1, static_cast<int>(std::floor((high_y - origin_.y) / kCell)));
  for (int y = y0; y <= y1; ++y)
    for (int i = cell_start_[y * cells_x_ + x0]; i < cell_start_[y * cells_x_ + x1 + 1]; ++i) {
      const cv::Point2d d = points_[i] - contact;
      const double along = d.dot(out);
      if (along > near && along <= far && std::abs(d.dot(across)) <= half) return false;
    }
  return true;
}
}  // namespace agarre::grasp

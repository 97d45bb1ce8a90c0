// The generic grasp description (thesis §5.2.5, table 5.1): the same grasp in location
// coordinates, RRP coordinates and relative to the second-order moments, kept coherent, with
// the grasp type, the object it was computed on and the gripper it was computed for.
#pragma once

#include <optional>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/grasp_type.hpp"
#include "agarre/grasp/gripper.hpp"
#include "agarre/grasp/object_frame.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

// Relative location of the grasp line with respect to the object frame (object_frame()).
// Distances are divided by sqrt(area) (see docs/grasp-search.md: the thesis divides by the
// area, which is not scale-invariant). The grasp line is directed from point 1 to point 2.
struct RelativeLocation {
  // distC: where the grasp line crosses Imin, from the centroid along Imin. When the line is
  // (nearly) parallel to Imin it crosses Imax instead, measured along Imax (crosses_max_axis).
  double dist_c = 0.0;
  double angle_w_imin_deg = 0.0;  // angleWImin: from Imin to the grasp line, clockwise on the screen, (-180, 180]
  double dist_gp1 = 0.0;          // distGP1, distGP2: from the crossing to each point, along the line
  double dist_gp2 = 0.0;
  bool crosses_max_axis = false;
};

class GraspDescription {
 public:
  // The type is derived from the contour normals at the points (k from the gripper's finger
  // width). nullopt when a point is not on the object or the two points coincide.
  static std::optional<GraspDescription> from_location(vision::ObjectDescription object, GripperModel gripper,
                                                       vision::LocationCoord first, vision::LocationCoord second);
  static std::optional<GraspDescription> from_rrp(vision::ObjectDescription object, GripperModel gripper,
                                                  vision::RrpCoord first, vision::RrpCoord second);
  // The contour points nearest to the two points the relative location names.
  static std::optional<GraspDescription> from_relative(vision::ObjectDescription object, GripperModel gripper,
                                                       const RelativeLocation& relative);

  // Each setter updates every representation; on invalid input it returns false and leaves
  // the description unchanged.
  bool set_location(vision::LocationCoord first, vision::LocationCoord second);
  bool set_rrp(vision::RrpCoord first, vision::RrpCoord second);
  bool set_relative(const RelativeLocation& relative);

  vision::LocationCoord location1() const { return location1_; }  // C1, P1
  vision::LocationCoord location2() const { return location2_; }  // C2, P2
  vision::RrpCoord rrp1() const { return rrp1_; }                 // C1, Ref1, Interp1
  vision::RrpCoord rrp2() const { return rrp2_; }                 // C2, Ref2, Interp2
  const RelativeLocation& relative() const { return relative_; }
  GraspType type() const { return type_; }
  cv::Point2d point1() const { return point1_; }
  cv::Point2d point2() const { return point2_; }
  const vision::ObjectDescription& object() const { return object_; }
  const ObjectFrame& frame() const { return frame_; }
  const GripperModel& gripper() const { return gripper_; }

 private:
  GraspDescription(vision::ObjectDescription object, GripperModel gripper);
  bool update_from_location(vision::LocationCoord first, vision::LocationCoord second);

  vision::ObjectDescription object_;
  GripperModel gripper_;
  ObjectFrame frame_;
  vision::LocationCoord location1_, location2_;
  vision::RrpCoord rrp1_, rrp2_;
  RelativeLocation relative_;
  GraspType type_ = GraspType::squeezing;
  cv::Point2d point1_, point2_;
};

// Relative location of a directed grasp line p1 -> p2 in a frame; nullopt when p1 == p2.
std::optional<RelativeLocation> relative_location(const ObjectFrame& frame, cv::Point2d p1, cv::Point2d p2);
// The two points a relative location names (inverse of relative_location()).
std::pair<cv::Point2d, cv::Point2d> points_of(const ObjectFrame& frame, const RelativeLocation& relative);
// Location coordinates of the contour point nearest to `point` (any contour); nullopt when the
// object has no points.
std::optional<vision::LocationCoord> nearest_contour_point(const vision::ObjectDescription& object, cv::Point2d point);

}  // namespace agarre::grasp

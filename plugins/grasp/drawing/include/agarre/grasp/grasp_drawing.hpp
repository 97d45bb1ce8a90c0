// The grasp layer of the data viewers (thesis §6.6), drawn like figures 5.7 and 5.10: the
// grasp regions as coloured runs along the contours, every candidate grasp as a thin double
// arrow between its contacts (one colour for squeezing, one for expansion), the selected grasp
// as a thick one, a caption with its evaluation and a legend. Each function draws onto a BGR
// image in full-image pixels.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "agarre/grasp/search_summary.hpp"

namespace agarre::grasp {

// Colours are BGR; docs/grasp-search.md has the legend.
struct GraspDrawingStyle {
  // Regions cycle through these so that neighbouring regions stay apart.
  std::array<cv::Scalar, 6> region_palette{cv::Scalar(0, 230, 0), cv::Scalar(255, 255, 0), cv::Scalar(0, 255, 255),
                                           cv::Scalar(255, 0, 255), cv::Scalar(150, 255, 150), cv::Scalar(255, 190, 120)};
  cv::Scalar squeezing{0, 140, 255};   // orange: fingers closing on the object
  cv::Scalar expansion{255, 120, 0};   // blue: fingers opening in a hole or a concavity
  cv::Scalar selected{0, 0, 255};      // red: the selected grasp
  cv::Scalar contact{255, 255, 255};   // white: the selected grasp's contact points
  cv::Scalar legend_text{255, 255, 255};
  cv::Scalar legend_band{0, 0, 0};
  double legend_band_opacity = 0.6;
  double legend_font_scale = 0.35;  // of cv::FONT_HERSHEY_SIMPLEX
  int region_thickness_px = 3;
  int candidate_thickness_px = 1;
  int selected_thickness_px = 3;
  double arrow_head_px = 7.0;     // length of each arrow head along the line
  double contact_radius_px = 3.0;
};

// Each region's points as an open polyline, colours cycling through the palette.
void draw_grasp_regions(cv::Mat& bgr, const GraspCandidates& candidates, const GraspDrawingStyle& style = {});

// The first `max_count` candidates (best first; max_count < 0: all) as thin double arrows,
// coloured by grasp type. The best is drawn last, on top.
void draw_candidate_grasps(cv::Mat& bgr, const GraspCandidates& candidates, int max_count,
                           const GraspDrawingStyle& style = {});

// A thick double arrow in the selected colour with a dot at each contact.
void draw_selected_grasp(cv::Mat& bgr, const SelectedGrasp& grasp, const GraspDrawingStyle& style = {});

// A double arrow p1 <-> p2 with heads of style.arrow_head_px (shorter lines get shorter
// heads); sub-pixel placed, anti-aliased.
void draw_double_arrow(cv::Mat& bgr, cv::Point2d p1, cv::Point2d p2, const cv::Scalar& colour, int thickness_px,
                       const GraspDrawingStyle& style = {});

// Caption lines, short enough for a 256 px image: the search's outcome with the number of
// regions and candidates (when `candidates` is given), and the selected grasp's type,
// quality, failing tests and criteria ("none" when null). Appends to `lines`.
void grasp_caption(const GraspCandidates* candidates, const SelectedGrasp* grasp, std::vector<std::string>& lines);

// The meaning of the colours, at the bottom-left corner on a translucent band.
void draw_grasp_legend(cv::Mat& bgr, const GraspDrawingStyle& style = {});

}  // namespace agarre::grasp

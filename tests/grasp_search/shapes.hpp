// Analytic test shapes drawn into binary images and described by the perception library's
// extractor, so that the tests see the contours the grasp search sees in use.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/grasp/grasp_evaluation.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp::test {

cv::Mat blank(int width = 400, int height = 400);
// The largest object of a binary image (REQUIREs that there is one).
vision::ObjectDescription describe(const cv::Mat& binary);

vision::ObjectDescription rectangle(cv::Rect rect);
vision::ObjectDescription disk(cv::Point centre, int radius);
vision::ObjectDescription ring(cv::Point centre, int outer_radius, int inner_radius);
vision::ObjectDescription polygon(const std::vector<cv::Point>& vertices);

// Search parameters for a gripper of the given opening range and finger width (px).
SearchParams params_for(double max_opening_px, double finger_width_px = 10.0, double min_opening_px = 0.0);

// Nguyen's two-finger force closure, checked independently of the library's normals: the
// normal at each contact is taken across the chord p_{i-k} p_{i+k}, turned towards the object
// by a point-in-silhouette test; each finger pushes along the grasp line into the object; the
// two pushes must be opposed and each inside its friction cone of half-angle atan(mu).
bool force_closure(const vision::ObjectDescription& object, vision::LocationCoord first,
                   vision::LocationCoord second, double mu, int k);

}  // namespace agarre::grasp::test

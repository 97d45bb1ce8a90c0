// The picture of a campaign (docs/campaign.md): per method, the success rate with its 95 % Wilson
// interval; per object, the thesis method's rate and interval; the wall time of every mission,
// sorted, one line per method. Drawn with the mission report's charts (OpenCV, no Python).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/campaign/results.hpp"

namespace agarre::campaign {

// An 8-bit BGR figure; `title` above the panels.
cv::Mat campaign_figure(const std::string& title, const Summary& summary, const std::vector<MissionResult>& results,
                        const std::vector<std::string>& methods);

}  // namespace agarre::campaign

#include "agarre/grasp/search_summary.hpp"

#include <cstdio>

namespace agarre::grasp {

std::vector<std::string> evaluation_lines(const SelectedGrasp& grasp) {
  const GraspEvaluation& e = grasp.evaluation;
  char text[200];
  std::vector<std::string> lines;
  std::snprintf(text, sizeof text, "%s, quality %.3f, %d/5 fail", std::string(to_string(grasp.type)).c_str(), e.quality,
                e.failing);
  lines.emplace_back(text);
  std::snprintf(text, sizeof text, "a1 %.0f a2 %.0f b1 %.1f b2 %.1f", e.alpha1_deg, e.alpha2_deg, e.beta1_deg, e.beta2_deg);
  lines.emplace_back(text);
  std::snprintf(text, sizeof text, "g %.1f px, opening %.1f px", e.gamma_px, e.opening_px);
  lines.emplace_back(text);
  return lines;
}

}  // namespace agarre::grasp

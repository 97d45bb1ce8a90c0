// The files a campaign mission gets (issue 8; docs/sim.md "Scene file"): its scene, with the
// object's placement and friction and a <variation> for the perturbations drawn from the
// mission's seed, and, with the calibration perturbation, a rough stereo calibration for the
// perception and control side (the renderer keeps the true one: the scene names none).
#pragma once

#include <string>
#include <vector>

#include "agarre/campaign/plan.hpp"

namespace agarre::campaign {

struct SceneSetup {
  std::string robot_mode = "arm";             // arm or floating (agarre-campaign --robot)
  std::string objects_dir;                    // absolute folder of the object files
  std::string distractors_dir;                // absolute folder of the distractors' files; empty: objects_dir
  std::vector<std::string> distractors{"disk_40", "washer_40", "hex_nut"};
  int render_threads = 2;
};

std::string scene_xml(const Mission& mission, const Perturbations& perturbations, const SceneSetup& setup);

// The simulated head (plugins/vision/camera/data/sim_stereo_head.xml) with every camera's focal
// length off by up to 3 %, its principal point by up to 4 px, its position on the gripper by up
// to 3 mm per axis and its turn about the optical axis by up to 0.01 rad, drawn from the
// mission's seed.
std::string rough_calibration_xml(const Mission& mission);

}  // namespace agarre::campaign

// Scene and calibration files of the campaign's missions (scene_writer.hpp).
#include "agarre/campaign/scene_writer.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace agarre::campaign {
namespace {

std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

}  // namespace

std::string scene_xml(const Mission& m, const Perturbations& p, const SceneSetup& setup) {
  const bool floating = setup.robot_mode == "floating";
  std::string x;
  x += "<?xml version=\"1.0\"?>\n";
  x += "<!-- Written by agarre-campaign: mission " + m.scene_id() + ", perturbations " + to_string(p) + " -->\n";
  x += "<scene version=\"1\" name=\"campaign " + m.scene_id() + "\" seed=\"" + std::to_string(m.seed) + "\">\n";
  x += "  <physics time_step_s=\"0.004\" solver_iterations=\"150\"/>\n";
  x += "  <table size_x_m=\"1.4\" size_y_m=\"1.0\" centre_x_m=\"0.35\" centre_y_m=\"0\" friction=\"0.8\" grey=\"0.3\"\n"
       "         texture=\"noise\" texture_contrast=\"0.25\" texture_scale_m=\"0.03\"/>\n";
  // The default scenes' start: the tcp above the nominal object position (pre-positioning centres it).
  x += std::string("  <robot mode=\"") + (floating ? "floating" : "arm") + "\" start_tcp_m=\"0.45 0 " + (floating ? "0.30" : "0.35") + "\"/>\n";
  x += "  <gripper start_opening_m=\"0.09\" max_force_n=\"6\"/>\n";
  x += "  <stereo_head noise_sigma=\"1\" render_threads=\"" + std::to_string(setup.render_threads) + "\"/>\n";
  x += "  <object file=\"" + setup.objects_dir + "/" + m.object + ".xml\" x_m=\"" + number(m.placement.x_m) + "\" y_m=\"" +
       number(m.placement.y_m) + "\" yaw_rad=\"" + number(m.placement.yaw_rad) + "\"";
  if (m.friction) x += " friction=\"" + number(*m.friction) + "\"";
  x += "/>\n";
  if (p.lighting || p.pose_noise || p.distractors) {
    x += "  <variation";
    if (p.pose_noise) x += " position_m=\"0.01\" yaw_rad=\"0.1\"";
    if (p.lighting)
      x += " light_intensity=\"-0.2 0.2\" light_tilt_rad=\"0 0.3\" texture_contrast=\"-0.1 0.1\" noise_sigma=\"0 1.5\" exposure=\"0.85 1.15\"";
    if (p.distractors && !setup.distractors.empty()) {
      x += " distractors=\"0 2\">\n";
      const std::string& folder = setup.distractors_dir.empty() ? setup.objects_dir : setup.distractors_dir;
      for (const std::string& d : setup.distractors) x += "    <distractor file=\"" + folder + "/" + d + ".xml\"/>\n";
      x += "  </variation>\n";
    } else {
      x += "/>\n";
    }
  }
  x += "</scene>\n";
  return x;
}

std::string rough_calibration_xml(const Mission& m) {
  std::uint64_t state = m.seed ^ 0xca11b4a7e0000000ULL;
  struct Camera {
    const char* name;
    double tx_m;
  };
  std::string cameras;
  double tx[2] = {0.0, 0.0};
  int k = 0;
  for (const Camera& c : {Camera{"left", 0.03}, Camera{"right", -0.03}}) {
    const double f_m = 0.004 * (1.0 + uniform(state, -0.03, 0.03));
    const double u0 = 319.5 + uniform(state, -4.0, 4.0);
    const double v0 = 239.5 + uniform(state, -4.0, 4.0);
    tx[k] = c.tx_m + uniform(state, -0.003, 0.003);
    const double ty = 0.05 + uniform(state, -0.003, 0.003);
    const double tz = 0.1 + uniform(state, -0.003, 0.003);
    const double alpha = uniform(state, -0.01, 0.01);
    cameras += std::string("  <camera name=\"") + c.name + "\">\n";
    cameras += "    <intrinsics u0_px=\"" + number(u0) + "\" v0_px=\"" + number(v0) + "\" f_m=\"" + number(f_m) +
               "\" ku=\"1\" kv=\"1\" du_m=\"6e-6\" dv_m=\"6e-6\"/>\n";
    cameras += "    <image width_px=\"640\" height_px=\"480\"/>\n";
    cameras += "    <configuration tx_m=\"" + number(tx[k]) + "\" ty_m=\"" + number(ty) + "\" tz_m=\"" + number(tz) +
               "\" alpha_rad=\"" + number(alpha) + "\"/>\n";
    cameras += "  </camera>\n";
    ++k;
  }
  std::string x = "<?xml version=\"1.0\"?>\n";
  x += "<!-- Written by agarre-campaign: a rough calibration of the simulated head for mission " + m.scene_id() + " -->\n";
  x += "<stereo_head version=\"1\" name=\"rough simulated stereo head\" baseline_m=\"" + number(std::abs(tx[0] - tx[1])) + "\">\n";
  x += cameras;
  x += "</stereo_head>\n";
  return x;
}

}  // namespace agarre::campaign

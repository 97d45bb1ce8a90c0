// The thesis's claim of robustness to rough calibration (§6.7 results, issue 6): the controller
// is given focal lengths off by ±10 %, a baseline off by ±5 mm and camera mounts off by ±2° and
// ±5 mm (on every axis) while the plant keeps the true ones. Mount errors are applied either to
// the head as a whole (both cameras alike) or to each camera on its own (opposite signs). The
// tables of steps and errors are docs/control.md's.
#include <catch2/catch.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>

#include "control_scene.hpp"

using namespace agarre;
using namespace agarre::control;

namespace {

std::vector<testing::CalibrationError> rough_calibrations(bool independent) {
  std::vector<testing::CalibrationError> errors;
  if (!independent) errors.push_back({});  // the exact calibration first
  for (const double f : {0.9, 1.1})
    for (const double b : {-0.005, 0.005})
      for (const double a : {-2.0, 2.0}) errors.push_back({f, b, a, a > 0 ? 0.005 : -0.005, independent});
  errors.push_back({1.1, 0.005, 2.0, -0.005, independent});
  errors.push_back({0.9, -0.005, -2.0, 0.005, independent});
  return errors;
}

struct Row {
  testing::ClosedLoopResult four, six2, six6;
};

Row run(const vision::StereoCalibration& truth, const testing::CalibrationError& e) {
  const vision::RigidTransform planar_start = testing::pose_offset(0.02, -0.015, 0.02, 0, 0, 15);
  const vision::RigidTransform tilted_start = testing::pose_offset(0.02, -0.015, 0.02, 5, -4, 15);
  const vision::StereoCalibration controller = testing::with_error(truth, e);
  ControlLawParams p;
  p.gain = 2.5;
  p.convergence.converged_error_px = 0.1;
  p.convergence.converged_cycles = 3;
  p.dof = DofMode::four;
  Row r;
  r.four = testing::run_closed_loop(truth, controller, p, planar_start, 2, 600);
  p.dof = DofMode::six;
  r.six2 = testing::run_closed_loop(truth, controller, p, tilted_start, 2, 600);
  r.six6 = testing::run_closed_loop(truth, controller, p, tilted_start, 2 + testing::kSceneExtraPoints, 600);
  return r;
}

std::string cell(const testing::ClosedLoopResult& r) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  if (r.status == ServoStatus::converged) {
    out << r.iterations << " / " << r.final_error_px;
  } else {
    out << to_string(r.status) << " at " << r.iterations;
  }
  return out.str();
}

void print_header(const char* title) {
  std::cout << "\n" << title << "\n| calibration error | 4-dof: steps / final px | 6-dof, 2 points | 6-dof, 6 points | "
               "6-dof, 6 points: pose error |\n|---|---|---|---|---|\n";
}

void print(const testing::CalibrationError& e, const Row& r) {
  std::cout << std::fixed << std::setprecision(3) << "| " << e.name() << " | " << cell(r.four) << " | " << cell(r.six2)
            << " | " << cell(r.six6) << " | " << r.six6.translation_error_m * 1000 << " mm, " << r.six6.rotation_error_deg
            << " deg |\n";
}

}  // namespace

TEST_CASE("with a rough calibration (head mounted off as a whole) the 4- and 6-d.o.f. laws converge") {
  const vision::StereoCalibration truth = testing::sim_calibration();
  print_header("[rough calibration] mount error common to both cameras");
  for (const testing::CalibrationError& e : rough_calibrations(false)) {
    const Row r = run(truth, e);
    print(e, r);
    INFO(e.name() << ": 4-dof " << to_string(r.four.status) << " " << r.four.reason << "; 6-dof/2 "
                  << to_string(r.six2.status) << " " << r.six2.reason << "; 6-dof/6 " << to_string(r.six6.status)
                  << " " << r.six6.reason);
    for (const testing::ClosedLoopResult* c : {&r.four, &r.six2, &r.six6}) {
      CHECK(c->status == ServoStatus::converged);
      CHECK(c->final_error_px < 0.1);
      CHECK(c->iterations < 250);
    }
  }
}

TEST_CASE("with each camera's mount off on its own the 4-d.o.f. law converges, the 6-d.o.f. law may not, and says so") {
  const vision::StereoCalibration truth = testing::sim_calibration();
  print_header("[rough calibration] mount errors opposite for the two cameras");
  for (const testing::CalibrationError& e : rough_calibrations(true)) {
    const Row r = run(truth, e);
    print(e, r);
    INFO(e.name() << ": 4-dof " << to_string(r.four.status) << " " << r.four.reason);
    CHECK(r.four.status == ServoStatus::converged);
    CHECK(r.four.final_error_px < 0.1);
    CHECK(r.four.iterations < 250);
    // Six d.o.f.: converged, or stopped with a signal (never still running after 600 steps).
    for (const testing::ClosedLoopResult* c : {&r.six2, &r.six6}) {
      CHECK((c->status == ServoStatus::converged || c->status == ServoStatus::diverging ||
             c->status == ServoStatus::features_lost));
    }
  }
}

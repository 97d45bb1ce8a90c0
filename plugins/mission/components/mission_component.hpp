// What the mission's components share (issue 8): knowing when a visit of their state begins, and
// reading the tool pose. A sequencer steps a node only while one of its states is active
// (docs/task-xml.md "sequencer"), so a step that does not follow the previous one directly is the
// first of a new visit: the component starts its motion again from where the tool is.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agarre/mission/tcp_motion.hpp"
#include "agarre/plugin.hpp"

namespace agarre::mission {

class VisitTracker {
 public:
  // True on the first step of a visit.
  bool begin(std::uint64_t cycle) {
    const bool fresh = !last_ || cycle != *last_ + 1;
    last_ = cycle;
    return fresh;
  }
  void reset() { last_.reset(); }

 private:
  std::optional<std::uint64_t> last_;
};

// The gripper's own opinion on whether it holds an object: its status (sim.gripper) ends in
// ": holding 'name'" then. A second signal beside the finger contacts, so that one failing sensor
// does not decide alone whether the fingers open.
inline bool gripper_says_holding(const Input<std::string>& gripper_status) {
  const std::string* s = gripper_status.get();
  return s && s->find(": holding") != std::string::npos;
}

// The tool pose from a `tcp_pose` input ([x y z qx qy qz qw], sim.arm's output), or nullopt after
// writing why not to `status`.
inline std::optional<Eigen::Isometry3d> read_tcp_pose(const Input<std::vector<double>>& tcp_pose,
                                                       Output<std::string>& status) {
  const std::vector<double>* in = tcp_pose.get();
  auto pose = in ? pose_from_vector(*in) : std::nullopt;
  if (!pose) status.write() = "no_pose: the tcp_pose input is absent or not a pose [x y z qx qy qz qw]";
  return pose;
}

inline std::string millimetres(double metres) { return std::to_string(static_cast<long>(std::lround(metres * 1e3))) + " mm"; }

}  // namespace agarre::mission

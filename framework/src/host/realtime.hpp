// Real-time scheduling of the run's threads (<executor realtime_priority>), as a robot's control
// loop runs: under SCHED_FIFO a build or a campaign beside the loop no longer delays its cycles
// (the soak missed 0.15 % of its cycles at load 10 without it; docs/reliability.md).
#pragma once

#include <string>

namespace agarre {

// Puts the calling thread under SCHED_FIFO at `priority` (1-99). Empty on success, else why
// not ("Operation not permitted: needs CAP_SYS_NICE or an rtprio limit ...").
std::string use_realtime_priority(int priority);
// Back to the normal scheduler (SCHED_OTHER) for the calling thread.
void use_normal_scheduling();

}  // namespace agarre

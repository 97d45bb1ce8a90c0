// Named signals a component raises (converged, lost, infeasible, failed: reason); a
// sequencer turns them into state-machine events.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace agarre {

namespace signal {
inline constexpr std::string_view converged = "converged";
inline constexpr std::string_view lost = "lost";
inline constexpr std::string_view infeasible = "infeasible";
inline constexpr std::string_view failed = "failed";
inline constexpr std::string_view done = "done";  // asks the executor to end the run
}  // namespace signal

struct Signal {
  std::string component;  // full path of the raising component, e.g. "approach/law"
  std::string name;
  std::string detail;     // the reason, for failed/infeasible
  std::uint64_t cycle = 0;
  double time_s = 0.0;
};

class SignalSink {
 public:
  virtual ~SignalSink() = default;
  virtual void raise(std::string_view name, std::string_view detail) = 0;
};

}  // namespace agarre

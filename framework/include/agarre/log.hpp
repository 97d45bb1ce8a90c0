// Logging for component code: messages go to the host's log (spdlog) prefixed with the
// component's path in the task, so a user sees which instance spoke.
#pragma once

#include <string_view>

namespace agarre {

enum class LogLevel { debug, info, warn, error };

// Writes one message to the host log; `who` is the component path (may be empty).
void log_message(LogLevel level, std::string_view who, std::string_view message);

}  // namespace agarre

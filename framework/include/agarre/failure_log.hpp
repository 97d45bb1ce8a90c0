// Logs a component's per-cycle failures without flooding the log: a failure is logged when
// it starts or its reason changes, and the recovery is logged with how many cycles it lasted.
// A camera at 30 Hz that loses the object for a minute would otherwise write 1800 lines.
// Use one per kind of failure, as a member: `FailureLog failures_{*this};`.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "agarre/component.hpp"

namespace agarre {

class FailureLog {
 public:
  explicit FailureLog(const Component& owner) : owner_(owner) {}

  void failed(std::string_view reason) {
    ++cycles_;
    if (reason == reason_) return;
    reason_ = reason;
    log_message(LogLevel::warn, owner_.path(), reason_);
  }
  void succeeded() {
    if (reason_.empty()) return;
    log_message(LogLevel::info, owner_.path(), "recovered after " + std::to_string(cycles_) + " cycle(s) of: " + reason_);
    reason_.clear();
    cycles_ = 0;
  }
  bool failing() const { return !reason_.empty(); }

 private:
  const Component& owner_;
  std::string reason_;  // of the failure in progress; empty when the last cycle succeeded
  std::uint64_t cycles_ = 0;
};

}  // namespace agarre

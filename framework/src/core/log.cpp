#include "agarre/log.hpp"

#include <spdlog/spdlog.h>

namespace agarre {

void log_message(LogLevel level, std::string_view who, std::string_view message) {
  const auto lvl = level == LogLevel::debug  ? spdlog::level::debug
                   : level == LogLevel::info ? spdlog::level::info
                   : level == LogLevel::warn ? spdlog::level::warn
                                             : spdlog::level::err;
  if (who.empty()) spdlog::log(lvl, "{}", message);
  else spdlog::log(lvl, "[{}] {}", who, message);
}

}  // namespace agarre

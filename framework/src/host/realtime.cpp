#include "realtime.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace agarre {

std::string use_realtime_priority(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  const int error = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &param);
  if (error == 0) return {};
  std::string why = std::strerror(error);
  if (error == EPERM) why += ": needs root, CAP_SYS_NICE or an rtprio limit in /etc/security/limits.conf";
  return why;
}

void use_normal_scheduling() {
  sched_param param{};
  param.sched_priority = 0;
  (void)::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &param);
}

}  // namespace agarre

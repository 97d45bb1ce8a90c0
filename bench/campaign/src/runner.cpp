// Parallel child processes with timeouts (runner.hpp), on POSIX fork/exec and waitpid.
#include "agarre/campaign/runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <chrono>
#include <cstring>
#include <thread>

namespace agarre::campaign {
namespace {

using Clock = std::chrono::steady_clock;

// Set by SIGINT/SIGTERM: the running missions are killed with their process groups and no
// new one starts (a child in its own group gets no Ctrl-C of its own).
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }

struct Running {
  std::size_t index = 0;
  pid_t pid = -1;
  Clock::time_point start;
  double timeout_s = 0.0;
  bool killed = false;
};

// The child: its own process group (so a timeout kills what it started too), output to the log.
pid_t start(const Job& job, std::string& error) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int log = ::open(job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) {
    error = "cannot write " + job.log_file + ": " + std::strerror(errno);
    return -1;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::execv(argv[0], argv.data());
    const char* why = std::strerror(errno);
    (void)!::write(STDERR_FILENO, "exec failed: ", 13);
    (void)!::write(STDERR_FILENO, why, std::strlen(why));
    ::_exit(127);
  }
  ::close(log);
  if (pid < 0) {
    error = std::string("fork failed: ") + std::strerror(errno);
    return -1;
  }
  ::setpgid(pid, pid);  // also from the parent: no race with the first kill
  return pid;
}

}  // namespace

void run_jobs(const std::vector<Job>& list, int jobs, const std::function<void(std::size_t, const JobOutcome&)>& done) {
  jobs = std::max(1, jobs);
  g_stop = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  struct sigaction old_int {}, old_term {};
  ::sigaction(SIGINT, &action, &old_int);
  ::sigaction(SIGTERM, &action, &old_term);
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < list.size() || !running.empty()) {
    if (g_stop) {
      for (Running& r : running)
        if (!r.killed) {
          ::kill(-r.pid, SIGKILL);
          r.killed = true;
        }
      next = list.size();
    }
    while (next < list.size() && static_cast<int>(running.size()) < jobs) {
      std::string error;
      const Clock::time_point t0 = Clock::now();
      const pid_t pid = start(list[next], error);
      if (pid < 0) {
        JobOutcome o;
        o.error = error;
        done(next, o);
      } else {
        running.push_back({next, pid, t0, list[next].timeout_s, false});
      }
      ++next;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (auto it = running.begin(); it != running.end();) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - it->start).count();
      int status = 0;
      const pid_t r = ::waitpid(it->pid, &status, WNOHANG);
      if (r == it->pid) {
        ::kill(-it->pid, SIGKILL);  // anything it left behind in its group
        JobOutcome o;
        o.wall_s = elapsed;
        o.timed_out = it->killed;
        o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        const std::size_t index = it->index;
        it = running.erase(it);
        done(index, o);
        continue;
      }
      if (!it->killed && elapsed > it->timeout_s) {
        ::kill(-it->pid, SIGKILL);
        it->killed = true;
      }
      ++it;
    }
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
}

}  // namespace agarre::campaign

// The local control channel of a running task (docs/hot-swap.md): a Unix-domain socket that
// only the user who started the run can open. One request per connection: a command line in,
// a reply line out.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>

namespace agarre {

// The folder for control sockets: $XDG_RUNTIME_DIR/agarre, else /tmp/agarre-<uid>.
std::filesystem::path default_control_folder();

class ControlServer {
 public:
  using Handler = std::function<std::string(const std::string& request)>;
  ControlServer() = default;
  ~ControlServer();
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // Creates the socket (its folder with mode 0700 when missing; a folder that another user
  // owns or others may write is refused), mode 0600, and serves requests on a thread of its
  // own: each is passed to `handler`, which may block until the run loop has applied it.
  // Returns why it could not, naming the path.
  std::optional<std::string> start(const std::filesystem::path& socket, Handler handler);
  void stop();
  const std::filesystem::path& path() const { return path_; }

 private:
  void serve();
  std::filesystem::path path_;
  Handler handler_;
  int listen_fd_ = -1;
  int wake_[2] = {-1, -1};  // a pipe that interrupts poll() on stop
  std::thread thread_;
};

// Sends one request and returns the reply, or nullopt with `error` set (no such socket, not
// a socket, refused, no reply within `timeout_s`).
std::optional<std::string> control_request(const std::filesystem::path& socket, const std::string& request,
                                           std::string& error, double timeout_s = 30.0);

}  // namespace agarre

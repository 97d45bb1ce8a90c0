#include "agarre/host/control_channel.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace agarre {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxRequestBytes = 64 * 1024;

std::string errno_text() { return std::strerror(errno); }

bool fill_address(const fs::path& path, sockaddr_un& address, std::string& error) {
  std::memset(&address, 0, sizeof address);
  address.sun_family = AF_UNIX;
  const std::string text = path.string();
  if (text.size() >= sizeof address.sun_path) {
    error = "the socket path '" + text + "' is longer than the " + std::to_string(sizeof address.sun_path - 1) +
            " characters a Unix socket allows";
    return false;
  }
  std::memcpy(address.sun_path, text.c_str(), text.size() + 1);
  return true;
}

// Reads until a newline, end of stream, the size limit or the deadline.
bool read_line(int fd, std::string& out, int timeout_ms) {
  char buffer[4096];
  while (out.find('\n') == std::string::npos && out.size() < kMaxRequestBytes) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return !out.empty();
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  if (auto nl = out.find('\n'); nl != std::string::npos) out.resize(nl);
  return true;
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::send(fd, text.data() + done, text.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The folder must be ours and closed to others, or anyone could swap the socket.
std::optional<std::string> check_folder(const fs::path& folder) {
  struct ::stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    if (::mkdir(folder.c_str(), 0700) != 0) return "cannot create the control folder '" + folder.string() + "': " + errno_text();
    return std::nullopt;
  }
  if (!S_ISDIR(st.st_mode)) return "'" + folder.string() + "' is not a folder";
  // Others may write a sticky folder such as /tmp but not remove or rename what we put there.
  if (st.st_uid != ::getuid() && !(st.st_mode & S_ISVTX))
    return "the control folder '" + folder.string() + "' belongs to another user";
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) && !(st.st_mode & S_ISVTX))
    return "the control folder '" + folder.string() + "' is writable by other users";
  return std::nullopt;
}

}  // namespace

fs::path default_control_folder() {
  if (const char* runtime = std::getenv("XDG_RUNTIME_DIR"); runtime && *runtime) return fs::path(runtime) / "agarre";
  return fs::temp_directory_path() / ("agarre-" + std::to_string(::getuid()));
}

ControlServer::~ControlServer() { stop(); }

std::optional<std::string> ControlServer::start(const fs::path& socket, Handler handler) {
  if (auto why = check_folder(socket.parent_path().empty() ? fs::path(".") : socket.parent_path())) return why;
  sockaddr_un address{};
  std::string error;
  if (!fill_address(socket, address, error)) return error;
  struct ::stat st {};
  if (::lstat(socket.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) return "'" + socket.string() + "' exists and is not a socket; not replaced";
    // A socket left by a run that ended without cleaning up is replaced; a live one is not.
    std::string probe_error;
    if (control_request(socket, "status", probe_error, 1.0))
      return "another run is serving on '" + socket.string() + "'";
    ::unlink(socket.c_str());
  }
  listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) return "cannot create a Unix socket: " + errno_text();
  // Mode 0600 from birth: the umask covers the window between bind() and chmod().
  const mode_t old_mask = ::umask(0177);
  const int bound = ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address);
  ::umask(old_mask);
  if (bound != 0 || ::listen(listen_fd_, 8) != 0) {
    const std::string why = "cannot listen on '" + socket.string() + "': " + errno_text();
    ::close(listen_fd_);
    listen_fd_ = -1;
    return why;
  }
  ::chmod(socket.c_str(), 0600);
  if (::pipe2(wake_, O_CLOEXEC) != 0) {
    ::close(listen_fd_);
    listen_fd_ = -1;
    return "cannot create a pipe: " + errno_text();
  }
  path_ = socket;
  handler_ = std::move(handler);
  thread_ = std::thread([this] { serve(); });
  return std::nullopt;
}

void ControlServer::stop() {
  if (!thread_.joinable()) return;
  const char byte = 0;
  (void)!::write(wake_[1], &byte, 1);
  thread_.join();
  ::close(listen_fd_);
  ::close(wake_[0]);
  ::close(wake_[1]);
  listen_fd_ = wake_[0] = wake_[1] = -1;
  ::unlink(path_.c_str());
}

void ControlServer::serve() {
  for (;;) {
    pollfd fds[2] = {{listen_fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (fds[1].revents) return;
    const int client = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    // The file mode keeps others out; the peer's credentials are checked as well (root
    // bypasses file modes).
    ucred peer{};
    socklen_t length = sizeof peer;
    if (::getsockopt(client, SOL_SOCKET, SO_PEERCRED, &peer, &length) != 0 || peer.uid != ::getuid()) {
      write_all(client, "error: refused: only the user who started the run may control it\n");
      ::close(client);
      continue;
    }
    std::string request;
    if (read_line(client, request, 5000)) {
      std::string reply;
      try {
        reply = handler_(request);
      } catch (const std::exception& e) {
        reply = std::string("error: ") + e.what();
      }
      write_all(client, reply + "\n");
    }
    ::close(client);
  }
}

std::optional<std::string> control_request(const fs::path& socket, const std::string& request, std::string& error,
                                           double timeout_s) {
  sockaddr_un address{};
  if (!fill_address(socket, address, error)) return std::nullopt;
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = "cannot create a Unix socket: " + errno_text();
    return std::nullopt;
  }
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    error = "cannot connect to '" + socket.string() + "': " + errno_text() + " (is the task running with --control?)";
    ::close(fd);
    return std::nullopt;
  }
  write_all(fd, request + "\n");
  ::shutdown(fd, SHUT_WR);
  std::string reply;
  const bool got = read_line(fd, reply, static_cast<int>(timeout_s * 1000));
  ::close(fd);
  if (!got) {
    error = "no reply from '" + socket.string() + "' within " + std::to_string(timeout_s) + " s";
    return std::nullopt;
  }
  return reply;
}

}  // namespace agarre

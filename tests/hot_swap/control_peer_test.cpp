// Who may connect to the control socket, tried with a real second user: the file mode keeps
// other users out, and when the mode is loosened the server's peer-credential check still
// refuses them. Needs root (to create the user and to become it); without root it says so.
#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "agarre/host/control_channel.hpp"

namespace {
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

// A system user made for this test and removed after it; a bare uid when useradd is missing.
class SecondUser {
 public:
  SecondUser() : name_("agarre-peer-" + std::to_string(::getpid())) {
    const std::string add = "useradd --system --no-create-home --shell /usr/sbin/nologin '" + name_ + "' 2> /dev/null";
    if (std::system(add.c_str()) == 0) {
      if (const passwd* entry = ::getpwnam(name_.c_str())) {
        uid_ = entry->pw_uid;
        gid_ = entry->pw_gid;
        created_ = true;
        return;
      }
    }
    uid_ = gid_ = 65534;  // the kernel compares uids; a passwd entry is not needed to be one
  }
  ~SecondUser() {
    if (created_) (void)!std::system(("userdel '" + name_ + "' 2> /dev/null").c_str());
  }
  SecondUser(const SecondUser&) = delete;
  SecondUser& operator=(const SecondUser&) = delete;
  uid_t uid() const { return uid_; }
  gid_t gid() const { return gid_; }
  bool created() const { return created_; }

 private:
  std::string name_;
  uid_t uid_ = 0;
  gid_t gid_ = 0;
  bool created_ = false;
};

void write_byte(int fd) {
  const char byte = 1;
  (void)!::write(fd, &byte, 1);
}

bool read_byte(int fd) {
  char byte = 0;
  return ::read(fd, &byte, 1) == 1;
}

// What one request made as the other user got: the reply, else the error.
std::string outcome(const fs::path& socket) {
  std::string error;
  const auto reply = agarre::control_request(socket, "status", error, 2.0);
  return reply ? "reply: " + *reply : "error: " + error;
}

void write_line(int fd, const std::string& line) {
  const std::string text = line + "\n";
  (void)!::write(fd, text.data(), text.size());
}

std::string read_line(int fd) {
  std::string line;
  char c = 0;
  while (::read(fd, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

}  // namespace

TEST_CASE("control server: a second user is kept out by the file mode, and refused by its uid when the mode is loosened",
          "[control][peer]") {
  if (::geteuid() != 0) {
    WARN("not root: the second user cannot be created; the peer-uid refusal is not tried");
    return;
  }
  const SecondUser other;
  INFO("second user: uid " << other.uid() << (other.created() ? " (created by useradd)" : " (bare uid)"));

  // A folder both users can enter (the server refuses one they may write).
  char dir_template[] = "/tmp/agarre-peer-XXXXXX";
  REQUIRE(::mkdtemp(dir_template));
  const fs::path dir = dir_template;
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                           fs::perms::others_exec,
                  fs::perm_options::replace);
  const fs::path socket = dir / "run.sock";

  // The other user's side is a child forked before the server's thread exists, so the fork
  // copies a single-threaded process; it waits for each go and answers with what it got.
  int go[2], answers[2];
  REQUIRE(::pipe(go) == 0);
  REQUIRE(::pipe(answers) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(go[1]);
    ::close(answers[0]);
    if (::setgroups(0, nullptr) != 0 || ::setgid(other.gid()) != 0 || ::setuid(other.uid()) != 0) _exit(3);
    while (read_byte(go[0])) write_line(answers[1], outcome(socket));
    _exit(0);
  }
  ::close(go[0]);
  ::close(answers[1]);

  int served = 0;
  agarre::ControlServer server;
  REQUIRE_FALSE(server.start(socket, [&](const std::string&) {
    ++served;
    return std::string("ok: served");
  }));

  write_byte(go[1]);
  const std::string by_mode = read_line(answers[0]);
  CHECK_THAT(by_mode, Contains("cannot connect to '" + socket.string() + "'"));
  CHECK_THAT(by_mode, Contains("Permission denied"));

  // Loosened as a careless wrapper might: the credentials check is what refuses now.
  fs::permissions(socket, fs::perms::all, fs::perm_options::replace);
  write_byte(go[1]);
  const std::string by_uid = read_line(answers[0]);
  CHECK(by_uid == "reply: error: refused: only the user who started the run may control it");

  ::close(go[1]);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  ::close(answers[0]);

  CHECK(served == 0);  // neither request reached the handler
  std::string error;
  CHECK(agarre::control_request(socket, "status", error) == std::optional<std::string>("ok: served"));
  CHECK(served == 1);
  server.stop();
  fs::remove_all(dir);
}

// Polling file watch for the hot swap: reports a file once it has changed and then stayed the
// same for one poll, so that a library or a task file is never read half written. Polling (two
// stat calls per file and period) needs nothing from the platform and is cheap for the few
// files of a task.
#pragma once

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace agarre {

class FileWatch {
 public:
  // Starts watching `files` from their current state (replaces the previous list; files
  // already watched keep their state).
  void watch(const std::vector<std::filesystem::path>& files) {
    std::map<std::filesystem::path, Entry> next;
    for (const auto& f : files) {
      auto it = entries_.find(f);
      next[f] = it != entries_.end() ? it->second : Entry{signature(f), {}, false};
    }
    entries_ = std::move(next);
  }

  // Takes a file's current state as seen (it was just read: a manual reload).
  void rebase(const std::filesystem::path& file) {
    if (auto it = entries_.find(file); it != entries_.end()) it->second = Entry{signature(file), {}, false};
  }

  // The files that changed since they were last reported (or watched) and have not changed
  // since the previous poll.
  std::vector<std::filesystem::path> poll() {
    std::vector<std::filesystem::path> changed;
    for (auto& [file, e] : entries_) {
      const Signature now = signature(file);
      if (now == e.reported) {
        e.pending = false;
        continue;
      }
      if (e.pending && now == e.seen) {  // stable for one period: report it
        e.reported = now;
        e.pending = false;
        if (now.exists) changed.push_back(file);
        continue;
      }
      e.seen = now;
      e.pending = true;
    }
    return changed;
  }

 private:
  struct Signature {
    bool exists = false;
    long long mtime_ns = 0;
    long long size = 0;
    unsigned long long inode = 0;  // changes when a file is replaced by a rename
    bool operator==(const Signature&) const = default;
  };
  struct Entry {
    Signature reported;  // last state reported (or at watch time)
    Signature seen;      // state at the previous poll, while a change is pending
    bool pending = false;
  };
  static Signature signature(const std::filesystem::path& f) {
    struct ::stat st {};
    if (::stat(f.c_str(), &st) != 0) return {};
    return {true, static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec,
            static_cast<long long>(st.st_size), static_cast<unsigned long long>(st.st_ino)};
  }
  std::map<std::filesystem::path, Entry> entries_;
};

}  // namespace agarre

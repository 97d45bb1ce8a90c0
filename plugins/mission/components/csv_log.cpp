// mission.csv_log: the mission's time series as CSV (issue 8, "what a run leaves"): one row per
// cycle, the cycle and task time, then each connected input's values in its own columns. Vector
// inputs v0..v5 take `sizes[k]` columns each (empty cells when absent or shorter), scalar inputs
// s0..s3 one column, text inputs t0..t2 one quoted column.
//
//   v0..v5, s0..s3, t0..t2 --->+-----------------+
//                              | mission.csv_log |  (writes `file`)
//                              +-----------------+
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "agarre/plugin.hpp"

namespace agarre::mission {
namespace {

constexpr std::size_t kVectors = 6, kScalars = 4, kTexts = 3;

class CsvLog final : public Component {
 public:
  CsvLog() {
    for (std::size_t k = 0; k < kVectors; ++k)
      vectors_[k] = &declare_input<std::vector<double>>("v" + std::to_string(k), "A vector series", Presence::optional);
    for (std::size_t k = 0; k < kScalars; ++k)
      scalars_[k] = &declare_input<double>("s" + std::to_string(k), "A scalar series", Presence::optional);
    for (std::size_t k = 0; k < kTexts; ++k)
      texts_[k] = &declare_input<std::string>("t" + std::to_string(k), "A text series", Presence::optional);
    declare_parameter("file", file_, std::string(), "CSV file to write (folders created); required");
    declare_parameter("names", names_, std::string(),
                      "Column name prefixes, space-separated, for the connected inputs in the order v0..v5, s0..s3, t0..t2");
    declare_parameter("sizes", sizes_, std::vector<double>{}, "Columns of v0..v5 (one number per vector input used)").range(0, 1000);
  }

  Status configure() override {
    if (file_.empty()) return Status::refuse("parameter 'file': give the CSV file to write");
    return Status::success();
  }

  Status start() override {
    std::error_code ec;
    if (const auto folder = std::filesystem::path(file_).parent_path(); !folder.empty()) std::filesystem::create_directories(folder, ec);
    // Written as "<file>.partial" and renamed by stop(): a series cut by a kill is never taken
    // for a finished one, and `agarre report` reads it up to its last whole row.
    out_.open(partial_file());
    if (!out_) return Status::refuse("parameter 'file': cannot create '" + partial_file() + "'");
    write_failed_ = false;
    std::istringstream names(names_);
    std::vector<std::string> name_list{std::istream_iterator<std::string>(names), std::istream_iterator<std::string>()};
    std::size_t next_name = 0;
    auto name = [&](const std::string& fallback) { return next_name < name_list.size() ? name_list[next_name++] : fallback; };
    out_ << "cycle,time_s";
    for (std::size_t k = 0; k < kVectors; ++k) {
      if (!vectors_[k]->connected()) continue;
      const std::string n = name("v" + std::to_string(k));
      for (int i = 0; i < size(k); ++i) out_ << ',' << n << '_' << i;
    }
    for (std::size_t k = 0; k < kScalars; ++k)
      if (scalars_[k]->connected()) out_ << ',' << name("s" + std::to_string(k));
    for (std::size_t k = 0; k < kTexts; ++k)
      if (texts_[k]->connected()) out_ << ',' << name("t" + std::to_string(k));
    out_ << '\n';
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    char buffer[32];
    out_ << ctx.cycle() << ',' << ctx.time_s();
    for (std::size_t k = 0; k < kVectors; ++k) {
      if (!vectors_[k]->connected()) continue;
      const std::vector<double>* v = vectors_[k]->get();
      for (int i = 0; i < size(k); ++i) {
        out_ << ',';
        if (v && static_cast<std::size_t>(i) < v->size()) {
          std::snprintf(buffer, sizeof buffer, "%.9g", (*v)[i]);
          out_ << buffer;
        }
      }
    }
    for (std::size_t k = 0; k < kScalars; ++k) {
      if (!scalars_[k]->connected()) continue;
      out_ << ',';
      if (const double* s = scalars_[k]->get()) {
        std::snprintf(buffer, sizeof buffer, "%.9g", *s);
        out_ << buffer;
      }
    }
    for (std::size_t k = 0; k < kTexts; ++k) {
      if (!texts_[k]->connected()) continue;
      out_ << ',';
      if (const std::string* t = texts_[k]->get()) {
        out_ << '"';
        for (char c : *t) out_ << (c == '"' ? std::string("\"\"") : std::string(1, c));
        out_ << '"';
      }
    }
    out_ << '\n';
    // A full disk: said once, as a failed step (the mission's fault event), not silently.
    if (!out_ && !write_failed_) {
      write_failed_ = true;
      throw std::runtime_error("cannot write '" + partial_file() + "' (the disk is full, or the file went away): rows from cycle " +
                               std::to_string(ctx.cycle()) + " on are lost");
    }
  }

  void stop() override {
    if (!out_.is_open()) return;
    out_.close();
    std::error_code ec;
    if (!write_failed_) std::filesystem::rename(partial_file(), file_, ec);
  }

 private:
  std::string partial_file() const { return file_ + ".partial"; }

  int size(std::size_t k) const {
    // sizes lists the connected vector inputs in order.
    std::size_t index = 0;
    for (std::size_t j = 0; j < k; ++j) index += vectors_[j]->connected() ? 1 : 0;
    return index < sizes_.size() ? static_cast<int>(sizes_[index]) : 1;
  }

  bool write_failed_ = false;
  std::array<Input<std::vector<double>>*, kVectors> vectors_{};
  std::array<Input<double>*, kScalars> scalars_{};
  std::array<Input<std::string>*, kTexts> texts_{};
  std::string file_, names_;
  std::vector<double> sizes_;
  std::ofstream out_;
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::CsvLog, "mission.csv_log", "Writes the connected series, one row per cycle, as a CSV file.")

// Reads the run report (run_report.hpp) with nlohmann::json; every key is checked for its type so
// that a hand-edited or truncated report gives a sentence, not an exception.
#include "agarre/mission/run_report.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace agarre::mission {
namespace {

using nlohmann::json;

// Reads keys of one JSON object, remembering the first problem with its key path.
class Fields {
 public:
  Fields(const json& object, std::string path, std::string& error) : object_(object), path_(std::move(path)), error_(error) {}

  bool text(const char* key, std::string& out, bool required) {
    const json* v = find(key, required);
    if (!v) return error_.empty();
    if (!v->is_string()) return wrong(key, "a string", *v);
    out = v->get<std::string>();
    return true;
  }
  template <class Number>
  bool number(const char* key, Number& out, bool required) {
    const json* v = find(key, required);
    if (!v) return error_.empty();
    if (!v->is_number()) return wrong(key, "a number", *v);
    out = v->get<Number>();
    return true;
  }
  // An array of objects, each read by `each(Fields&)`; absent is an empty array.
  template <class Each>
  bool objects(const char* key, Each each) {
    const json* v = find(key, false);
    if (!v) return error_.empty();
    if (!v->is_array()) return wrong(key, "an array", *v);
    for (std::size_t i = 0; i < v->size(); ++i) {
      const std::string at = name(key) + "[" + std::to_string(i) + "]";
      if (!(*v)[i].is_object()) {
        error_ = "key '" + at + "': expected an object, found " + std::string((*v)[i].type_name());
        return false;
      }
      Fields inner((*v)[i], at, error_);
      if (!each(inner)) return false;
    }
    return true;
  }
  const json* child(const char* key) const { return object_.contains(key) ? &object_.at(key) : nullptr; }
  std::string name(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const json* find(const char* key, bool required) {
    if (object_.contains(key)) return &object_.at(key);
    if (required) error_ = "key '" + name(key) + "' is missing";
    return nullptr;
  }
  bool wrong(const char* key, const char* expected, const json& v) {
    error_ = "key '" + name(key) + "': expected " + expected + ", found " + std::string(v.type_name());
    return false;
  }

  const json& object_;
  std::string path_;
  std::string& error_;
};

int line_of(std::string_view text, std::size_t byte) {
  int line = 1;
  for (std::size_t k = 0; k < byte && k < text.size(); ++k) line += text[k] == '\n' ? 1 : 0;
  return line;
}

bool read_visit(Fields& f, StateVisit& v) {
  if (!f.text("state", v.state, true) || !f.number("entered_cycle", v.entered_cycle, true) ||
      !f.number("entered_time_s", v.entered_time_s, true))
    return false;
  v.left = f.child("left_time_s") != nullptr;
  if (!v.left) return true;
  return f.number("left_cycle", v.left_cycle, true) && f.number("left_time_s", v.left_time_s, true) &&
         f.text("event", v.event, true) && f.text("to", v.to, true) && f.text("signal", v.signal, false) &&
         f.text("component", v.component, false) && f.text("detail", v.detail, false);
}

}  // namespace

std::variant<RunReport, std::string> parse_run_report(std::string_view text, const std::string& file) {
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    return file + ":" + std::to_string(line_of(text, e.byte == 0 ? 0 : e.byte - 1)) + ": not valid JSON (" + e.what() + ")";
  }
  if (!j.is_object()) return file + ":1: expected a JSON object (an agarre run report), found " + std::string(j.type_name());
  RunReport r;
  r.file = file;
  std::string error;
  Fields top(j, "", error);
  bool ok = top.text("task", r.task, true) && top.text("file", r.task_file, false) && top.number("cycles", r.cycles, true) &&
            top.number("task_time_s", r.task_time_s, true) && top.number("wall_time_s", r.wall_time_s, false) &&
            top.text("stop_reason", r.stop_reason, false);
  ok = ok && top.objects("signals", [&](Fields& f) {
    ReportSignal s;
    const bool read = f.text("component", s.component, true) && f.text("name", s.name, true) && f.text("detail", s.detail, false) &&
                      f.number("cycle", s.cycle, true) && f.number("time_s", s.time_s, false);
    r.signals.push_back(std::move(s));
    return read;
  });
  ok = ok && top.objects("failures", [&](Fields& f) {
    ReportFailure x;
    const bool read = f.text("component", x.component, true) && f.text("what", x.what, false) && f.number("cycle", x.cycle, true);
    r.failures.push_back(std::move(x));
    return read;
  });
  if (ok) {
    if (const json* seq = top.child("sequencer")) {
      if (!seq->is_object()) {
        error = "key 'sequencer': expected an object, found " + std::string(seq->type_name());
        ok = false;
      } else {
        r.has_sequencer = true;
        Fields s(*seq, "sequencer", error);
        ok = s.text("name", r.sequencer_name, false) && s.text("type", r.sequencer_type, false) &&
             s.text("outcome", r.outcome, true) && s.text("reason", r.reason, false) &&
             s.text("final_state", r.final_state, false) && s.objects("history", [&](Fields& f) {
               StateVisit v;
               const bool read = read_visit(f, v);
               r.history.push_back(std::move(v));
               return read;
             });
      }
    }
  }
  if (!ok) return file + ": " + error;
  return r;
}

std::variant<RunReport, std::string> read_run_report(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return file + ": cannot open the run report (no such file, or not readable; `agarre run --out DIR` writes it)";
  std::ostringstream text;
  text << in.rdbuf();
  return parse_run_report(text.str(), file);
}

const StateVisit* first_visit(const RunReport& report, std::string_view state) {
  for (const auto& v : report.history)
    if (v.state == state) return &v;
  return nullptr;
}

}  // namespace agarre::mission

#include "agarre/host/hot_swap.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "agarre/host/xml_loader.hpp"
#include "file_watch.hpp"

namespace agarre {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string joined(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : separator) + i;
  return out;
}

std::string paths_of(const Task& task) {
  std::vector<std::string> paths;
  for (const auto& n : task.nodes()) paths.push_back(n.path);
  return joined(paths);
}

// The parameters a flat node ends up with (later assignments win), by name.
std::map<std::string, std::string> effective_parameters(const FlatNode& node) {
  std::map<std::string, std::string> out;
  for (const auto& p : node.params) out[p.name] = p.value;
  return out;
}

std::string edge_text(const FlatGraph& g, const FlatEdge& e) {
  return g.nodes[e.from].path + "." + e.from_port + " -> " + g.nodes[e.to].path + "." + e.to_port +
         (e.delay ? " (delay " + std::to_string(e.delay) + ")" : "");
}

// What differs between two versions of a task that a swap cannot apply: added or removed
// components and connections (the structure is fixed while a task runs, thesis §3.1.1).
std::vector<std::string> structural_differences(const FlatGraph& before, const FlatGraph& after) {
  std::vector<std::string> out;
  for (const auto& n : before.nodes)
    if (after.find_node(n.path) == after.nodes.size()) out.push_back("component '" + n.path + "' removed");
  for (const auto& n : after.nodes)
    if (before.find_node(n.path) == before.nodes.size()) out.push_back("component '" + n.path + "' added");
  std::set<std::string> a, b;
  for (const auto& e : before.edges) a.insert(edge_text(before, e));
  for (const auto& e : after.edges) b.insert(edge_text(after, e));
  for (const auto& e : a)
    if (!b.count(e)) out.push_back("connection " + e + " removed");
  for (const auto& e : b)
    if (!a.count(e)) out.push_back("connection " + e + " added");
  return out;
}

constexpr const char* kHelp =
    "commands: swap <component> <type> | set <component> <param> <value> | reload <library file, file name or "
    "type> | apply | status | log | stop | help";

}  // namespace

HotSwap::HotSwap(Task& task, Executor& executor, PluginHost& host, HotSwapOptions options)
    : task_(task), executor_(executor), host_(host), options_(std::move(options)) {
  if (!options_.task_file.empty()) {
    Diagnostics diags;
    TaskDef def = load_task_file(options_.task_file, diags);
    current_ = flatten(def, diags);
    apply_overrides(current_, options_.overrides, diags);
    have_current_ = !diags.has_errors();
  }
  if (options_.watch_period_s > 0.0) {
    watch_ = std::make_unique<FileWatch>();
    refresh_watch_list();
    next_poll_ = std::chrono::steady_clock::now();
  }
}

// Requests nobody will apply any more get an answer, not a broken promise.
HotSwap::~HotSwap() { close(); }

void HotSwap::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  for (auto& p : queue_) p->reply.set_value("error: the task stopped before the request was applied");
  queue_.clear();
}

std::future<std::string> HotSwap::submit(std::string command, std::string source) {
  auto pending = std::make_unique<Pending>();
  pending->command = std::move(command);
  pending->source = std::move(source);
  pending->submitted = std::chrono::steady_clock::now();
  auto future = pending->reply.get_future();
  std::lock_guard lock(mutex_);
  if (closed_) {
    pending->reply.set_value("error: the task has stopped");
    return future;
  }
  queue_.push_back(std::move(pending));
  executor_.wake();  // applied in the idle time before the next cycle
  return future;
}

void HotSwap::apply_pending() {
  std::vector<std::unique_ptr<Pending>> batch;
  {
    std::lock_guard lock(mutex_);
    batch.swap(queue_);
  }
  for (auto& p : batch) {
    bool ok = false;
    std::string reply;
    try {
      reply = execute(p->command, ok);
    } catch (const std::exception& e) {  // a plugin that throws where it should refuse
      reply = std::string("threw: ") + e.what();
      ok = false;
    }
    reply = (ok ? "ok: " : "error: ") + reply;
    record(p->source, p->command, ok, reply, p->submitted);
    p->reply.set_value(reply);
  }
  if (watch_ && std::chrono::steady_clock::now() >= next_poll_) {
    next_poll_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                         std::chrono::duration<double>(options_.watch_period_s));
    poll_watch();
  }
}

std::vector<SwapRecord> HotSwap::records() const {
  std::lock_guard lock(mutex_);
  return records_;
}

void HotSwap::record(const std::string& source, const std::string& request, bool ok, const std::string& result,
                     std::chrono::steady_clock::time_point submitted) {
  SwapRecord r;
  r.when = std::chrono::system_clock::now();
  r.cycle = executor_.cycle();
  r.task_time_s = r.cycle * task_.settings().period_s;
  r.source = source;
  r.request = request;
  r.ok = ok;
  r.result = result;
  r.latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - submitted).count();
  // Queries are answered, not logged as swaps.
  const std::string verb = split_words(request).empty() ? "" : split_words(request).front();
  if (verb != "status" && verb != "log" && verb != "help") {
    if (ok) spdlog::info("hot swap at cycle {} ({}): {} -> {}", r.cycle, source, request, result);
    else spdlog::warn("hot swap at cycle {} ({}): {} -> {}", r.cycle, source, request, result);
    std::lock_guard lock(mutex_);
    if (records_.size() >= kMaxRecords) records_.erase(records_.begin());
    records_.push_back(std::move(r));
  }
}

std::string HotSwap::execute(const std::string& command, bool& ok) {
  const auto words = split_words(command);
  if (words.empty()) return kHelp;
  const std::string& verb = words.front();
  if (verb == "swap") return swap_type(words, ok);
  if (verb == "set") return set_parameter(words, ok);
  if (verb == "reload") {
    if (words.size() != 2) return "usage: reload <library file, file name or type>";
    return reload_library(words[1], ok);
  }
  if (verb == "apply") return apply_task_file(ok);
  ok = true;
  if (verb == "status") return status();
  if (verb == "log") return log_text();
  if (verb == "help") return kHelp;
  if (verb == "stop") {
    executor_.request_stop("stop requested on the control channel");
    return "the task stops after this cycle";
  }
  ok = false;
  return "unknown command '" + verb + "'; " + kHelp;
}

std::string HotSwap::safety_refusal(std::size_t node) const {
  if (options_.allow_safety_changes) return {};
  const auto& n = task_.nodes()[node];
  const std::string& why = n.component->safety_role();
  if (why.empty()) return {};
  return "'" + n.path + "' (" + n.type + ") is a safety component and refuses live changes: " + why +
         "; stop the task to change it (or run with --allow-safety-changes, for development)";
}

std::string HotSwap::swap_type(const std::vector<std::string>& words, bool& ok) {
  if (words.size() != 3) return "usage: swap <component> <type>";
  const std::size_t node = task_.find(words[1]);
  if (node == task_.nodes().size()) return "no component '" + words[1] + "' in the task (components: " + paths_of(task_) + ")";
  if (auto why = safety_refusal(node); !why.empty()) return why;
  std::string error;
  ComponentHandle replacement = host_.create(words[2], error);
  if (!replacement) return error;
  std::vector<std::string> not_carried;
  if (auto why = executor_.replace(node, std::move(replacement), {}, &not_carried))
    return "'" + words[1] + "' keeps running as " + task_.nodes()[node].type + ": " + *why;
  const std::string was = task_.nodes()[node].type;
  task_.set_node_type(node, words[2]);
  ok = true;
  return "'" + words[1] + "' is now " + words[2] + " (was " + was + ")" +
         (not_carried.empty() ? "" : "; parameters not carried over: " + joined(not_carried));
}

std::string HotSwap::set_parameter(const std::vector<std::string>& words, bool& ok) {
  if (words.size() < 4) return "usage: set <component> <param> <value>";
  const std::size_t node = task_.find(words[1]);
  if (node == task_.nodes().size()) return "no component '" + words[1] + "' in the task (components: " + paths_of(task_) + ")";
  if (auto why = safety_refusal(node); !why.empty()) return why;
  std::vector<std::string> rest(words.begin() + 3, words.end());
  const std::string value = joined(rest, " ");
  std::string error;
  ComponentHandle replacement = host_.create(task_.nodes()[node].type, error);
  if (!replacement) return error;
  if (!replacement->find_parameter(words[2]))
    return "'" + words[1] + "' (" + task_.nodes()[node].type + ") has no parameter '" + words[2] + "'";
  if (auto e = replacement->set_parameter_text(words[2], value))
    return "parameter '" + words[2] + "' of '" + words[1] + "': " + e->message;
  std::vector<std::string> not_carried;
  if (auto why = executor_.replace(node, std::move(replacement), {true, {words[2]}}, &not_carried))
    return "'" + words[1] + "' keeps its old parameters: " + *why;
  ok = true;
  return words[1] + "." + words[2] + " = " + value;
}

std::string HotSwap::reload_library(const std::string& name, bool& ok) {
  // The library: a path, the file name of a loaded library, or a type it provides.
  fs::path file;
  if (name.find('/') != std::string::npos) {
    file = name;
  } else if (const ComponentType* t = host_.find(name)) {
    file = t->library;
  } else {
    for (const auto& r : host_.libraries())
      if (r.path.filename() == name) file = r.path;
    if (file.empty()) return "no loaded plugin library or component type named '" + name + "'";
  }
  auto staged_or_error = host_.stage_library(file);
  if (auto* why = std::get_if<std::string>(&staged_or_error)) return *why + "; the running build stays";
  StagedLibrary& staged = std::get<StagedLibrary>(staged_or_error);

  // Every component made from the old build gets an instance of the new one, all checked
  // (interfaces, parameters, configuration) before any is committed.
  struct Change {
    std::size_t node;
    ComponentHandle instance;
  };
  std::vector<Change> changes;
  std::vector<std::string> kept_safe;  // safety components stay on the build they started with
  for (std::size_t i = 0; i < task_.nodes().size(); ++i) {
    const ComponentType* old_type = host_.find(task_.nodes()[i].type);
    if (!old_type || old_type->library != staged.file) continue;
    if (!safety_refusal(i).empty()) {
      kept_safe.push_back(task_.nodes()[i].path + " (a safety component: no live changes)");
      continue;
    }
    std::string error;
    ComponentHandle instance = make_instance(*staged.find(task_.nodes()[i].type), error);
    if (!instance) return "'" + task_.nodes()[i].path + "': " + error + "; the running build stays";
    if (auto why = task_.prepare_replacement(i, *instance))
      return "'" + task_.nodes()[i].path + "': " + *why + "; the running build stays";
    changes.push_back({i, std::move(instance)});
  }
  const fs::path staged_file = staged.file;
  host_.commit_library(std::move(staged));
  std::vector<std::string> swapped, failed = kept_safe;
  for (auto& c : changes) {
    if (auto why = executor_.replace(c.node, std::move(c.instance), {true, {}, true}))
      failed.push_back(task_.nodes()[c.node].path + " (" + *why + ")");
    else
      swapped.push_back(task_.nodes()[c.node].path);
  }
  if (watch_) watch_->rebase(staged_file);
  refresh_watch_list();
  ok = failed.empty();
  std::string out = "reloaded " + file.filename().string() + "; " + std::to_string(swapped.size()) +
                    " component(s) on the new build" + (swapped.empty() ? "" : ": " + joined(swapped));
  if (!failed.empty()) out += "; kept on the old build: " + joined(failed);
  return out;
}

std::string HotSwap::apply_task_file(bool& ok) {
  if (options_.task_file.empty()) return "the task was not loaded from a file";
  Diagnostics diags;
  TaskDef def = load_task_file(options_.task_file, diags);
  FlatGraph next = flatten(def, diags);
  apply_overrides(next, options_.overrides, diags);
  if (diags.has_errors()) {
    std::vector<std::string> errors;
    for (const auto& d : diags.all()) errors.push_back(d.str());
    return options_.task_file + " has errors, nothing applied: " + joined(errors, " | ");
  }
  if (!have_current_) {
    current_ = std::move(next);
    have_current_ = true;
    return "nothing to compare with: the file was unreadable when the task started; taken as the reference";
  }
  if (auto diffs = structural_differences(current_, next); !diffs.empty())
    return "the task's structure changed (" + joined(diffs) + "): restart the task to apply it";

  // Changed types and parameters: a fresh instance per changed component, configured exactly
  // as a new load would (no carry-over: a parameter removed from the file returns to its
  // default), all checked before any is committed.
  struct Change {
    std::size_t node;
    std::string type;
    ComponentHandle instance;
    std::string what;
  };
  std::vector<Change> changes;
  for (const FlatNode& after : next.nodes) {
    const FlatNode& before = current_.nodes[current_.find_node(after.path)];
    if (after.type == before.type && effective_parameters(after) == effective_parameters(before)) continue;
    const std::size_t node = task_.find(after.path);
    if (node == task_.nodes().size()) return "component '" + after.path + "' is not in the running task";
    if (auto why = safety_refusal(node); !why.empty()) return after.where.str() + ": " + why + "; nothing applied";
    std::string error;
    ComponentHandle instance = host_.create(after.type, error);
    if (!instance) return after.where.str() + ": '" + after.path + "': " + error + "; nothing applied";
    for (const auto& [name, value] : effective_parameters(after))
      if (auto e = instance->set_parameter_text(name, value))
        return after.where.str() + ": parameter '" + name + "' of '" + after.path + "': " + e->message + "; nothing applied";
    if (auto why = task_.prepare_replacement(node, *instance, {false, {}}))
      return after.where.str() + ": '" + after.path + "': " + *why + "; nothing applied";
    std::vector<std::string> changed;
    if (after.type != before.type) changed.push_back("type " + before.type + " -> " + after.type);
    const auto a = effective_parameters(before), b = effective_parameters(after);
    for (const auto& [name, value] : b)
      if (!a.count(name) || a.at(name) != value) changed.push_back(name + "=" + value);
    for (const auto& [name, value] : a)
      if (!b.count(name)) changed.push_back(name + " back to its default");
    changes.push_back({node, after.type, std::move(instance), after.path + " (" + joined(changed) + ")"});
  }
  if (changes.empty()) {
    ok = true;
    current_ = std::move(next);
    return "no change to apply";
  }
  std::vector<std::string> applied, failed;
  for (auto& c : changes) {
    if (auto why = executor_.replace(c.node, std::move(c.instance), {false, {}, true})) {
      failed.push_back(c.what + ": " + *why);
      continue;
    }
    task_.set_node_type(c.node, c.type);
    applied.push_back(c.what);
  }
  current_ = std::move(next);
  refresh_watch_list();
  ok = failed.empty();
  return "applied " + joined(applied, "; ") + (failed.empty() ? "" : "; not applied: " + joined(failed, "; "));
}

std::string HotSwap::status() const {
  std::ostringstream out;
  out << "cycle " << executor_.cycle() << "; " << task_.nodes().size() << " components:";
  for (const auto& n : task_.nodes()) {
    const ComponentType* t = host_.find(n.type);
    out << " " << n.path << "=" << n.type << (t ? " (" + t->library.filename().string() + ")" : "") << ";";
  }
  return out.str();
}

std::string reply_as_lines(std::string reply) {
  for (std::size_t at = reply.find(HotSwap::kEntrySeparator); at != std::string::npos;
       at = reply.find(HotSwap::kEntrySeparator, at + 3))
    reply.replace(at, 1, "\n  ");
  return reply;
}

std::string HotSwap::log_text() const {
  std::lock_guard lock(mutex_);
  if (records_.empty()) return "no swap yet";
  std::ostringstream out;
  const std::size_t first = records_.size() > 20 ? records_.size() - 20 : 0;
  for (std::size_t i = first; i < records_.size(); ++i)
    out << (i > first ? std::string(1, kEntrySeparator) : "") << "cycle " << records_[i].cycle << " " << records_[i].request << " -> "
        << records_[i].result;
  return out.str();
}

void HotSwap::refresh_watch_list() {
  if (!watch_) return;
  std::set<fs::path> files;
  for (const auto& n : task_.nodes())
    if (const ComponentType* t = host_.find(n.type); t && !t->library.empty()) files.insert(t->library);
  if (!options_.task_file.empty()) {
    std::error_code ec;
    files.insert(fs::weakly_canonical(options_.task_file, ec));
    // The tasks it extends and the composite files it includes, as the loader resolved them.
    Diagnostics diags;
    const TaskDef def = load_task_file(options_.task_file, diags);
    for (const auto& base : def.extends) files.insert(fs::weakly_canonical(base, ec));
    std::vector<const GraphDef*> todo{&def};
    while (!todo.empty()) {
      const GraphDef* g = todo.back();
      todo.pop_back();
      for (const auto& c : g->composites)
        if (c.def) {
          files.insert(fs::weakly_canonical(c.def->file, ec));
          todo.push_back(c.def.get());
        }
    }
  }
  watch_->watch({files.begin(), files.end()});
}

void HotSwap::poll_watch() {
  bool task_files_changed = false;
  for (const fs::path& file : watch_->poll()) {
    if (file.extension() == ".so") {
      bool ok = false;
      const auto submitted = std::chrono::steady_clock::now();
      std::string reply;
      try {
        reply = reload_library(file.string(), ok);
      } catch (const std::exception& e) {
        reply = std::string("threw: ") + e.what();
      }
      record("watch", "reload " + file.string(), ok, (ok ? "ok: " : "error: ") + reply, submitted);
    } else {
      task_files_changed = true;
    }
  }
  if (task_files_changed) {
    bool ok = false;
    const auto submitted = std::chrono::steady_clock::now();
    const std::string reply = apply_task_file(ok);
    record("watch", "apply " + options_.task_file, ok, (ok ? "ok: " : "error: ") + reply, submitted);
  }
}

}  // namespace agarre

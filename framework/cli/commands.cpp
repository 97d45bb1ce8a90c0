#include "commands.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <boost/dll/runtime_symbol_info.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "agarre/host/control_channel.hpp"
#include "agarre/host/executor.hpp"
#include "agarre/host/hot_swap.hpp"
#include "agarre/host/reference.hpp"
#include "agarre/host/xml_loader.hpp"
#include "agarre/text/atomic_write.hpp"
#include "run_output.hpp"

namespace agarre::cli {
namespace {


std::atomic<int> g_interrupts{0};

// Async-signal-safe: a counter only; the cycle callback turns it into a stop after the current
// cycle. A second signal while a long step runs ends the process at once (the files of the
// run are then left marked incomplete, docs/cli.md).
extern "C" void on_interrupt(int) {
  if (g_interrupts.fetch_add(1) >= 1) {
    static constexpr char msg[] = "\nagarre: interrupted again: stopping now, without finishing the cycle\n";
    [[maybe_unused]] const auto n = ::write(2, msg, sizeof msg - 1);
    ::_exit(exit_interrupted);
  }
}

void setup_logging(const CommonOptions& c) {
  auto logger = spdlog::stderr_color_mt("agarre");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_level(spdlog::level::from_str(c.log_level));
}

// Search path: --plugin-path, AGARRE_PLUGIN_PATH, then the folder beside this executable
// (works in the build tree and in an install prefix alike).
void add_paths(PluginHost& host, const CommonOptions& c) {
  for (const auto& p : c.plugin_paths) host.add_search_path(p);
  host.add_environment_paths();
  host.add_program_paths(boost::dll::program_location().parent_path().string());
}

void print(const Diagnostics& d) {
  for (const auto& x : d.all()) std::cerr << x.str() << "\n";
}

bool parse_sets(const std::vector<std::string>& sets, std::vector<ParamOverride>& out) {
  for (const auto& s : sets) {
    auto r = parse_override(s);
    if (auto* err = std::get_if<std::string>(&r)) {
      std::cerr << "--set: " << *err << "\n";
      return false;
    }
    out.push_back(std::get<ParamOverride>(r));
  }
  return true;
}

int write_out(const std::string& file, const std::string& content) {
  if (file.empty()) {
    std::cout << content;
    return exit_ok;
  }
  // Whole or absent, even if the process is killed or the disk fills while it writes.
  const text::FileWrite written = text::write_file_atomically(file, content);
  if (!written.ok) {
    std::cerr << written.error << "\n";
    return exit_run_failed;
  }
  return exit_ok;
}

// Waits for the run loop to apply a control request (it does between two cycles).
std::string await_reply(std::future<std::string> reply) {
  if (reply.wait_for(std::chrono::seconds(30)) != std::future_status::ready)
    return "error: not applied within 30 s (is the task blocked in a cycle?)";
  return reply.get();
}

std::filesystem::path control_socket_path(const std::string& requested, const std::string& task_name) {
  if (requested != "auto") return requested;
  return default_control_folder() / (task_name + "-" + std::to_string(::getpid()) + ".sock");
}

nlohmann::json swaps_json(const std::vector<SwapRecord>& records) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : records)
    out.push_back({{"cycle", r.cycle},
                   {"task_time_s", r.task_time_s},
                   {"unix_time_s", std::chrono::duration<double>(r.when.time_since_epoch()).count()},
                   {"source", r.source},
                   {"request", r.request},
                   {"ok", r.ok},
                   {"result", r.result},
                   {"latency_s", r.latency_s}});
  return out;
}

nlohmann::json sequencer_json(const SequencerReport& r) {
  nlohmann::json history = nlohmann::json::array();
  for (const auto& v : r.history) {
    nlohmann::json h{{"state", v.state}, {"entered_cycle", v.entered_cycle}, {"entered_time_s", v.entered_time_s}};
    if (v.left) {
      h["left_cycle"] = v.left->cycle;
      h["left_time_s"] = v.left->time_s;
      h["event"] = v.left->event;
      h["signal"] = v.left->signal;
      h["component"] = v.left->component;
      h["detail"] = v.left->detail;
      h["to"] = v.left->to;
    }
    history.push_back(std::move(h));
  }
  return {{"name", r.name},   {"type", r.type},         {"outcome", r.outcome},
          {"reason", r.reason}, {"final_state", r.final_state}, {"history", std::move(history)}};
}

// "[12.3 s] grasp_approach -> final_close (converged from approach/law)"
std::string transition_line(const SequencerTransition& t) {
  const std::string how = t.signal == t.event ? t.event : t.event + ", signal '" + t.signal + "'";
  return fmt::format("[{:.1f} s] {} -> {} ({} from {}{})", t.time_s, t.from, t.to, how, t.component,
                     t.detail.empty() ? "" : ": " + t.detail);
}

}  // namespace

int ctl_command(const CtlOptions& opts) {
  std::filesystem::path socket = opts.socket;
  if (socket.empty()) {
    std::vector<std::filesystem::path> found;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(default_control_folder(), ec))
      if (entry.path().extension() == ".sock") found.push_back(entry.path());
    if (found.size() != 1) {
      std::cerr << "ctl: " << (found.empty() ? "no running task serves a control socket in " : "several sockets in ")
                << default_control_folder().string() << "; name one with --socket";
      for (const auto& f : found) std::cerr << "\n  " << f.string();
      std::cerr << "\n";
      return exit_usage;
    }
    socket = found.front();
  }
  std::string request;
  for (const auto& w : opts.words) request += (request.empty() ? "" : " ") + w;
  std::string error;
  const auto reply = control_request(socket, request, error, opts.timeout_s);
  if (!reply) {
    std::cerr << "ctl: " << error << "\n";
    return exit_run_failed;
  }
  std::cout << reply_as_lines(*reply) << "\n";
  return reply->rfind("ok: ", 0) == 0 ? exit_ok : exit_run_failed;
}

int validate_command(const CommonOptions& common, const std::string& task_file, const std::vector<std::string>& sets) {
  setup_logging(common);
  // Checked with the values a run without --out would have.
  std::vector<ParamOverride> overrides = out_overrides(task_file, default_out_dir(task_file));
  if (!parse_sets(sets, overrides)) return exit_usage;
  PluginHost host;
  add_paths(host, common);
  Diagnostics diags;
  // A behavior file is checked as a task of that one behavior, its inputs left open.
  auto task = Task::from_definition(load_task_or_behavior_file(task_file, diags), host, overrides, diags);
  print(diags);
  if (!task) {
    std::cerr << task_file << ": " << diags.error_count() << " error(s); the task was not run\n";
    return exit_invalid_task;
  }
  std::cout << task_file << ": valid (" << task->nodes().size() << " components, " << task->edges().size()
            << " connections, " << task->levels().size() << " levels)\n";
  return exit_ok;
}

int run_command(const CommonOptions& common, const RunOptions& given) {
  setup_logging(common);
  RunOptions opts = given;
  // ${out}: the parameters that name it become overrides, before the --set ones.
  const std::string out_dir = opts.out_dir.empty() ? default_out_dir(opts.task_file) : opts.out_dir;
  std::vector<ParamOverride> overrides = out_overrides(opts.task_file, out_dir);
  if (!opts.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opts.out_dir, ec);
    if (ec) {
      std::cerr << "--out: cannot create '" << opts.out_dir << "': " << ec.message() << "\n";
      return exit_usage;
    }
    if (opts.report_file.empty()) opts.report_file = (std::filesystem::path(opts.out_dir) / "report.json").string();
  }
  const std::size_t out_parameters = overrides.size();
  if (!parse_sets(opts.sets, overrides)) return exit_usage;
  PluginHost host;
  add_paths(host, common);
  Diagnostics diags;
  auto task = Task::from_file(opts.task_file, host, overrides, diags);
  print(diags);
  if (!task) {
    std::cerr << opts.task_file << ": " << diags.error_count() << " error(s); the task was not run\n";
    return exit_invalid_task;
  }
  auto& s = task->settings();
  if (opts.cycles >= 0) s.cycles = static_cast<std::uint64_t>(opts.cycles);
  if (opts.clock == "free") s.clock = ClockMode::free;
  if (opts.clock == "wall") s.clock = ClockMode::wall;
  spdlog::info("task '{}': {} components, {} connections, period {} s, {} thread(s)", s.name, task->nodes().size(),
               task->edges().size(), s.period_s, s.threads);
  if (out_parameters > 0) spdlog::info("output folder (${{out}} in {} parameter(s)): {}", out_parameters, out_dir);
  std::vector<ShownValue> shown(opts.shows.size());
  for (std::size_t k = 0; k < opts.shows.size(); ++k)
    if (const std::string why = resolve_shown(*task, opts.shows[k], shown[k]); !why.empty()) {
      std::cerr << why << "\n";
      return exit_usage;
    }

  Executor exec(*task);
  std::map<std::string, std::uint64_t> failure_logged;
  exec.on_signal([&](const Signal& sig) {
    if (sig.name == signal::failed) {
      // First failure of a component in full, then one line every 100 repetitions.
      const auto n = ++failure_logged[sig.component];
      if (n == 1 || n % 100 == 0)
        spdlog::error("[{}] cycle {}: step failed ({} time(s)): {}", sig.component, sig.cycle, n, sig.detail);
    } else {
      spdlog::info("[{}] cycle {}: signal '{}'{}", sig.component, sig.cycle, sig.name, sig.detail.empty() ? "" : ": " + sig.detail);
    }
  });
  std::string state;  // the sequencer's, for the progress line
  if (const auto* seq = task->sequencer()) {
    state = seq->sequencer().initial_state();
    spdlog::info("sequencer '{}' ({}): starts in '{}'", seq->name, seq->type, state);
    exec.on_transition([&state](const SequencerTransition& t) {
      state = t.to;
      spdlog::info("{}", transition_line(t));
    });
  }
  // Hot swap: commands from the control socket and the console, the watch of files.
  std::shared_ptr<HotSwap> hot_swap;  // shared with the console thread, which may outlive the run
  ControlServer control;
  if (!opts.control_socket.empty() || opts.console || opts.watch_period_s > 0.0) {
    hot_swap = std::make_shared<HotSwap>(*task, exec, host, HotSwapOptions{opts.task_file, overrides, opts.watch_period_s, opts.allow_safety_changes});
    if (opts.watch_period_s > 0.0)
      spdlog::info("watching the plugin libraries in use and the task's files every {} s", opts.watch_period_s);
  }
  if (!opts.control_socket.empty()) {
    const auto path = control_socket_path(opts.control_socket, s.name);
    if (auto why = control.start(path, [&](const std::string& line) { return await_reply(hot_swap->submit(line, "control")); })) {
      std::cerr << "--control: " << *why << "\n";
      return exit_usage;
    }
    spdlog::info("control socket {} (agarre ctl --socket {} help)", path.string(), path.string());
  }
  if (opts.console) {
    // Detached: a blocking read of standard input cannot be interrupted; the process ends anyway.
    std::thread([swap = hot_swap] {
      for (std::string line; std::getline(std::cin, line);)
        if (!line.empty()) std::cout << reply_as_lines(await_reply(swap->submit(line, "console"))) << std::endl;
    }).detach();
  }

  if (hot_swap) exec.set_idle_work([&] { hot_swap->apply_pending(); });
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  auto last = std::chrono::steady_clock::now();
  const auto t0 = last;
  g_interrupts.store(0);
  const RunResult r = exec.run([&](const CycleReport& rep) {
    if (g_interrupts.load() > 0) exec.request_stop("interrupted");
    if (opts.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::seconds(1)) return;
    last = now;
    std::string total = s.cycles ? " / " + std::to_string(*s.cycles) : "";
    std::string extra = state.empty() ? "" : "  " + state;
    for (const auto& v : shown) extra += "  " + shown_text(v);
    spdlog::info("cycle {}{}  task time {:.2f} s  step {:.3f} ms{}", rep.cycle + 1, total, rep.time_s, rep.compute_s * 1e3, extra);
  });
  if (hot_swap) hot_swap->close();  // before the control thread is joined: it may be waiting on a reply
  control.stop();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::info("stopped after {} cycles ({}), task time {:.2f} s, wall {:.2f} s, median cycle {:.3f} ms, max {:.3f} ms, {} overrun(s), {} failure(s)",
               r.cycles, r.stop_reason, r.time_s, wall, r.median_compute_s * 1e3, r.max_compute_s * 1e3, r.overruns,
               r.failures.size());
  if (r.sequencer) {
    const auto line = fmt::format("sequencer '{}': {} in '{}': {}", r.sequencer->name, r.sequencer->outcome, r.sequencer->final_state,
                                  r.sequencer->reason);
    if (r.sequencer->outcome == "failed") spdlog::error("{}", line);
    else spdlog::info("{}", line);
  }
  if (!opts.report_file.empty()) {
    nlohmann::json j{{"task", s.name},          {"file", opts.task_file},         {"cycles", r.cycles},
                     {"task_time_s", r.time_s}, {"wall_time_s", wall},            {"stop_reason", r.stop_reason},
                     {"overruns", r.overruns},  {"median_cycle_s", r.median_compute_s}, {"max_cycle_s", r.max_compute_s}};
    j["dropped_signals"] = r.dropped_signals;
    for (const auto& f : r.failures) j["failures"].push_back({{"component", f.component}, {"cycle", f.cycle}, {"what", f.what}});
    for (const auto& sig : r.signals)
      j["signals"].push_back({{"component", sig.component}, {"name", sig.name}, {"detail", sig.detail}, {"cycle", sig.cycle}, {"time_s", sig.time_s}});
    if (hot_swap) j["swaps"] = swaps_json(hot_swap->records());
    if (r.sequencer) {
      j["sequencer"] = sequencer_json(*r.sequencer);
      j["outcome"] = r.sequencer->outcome;
    }
    if (write_out(opts.report_file, j.dump(2) + "\n") != exit_ok) return exit_run_failed;
  }
  // A mission's failure is the run's failure; one that did not end is not a success either.
  if (r.stop_reason == "interrupted") return exit_interrupted;
  if (r.sequencer && r.sequencer->outcome == "failed") return exit_run_failed;
  if (r.sequencer && r.sequencer->outcome == "unfinished") return exit_unfinished;
  return r.ok() ? exit_ok : exit_run_failed;
}

int plugins_command(const CommonOptions& common, bool verbose) {
  setup_logging(common);
  PluginHost host;
  add_paths(host, common);
  Diagnostics diags;
  host.discover(diags);
  print(diags);
  if (host.types().empty()) {
    std::string folders;
    for (const auto& p : host.search_paths()) folders += (folders.empty() ? "" : ", ") + p.string();
    std::cerr << "no component type found: no plugin library loaded from the search path (" << folders
              << "); run 'agarre plugins -v' to see each folder and library\n";
    if (!verbose) return exit_not_found;
  }
  std::size_t width = 0;
  for (const auto* t : host.types()) width = std::max(width, t->type_name.size());
  for (const auto* t : host.types()) {
    const std::string kind = is_sequencer_type(*t) ? "sequencer" : std::string(to_string(t->manifest.kind()));
    std::cout << t->type_name << std::string(width + 2 - t->type_name.size(), ' ') << kind
              << std::string(kind.size() < 10 ? 10 - kind.size() : 1, ' ') << t->summary << "\n";
  }
  if (verbose) {
    std::cout << "\nsearch path:\n";
    for (const auto& p : host.search_paths()) std::cout << "  " << p.string() << "\n";
    std::cout << "libraries:\n";
    for (const auto& l : host.libraries())
      std::cout << "  " << l.path.string()
                << (l.loaded                   ? "  ok (" + l.package + " " + l.library_version + ")"
                    : !l.shadowed_by.empty() ? "  shadowed by " + l.shadowed_by.string()
                                             : "  NOT LOADED: " + l.error)
                << "\n";
  } else if (!host.failed_libraries().empty()) {
    std::cerr << host.failed_libraries().size() << " librar(y/ies) failed to load; run 'agarre plugins -v' to see why\n";
  }
  return host.types().empty() ? exit_not_found : exit_ok;
}

int describe_command(const CommonOptions& common, const std::string& what, bool markdown, const std::string& out_file) {
  setup_logging(common);
  PluginHost host;
  add_paths(host, common);
  Diagnostics diags;
  host.discover(diags);
  if (markdown && what.empty()) return write_out(out_file, reference_markdown(host));
  if (what.size() > 4 && what.substr(what.size() - 4) == ".xml") {
    Diagnostics d;
    auto def = load_composite_file(what, d);
    print(d);
    if (!def) return exit_not_found;
    return write_out(out_file, describe_composite_text(*def));
  }
  const ComponentType* t = host.find(what);
  if (!t) {
    const auto hint = did_you_mean(what, host.type_names());
    std::cerr << "unknown component type '" << what << "'" << (hint.empty() ? "" : " (" + hint + ")")
              << "; 'agarre plugins' lists the known types\n";
    return exit_not_found;
  }
  std::string text = markdown ? describe_markdown(*t) : describe_text(*t);
  // A sequencer's machine: its states and events, which the XML binds (docs/task-xml.md#sequencer).
  std::string error;
  // (describe_markdown shows a sequencer's states and events itself.)
  if (const ComponentHandle c = make_instance(*t, error); !markdown && c && as_sequencer(c.get())) {
    // The text reference calls a port-less type a sensor; its kind is sequencer.
    const std::string from = " (sensor)\n";
    if (const auto at = text.find(from); at != std::string::npos) text.replace(at, from.size(), " (sequencer)\n");
    text += "\n" + describe_sequencer_text(*as_sequencer(c.get()));
  }
  return write_out(out_file, text);
}

int schema_command(const CommonOptions& common, const std::string& out_file) {
  setup_logging(common);
  PluginHost host;
  add_paths(host, common);
  Diagnostics diags;
  host.discover(diags);
  return write_out(out_file, task_schema_xsd(host));
}

}  // namespace agarre::cli

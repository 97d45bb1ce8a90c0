// What `agarre run` leaves and shows (docs/cli.md): the run's output folder, which the task's
// parameter values name as ${out} (--out DIR, default out/<task name>), and the values --show
// adds to the progress line. Header-only: used by commands.cpp alone.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "agarre/host/flat_graph.hpp"
#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"
#include "agarre/slot.hpp"
#include "agarre/types/basic.hpp"

namespace agarre::cli {

inline constexpr std::string_view kOutVariable = "${out}";

inline std::string replace_out(std::string value, const std::string& out_dir) {
  for (auto at = value.find(kOutVariable); at != std::string::npos; at = value.find(kOutVariable, at + out_dir.size()))
    value.replace(at, kOutVariable.size(), out_dir);
  return value;
}

// The folder ${out} stands for: --out, else out/<task name> (the task's name attribute).
inline std::string default_out_dir(const std::string& task_file) {
  Diagnostics ignored;  // the real load reports them
  const TaskDef def = load_task_file(task_file, ignored);
  return "out/" + (def.name.empty() ? std::string("task") : def.name);
}

// One override per component parameter whose value (as the task and its composites set it) holds
// ${out}, with the folder substituted: applied before the --set ones, as if the user had typed
// them, so that `--set` still wins and a hot-swap `apply` re-reads the file the same way.
inline std::vector<ParamOverride> out_overrides(const std::string& task_file, const std::string& out_dir) {
  Diagnostics ignored;
  const TaskDef def = load_task_file(task_file, ignored);
  const FlatGraph g = flatten(def, ignored);
  std::vector<ParamOverride> out;
  for (const auto& node : g.nodes) {
    std::map<std::string, std::string> last;  // later assignments win
    for (const auto& p : node.params) last[p.name] = p.value;
    for (const auto& [name, value] : last)
      if (value.find(kOutVariable) != std::string::npos) out.push_back({node.path + "." + name, replace_out(value, out_dir)});
  }
  return out;
}

// --show path.port[index]: a component output printed on the progress line.
struct ShownValue {
  std::string label;
  const OutputBase* output = nullptr;
  int index = -1;  // of a list of numbers; -1: all of them
};

// Resolves "path.port" or "path.port[i]" in the built task; an error sentence when it cannot.
inline std::string resolve_shown(const Task& task, const std::string& spec, ShownValue& shown) {
  std::string name = spec;
  shown.index = -1;
  if (const auto open = name.find('['); open != std::string::npos) {
    if (name.back() != ']') return "--show '" + spec + "': expected path.port or path.port[index]";
    try {
      shown.index = std::stoi(name.substr(open + 1, name.size() - open - 2));
    } catch (const std::exception&) {
      return "--show '" + spec + "': the index is not a number";
    }
    if (shown.index < 0) return "--show '" + spec + "': the index is negative";
    name = name.substr(0, open);
  }
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return "--show '" + spec + "': expected path.port (a component's path, a dot, an output)";
  const std::string path = name.substr(0, dot), port = name.substr(dot + 1);
  const std::size_t node = task.find(path);
  if (node == task.nodes().size()) return "--show '" + spec + "': no component '" + path + "' (composites: give the inner path, e.g. mission/approach/law)";
  shown.output = task.nodes()[node].component->find_output(port);
  if (!shown.output) return "--show '" + spec + "': component '" + path + "' has no output '" + port + "'";
  const TypeTag t = shown.output->type();
  if (!(t == type_tag<double>() || t == type_tag<std::vector<double>>() || t == type_tag<std::string>()))
    return "--show '" + spec + "': output type " + t.str() + " cannot be shown (double, list of double or string only)";
  if (shown.index >= 0 && t != type_tag<std::vector<double>>())
    return "--show '" + spec + "': an index needs a list output, and '" + path + "." + port + "' is a " + t.str() + " (drop the [" +
           std::to_string(shown.index) + "])";
  shown.label = port + (shown.index >= 0 ? "[" + std::to_string(shown.index) + "]" : "");
  return {};
}

// "label value", "label -" when absent this cycle. Read between cycles, on the run's thread.
inline std::string shown_text(const ShownValue& s) {
  const SlotBase* slot = s.output->slot();
  if (!slot || !slot->present()) return s.label + " -";
  const TypeTag t = s.output->type();
  if (t == type_tag<double>()) return fmt::format("{} {:.4g}", s.label, static_cast<const TypedSlot<double>*>(slot)->value);
  if (t == type_tag<std::string>()) {
    const std::string& v = static_cast<const TypedSlot<std::string>*>(slot)->value;
    return s.label + " '" + (v.size() > 40 ? v.substr(0, 40) + "...'" : v + "'");
  }
  const auto& v = static_cast<const TypedSlot<std::vector<double>>*>(slot)->value;
  if (s.index >= 0) return static_cast<std::size_t>(s.index) < v.size() ? fmt::format("{} {:.4g}", s.label, v[s.index]) : s.label + " -";
  std::string out = s.label + " [";
  for (std::size_t k = 0; k < v.size() && k < 8; ++k) out += fmt::format("{}{:.4g}", k ? " " : "", v[k]);
  return out + (v.size() > 8 ? " ...]" : "]");
}

}  // namespace agarre::cli

#include "sequencer_support.hpp"

#include <catch2/catch.hpp>

namespace agarre::test {

Loaded load_with_fixture(const std::string& xml, const std::string& path) {
  Loaded l;
  l.host = std::make_unique<PluginHost>();
  l.host->add_search_path(plugin_dir());
  l.host->add_search_path(SEQTEST_PLUGIN_DIR);
  TaskDef def = load_task_text(xml, path, l.diags);
  l.host->discover(l.diags);
  l.task = Task::build(def, *l.host, {}, l.diags);
  return l;
}

Traced run_traced(Task& task, const std::vector<std::string>& nodes) {
  Traced t;
  Executor ex(task);
  t.result = ex.run([&](const CycleReport&) {
    std::string line;
    for (const auto& n : nodes)
      if (output_value<double>(task, n, "out")) line += (line.empty() ? "" : " ") + n;
    t.stepped.push_back(line);
  });
  return t;
}

std::string mission_xml(const MissionSpec& spec) {
  const auto get = [](const std::map<std::string, std::string>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? std::string() : it->second;
  };
  std::string xml = "<task name=\"mission\">\n  <clock mode=\"free\" period=\"0.1\"/>\n  <run cycles=\"200\"/>\n";
  for (const char* id : {"sensor", "pre", "approach", "close", "lift", "reacq", "repos", "reopen", "retreat", "stop", "safety"}) {
    xml += "  <component id=\"" + std::string(id) + "\" type=\"seqtest.script\">";
    if (const auto r = get(spec.raise, id); !r.empty()) xml += "<param name=\"raise\" value=\"" + r + "\"/>";
    xml += get(spec.params, id) + "</component>\n";
  }
  xml += spec.task_extra;
  xml += "  <sequencer name=\"mission\" type=\"sequencing.grasp_mission\">\n" + spec.sequencer_params;
  const std::vector<std::pair<const char*, const char*>> states{
      {"pre_position", "pre"}, {"grasp_approach", "approach"}, {"final_close", "close"}, {"lift_verify", "lift"},
      {"re_acquire", "reacq"}, {"re_position", "repos"},       {"reopen", "reopen"},     {"retreat", "retreat"},
      {"safe_stop", "stop"}};
  for (const auto& [state, node] : states)
    xml += "    <state name=\"" + std::string(state) + "\" behaviors=\"" + node + "\" " + get(spec.state_attrs, state) + "/>\n";
  xml += R"(
    <event name="positioned" signal="pre:positioned"/>
    <event name="converged" signal="approach:converged"/>
    <event name="grasped" signal="close:grasped"/>
    <event name="verified" signal="lift:verified"/>
    <event name="lost" signal="approach:lost"/>
    <event name="backed_off" signal="reacq:finished"/>
    <event name="infeasible" signal="approach:infeasible"/>
    <event name="repositioned" signal="repos:finished"/>
    <event name="contact_lost" signal="close:contact_lost lift:contact_lost"/>
    <event name="slipped" signal="lift:slipped"/>
    <event name="opened" signal="reopen:finished"/>
    <event name="retreated" signal="retreat:finished"/>
    <event name="fault" signal="*:failed"/>
    <event name="stopped" signal="stop:finished"/>
)";
  xml += "  </sequencer>\n</task>\n";
  return xml;
}

std::string states_of(const SequencerReport& r) {
  std::string s;
  for (const auto& v : r.history) s += (s.empty() ? "" : " > ") + v.state;
  return s;
}

}  // namespace agarre::test

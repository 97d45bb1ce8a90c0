// Loading and validating a 200-component task (issue 2, target < 50 ms): four chains of 50
// demo components (ramp, sum with delayed feedback, gain/low-pass stages, nested composites,
// monitor), read from XML text with load_task_text and checked and instantiated by
// Task::build; against a host whose plugins are loaded, and including plugin discovery.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"
#include "bench_paths.hpp"

namespace {

using namespace agarre;
namespace fs = std::filesystem;

constexpr int kChains = 4;
constexpr int kPlainStages = 27;  // alternating demo.gain / demo.lowpass
constexpr int kPairs = 5;         // pair.xml: two stage.xml composites, four components
constexpr std::size_t kComponents = kChains * (1 + 1 + kPlainStages + 4 * kPairs + 1);
static_assert(kComponents == 200);

// The task text plus the composite files it includes, written once to a temporary folder.
class GeneratedTask {
 public:
  GeneratedTask() : dir_(fs::temp_directory_path() / ("agarre_bench_task_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    write("stage.xml", R"(<composite name="stage" doc="gain then low-pass">
  <input name="in" to="g.in"/>
  <output name="out" from="lp.out"/>
  <param name="alpha" to="lp.alpha" default="0.3"/>
  <component id="g" type="demo.gain"><param name="gain" value="1.01"/></component>
  <component id="lp" type="demo.lowpass"/>
  <connect from="g.out" to="lp.in"/>
</composite>
)");
    write("pair.xml", R"(<behavior name="pair" doc="two stages in series">
  <input name="in" to="first.in"/>
  <output name="out" from="second.out"/>
  <param name="alpha" to="first.alpha second.alpha"/>
  <composite id="first" file="stage.xml"/>
  <composite id="second" file="stage.xml"><param name="alpha" value="0.6"/></composite>
  <connect from="first.out" to="second.in"/>
</behavior>
)");
    text_ = make_text();
  }
  ~GeneratedTask() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& text() const { return text_; }
  // Names the in-memory text in messages and anchors the composite files.
  std::string path() const { return (dir_ / "task200.xml").string(); }

 private:
  void write(const std::string& name, const std::string& body) const { std::ofstream(dir_ / name) << body; }
  static std::string make_text() {
    std::string x = "<task name=\"task200\">\n  <clock mode=\"free\" period=\"0.01\"/>\n";
    auto component = [&x](const std::string& id, const char* type, const std::string& params = {}) {
      x += "  <component id=\"" + id + "\" type=\"" + type + "\">" + params + "</component>\n";
    };
    auto connect = [&x](const std::string& from, const std::string& to, int delay = 0) {
      x += "  <connect from=\"" + from + "\" to=\"" + to + "\"" + (delay ? " delay=\"1\"" : "") + "/>\n";
    };
    for (int c = 0; c < kChains; ++c) {
      const std::string p = "chain" + std::to_string(c) + "_";
      component(p + "source", "demo.ramp", "<param name=\"slope\" value=\"0.5\"/>");
      component(p + "mix", "demo.sum");
      connect(p + "source.value", p + "mix.a");
      std::string previous = p + "mix.out";
      for (int s = 0; s < kPlainStages; ++s) {
        const std::string id = p + "s" + std::to_string(s);
        if (s % 2 == 0) component(id, "demo.gain", "<param name=\"gain\" value=\"0.99\"/>");
        else component(id, "demo.lowpass", "<param name=\"alpha\" value=\"0.4\"/>");
        connect(previous, id + ".in");
        previous = id + ".out";
      }
      for (int k = 0; k < kPairs; ++k) {
        const std::string id = p + "pair" + std::to_string(k);
        x += "  <behavior id=\"" + id + "\" file=\"pair.xml\"><param name=\"alpha\" value=\"0.2\"/></behavior>\n";
        connect(previous, id + ".in");
        previous = id + ".out";
      }
      component(p + "monitor", "demo.monitor", "<param name=\"tolerance\" value=\"0.1\"/>");
      connect(previous, p + "monitor.value");
      connect(previous, p + "mix.b", 1);  // feedback: legal only because it is delayed
    }
    return x + "</task>\n";
  }

  fs::path dir_;
  std::string text_;
};

const GeneratedTask& generated() {
  static const GeneratedTask task;
  return task;
}

bool check_built(benchmark::State& state, const Task* task, const Diagnostics& diags) {
  if (task && task->nodes().size() == kComponents && !diags.has_errors()) return true;
  state.SkipWithError(("the generated task did not build: " + diags.str()).c_str());
  return false;
}

// Parsing alone: the task text and its composite files, no plugin involved.
void BM_ParseTask200(benchmark::State& state) {
  const auto& g = generated();
  for (auto _ : state) {
    Diagnostics diags;
    TaskDef def = load_task_text(g.text(), g.path(), diags);
    benchmark::DoNotOptimize(def.components.data());
  }
}

// Parse, flatten, instantiate 200 components, set and check parameters, configure, wire and
// type-check, schedule; destroying the task is inside the loop too.
void BM_LoadAndBuildTask200(benchmark::State& state) {
  const auto& g = generated();
  PluginHost host;
  host.add_search_path(agarre::bench::plugin_dir());
  Diagnostics discovery;
  host.discover(discovery);
  for (auto _ : state) {
    Diagnostics diags;
    const TaskDef def = load_task_text(g.text(), g.path(), diags);
    auto task = Task::build(def, host, {}, diags);
    if (!check_built(state, task.get(), diags)) break;
  }
}

// As above, from a new host that first finds and loads the plugin libraries on its path.
void BM_DiscoverLoadAndBuildTask200(benchmark::State& state) {
  const auto& g = generated();
  for (auto _ : state) {
    PluginHost host;
    host.add_search_path(agarre::bench::plugin_dir());
    Diagnostics diags;
    host.discover(diags);
    const TaskDef def = load_task_text(g.text(), g.path(), diags);
    auto task = Task::build(def, host, {}, diags);
    if (!check_built(state, task.get(), diags)) break;
  }
}

}  // namespace

BENCHMARK(BM_ParseTask200)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadAndBuildTask200)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DiscoverLoadAndBuildTask200)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

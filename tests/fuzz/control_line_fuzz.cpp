// libFuzzer target for the control socket's request lines (docs/hot-swap.md): each line is
// applied between two cycles of a running demo task, as `agarre run --control` does; any line
// gets a reply, the task keeps running. Lines naming library files are not tried (dlopen of
// arbitrary paths is not the parser).
#include <memory>

#include "agarre/host/executor.hpp"
#include "agarre/host/hot_swap.hpp"
#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"

namespace {

struct Running {
  std::unique_ptr<agarre::PluginHost> host = std::make_unique<agarre::PluginHost>();
  std::unique_ptr<agarre::Task> task;
  std::unique_ptr<agarre::Executor> executor;
  std::unique_ptr<agarre::HotSwap> swap;
  double t = 0.0;
};

Running& running() {
  static Running* const r = [] {
    auto* x = new Running();
    x->host->add_search_path(AGARRE_FUZZ_PLUGIN_DIR);
    agarre::Diagnostics diags;
    x->host->discover(diags);
    const auto def = agarre::load_task_text(R"(<task name="fuzz"><clock mode="free" period="0.1"/>
      <component id="source" type="demo.ramp"/><component id="filter" type="demo.lowpass"/>
      <component id="limit" type="demo.limit"/>
      <connect from="source.value" to="filter.in"/><connect from="filter.out" to="limit.in"/></task>)",
                                            "fuzz.xml", diags);
    x->task = agarre::Task::build(def, *x->host, {}, diags);
    if (!x->task) __builtin_trap();
    x->executor = std::make_unique<agarre::Executor>(*x->task);
    if (!x->executor->start()) __builtin_trap();
    x->swap = std::make_unique<agarre::HotSwap>(*x->task, *x->executor, *x->host);
    return x;
  }();
  return *r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string line(reinterpret_cast<const char*>(data), size);
  if (line.find("reload") != std::string::npos || line.find('/') != std::string::npos) return 0;
  Running& r = running();
  auto reply = r.swap->submit(line, "fuzz");
  r.swap->apply_pending();
  if (reply.get().empty()) __builtin_trap();
  r.executor->step_cycle(r.t += 0.1);
  return 0;
}

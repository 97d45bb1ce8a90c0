// libFuzzer target for the task loader: the input is the text of a task file. It is read,
// flattened (composites included from tests/xml/cases/behaviors, as if the input lived in
// tests/xml/cases) and built against the in-tree demo and core plugins, so that type,
// parameter and configure checks run too. Any input must give a task or diagnostics, never a
// crash, a leak, undefined behaviour or a hang. See docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "agarre/host/task.hpp"
#include "agarre/host/xml_loader.hpp"

namespace {

// Loaded once: loading plugins per input would measure dlopen, not the loader.
agarre::PluginHost& plugin_host() {
  static agarre::PluginHost* const host = [] {
    auto* h = new agarre::PluginHost();
    h->add_search_path(AGARRE_FUZZ_PLUGIN_DIR);
    agarre::Diagnostics diags;
    h->discover(diags);
    if (!h->find("demo.gain") || !h->find("core.replay")) {
      __builtin_trap();  // the plugins were not built: fuzzing without them checks little
    }
    return h;
  }();
  return *host;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  agarre::Diagnostics diags;
  const agarre::TaskDef def = agarre::load_task_text(text, AGARRE_FUZZ_TASK_DIR "/fuzz-input.xml", diags);
  // The input's <plugins path> are not searched: dlopen of arbitrary folders is not the loader.
  const auto task = agarre::Task::build(def, plugin_host(), {}, diags);
  // A task is built exactly when there is no error, and every error says what is wrong.
  if (static_cast<bool>(task) == diags.has_errors()) __builtin_trap();
  for (const auto& d : diags.all())
    if (d.message.empty()) __builtin_trap();
  return 0;
}

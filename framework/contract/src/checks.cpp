#include "checks.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "agarre/host/xml_loader.hpp"
#include "agarre/text/markup_escape.hpp"

// A check that counts when it passes and says what is wrong, in words, when it fails.
#define CONTRACT_CHECK(ok, why) \
  do {                          \
    INFO(why);                  \
    CHECK((ok));                \
  } while (false)
#define CONTRACT_REQUIRE(ok, why) \
  do {                            \
    INFO(why);                    \
    REQUIRE((ok));                \
  } while (false)

namespace agarre::contract {
namespace {

// Outputs whose type is fixed at configure time must have one once configure() succeeded.
void check_dynamic_outputs_typed(const Component& c) {
  for (const auto& out : c.outputs())
    if (out->is_dynamic() && static_cast<const DynamicOutput&>(*out).follows().empty())  // pass-throughs are typed when wired
      CONTRACT_CHECK(!static_cast<const DynamicOutput&>(*out).declared_type().is_any(),
                     "configure() succeeded but declared no type for output '" + out->name() +
                         "', which is fixed at configure time");
}

// The library under test in a host of its own. A partly loaded library still gives its
// good types (the load check reports the rest).
struct PluginUnderTest {
  PluginHost host;
  explicit PluginUnderTest(const std::string& library) {
    const auto why = host.load_library(library, true);
    if (why && why->rfind("partly loaded: ", 0) != 0) throw HarnessError("the host refused the library: " + *why);
  }
  const ComponentType& type(const std::string& name) const {
    const ComponentType* t = host.find(name);
    if (!t) throw HarnessError("the library no longer provides component type '" + name + "'");
    return *t;
  }
  ComponentHandle create(const std::string& name) const {
    std::string error;
    ComponentHandle c = host.create(name, error);
    if (!c) throw HarnessError(error);
    return c;
  }
};

std::vector<Setting> settings_for(const Options& o, const std::string& type) {
  std::vector<Setting> out;
  for (const auto& s : o.settings)
    if (s.type == type) out.push_back(s);
  return out;
}

std::string format_real(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

// A one-component task as a user would write it, with the <param> elements from line 3 on.
struct ParamTask {
  std::string file;
  std::string xml;
  int first_param_line = 3;
};
ParamTask param_task(const std::string& type, const std::vector<std::pair<std::string, std::string>>& params) {
  ParamTask t;
  t.file = "contract-" + type + ".xml";
  t.xml = "<task name=\"contract\">\n  <component id=\"under_test\" type=\"" + text::escape_markup(type) + "\">\n";
  for (const auto& [name, value] : params)
    t.xml += "    <param name=\"" + text::escape_markup(name) + "\" value=\"" + text::escape_markup(value) + "\"/>\n";
  t.xml += "  </component>\n</task>\n";
  return t;
}

// Loads the task through the XML loader and the task builder, as `agarre run` does, and
// returns the errors reported at `line`.
std::vector<Diagnostic> errors_at_line(PluginHost& host, const ParamTask& t, int line, std::string& all) {
  Diagnostics diags;
  const TaskDef def = load_task_text(t.xml, t.file, diags);
  const auto task = Task::build(def, host, {}, diags);
  all = diags.str();
  std::vector<Diagnostic> out;
  for (const auto& d : diags.all())
    if (d.severity == Severity::error && d.where.line == line) out.push_back(d);
  return out;
}

std::vector<CycleSample> run_alone(PluginHost& host, const std::string& type, const Options& o,
                                   bool throwing_neighbour) {
  Harness h(host, type, settings_for(o, type), InputFeed::all_silent, throwing_neighbour);
  h.start();
  std::vector<CycleSample> out;
  for (unsigned k = 0; k < o.step_cycles; ++k) out.push_back(h.step());
  h.stop();
  return out;
}

// A value outside a parameter's range or of the wrong type, and what the refusal must say.
struct BadValue {
  std::string param;
  std::string text;
  std::string must_mention;  // besides the parameter's name
};

std::vector<BadValue> bad_values(const ParamSpec& spec) {
  std::vector<BadValue> out;
  const bool numeric =
      spec.type == ParamType::integer || spec.type == ParamType::real || spec.type == ParamType::real_list;
  const std::string range = spec.constraint_text();
  // int64 holds integers up to 2^63; a bound beyond that has no integer just outside it.
  constexpr double int_limit = 9.2e18;
  if (numeric && spec.min) {
    if (spec.type == ParamType::integer) {
      const double v = std::ceil(*spec.min) - 1;
      if (v > -int_limit) out.push_back({spec.name, std::to_string(static_cast<std::int64_t>(v)), range});
    } else {
      out.push_back({spec.name, format_real(*spec.min - std::max(std::abs(*spec.min) * 1e-6, 1e-6)), range});
    }
  }
  if (numeric && spec.max) {
    if (spec.type == ParamType::integer) {
      const double v = std::floor(*spec.max) + 1;
      if (v < int_limit) out.push_back({spec.name, std::to_string(static_cast<std::int64_t>(v)), range});
    } else {
      out.push_back({spec.name, format_real(*spec.max + std::max(std::abs(*spec.max) * 1e-6, 1e-6)), range});
    }
  }
  if (numeric || spec.type == ParamType::boolean) out.push_back({spec.name, "not-a-number", "'not-a-number'"});
  if (spec.type == ParamType::text && !spec.choices.empty())
    out.push_back({spec.name, "not-one-of-the-choices", range});
  return out;
}

}  // namespace

std::size_t count_bad_values(const InterfaceInfo& manifest) {
  std::size_t n = 0;
  for (const auto& spec : manifest.parameters) n += bad_values(spec).size();
  return n;
}

void check_library_loads(const Options& o) {
  PluginHost host;
  const auto why = host.load_library(o.library, true);
  CONTRACT_CHECK(!why, "the host did not load it completely: " + why.value_or(""));
  REQUIRE(host.libraries().size() == 1);
  const LibraryRecord& lib = host.libraries().front();
  if (!lib.loaded) return;
  CONTRACT_CHECK(!lib.types.empty(), "it loads but exports no component type (add AGARRE_COMPONENT(...) lines)");
  for (const auto& t : lib.types)
    CONTRACT_CHECK(t.rfind(lib.package + ".", 0) == 0 && t.size() > lib.package.size() + 1,
                   "component type '" + t + "' is not named '" + lib.package + ".<component>' after its package '" +
                       lib.package + "'");
}

void check_load_unload_loop(const Options& o) {
  const std::size_t before = count_mappings(o.library);
  CONTRACT_CHECK(before == 0, std::to_string(before) +
                                  " regions of it are mapped before the loop: an earlier load was never unmapped");
  PluginHost host;
  std::vector<std::size_t> loaded, after;
  for (unsigned i = 0; i < o.load_cycles; ++i) {
    const auto why = host.load_library(o.library, true);
    if (why && why->rfind("partly loaded: ", 0) != 0) FAIL("load " + std::to_string(i + 1) + " was refused: " + *why);
    loaded.push_back(count_mappings(o.library));
    for (const ComponentType* t : host.types()) {
      std::string error;
      ComponentHandle c = host.create(t->type_name, error);  // made and destroyed while loaded
    }
    REQUIRE(host.unload_library(o.library));
    after.push_back(count_mappings(o.library));
  }
  INFO("regions mapped while loaded, per load: " << Catch::Detail::stringify(loaded));
  INFO("regions mapped after each unload: " << Catch::Detail::stringify(after));
  CONTRACT_REQUIRE(loaded.front() > 0,
                   "the library never appears in /proc/self/maps, so its mappings cannot be counted");
  for (std::size_t i = 1; i < after.size(); ++i)
    CONTRACT_CHECK(after[i] <= after[0] && loaded[i] <= loaded[0],
                   "mapped regions grew from load 1 to load " + std::to_string(i + 1));
  CONTRACT_CHECK(
      after.back() == 0,
      "it stays mapped after unload: dlclose() did not unmap it, so a rebuilt library would not load (build it "
      "with agarre_add_plugin, which passes -fno-gnu-unique; `readelf -Ws` lists UNIQUE symbols)");
}

void check_manifest(const Options& o, const std::string& type) {
  PluginUnderTest p(o.library);
  const InterfaceInfo& manifest = p.type(type).manifest;
  for (const auto& port : manifest.inputs)
    CONTRACT_CHECK(!port.doc.empty(), "input '" + port.name + "' has no documentation");
  for (const auto& port : manifest.outputs)
    CONTRACT_CHECK(!port.doc.empty(), "output '" + port.name + "' has no documentation");
  for (const auto& spec : manifest.parameters)
    CONTRACT_CHECK(!spec.doc.empty(), "parameter '" + spec.name + "' has no documentation");

  const auto compare = [&](const Component& c, const std::string& when) {
    const auto diffs = interface_differences(manifest, c.interface_info(), true);
    CONTRACT_CHECK(diffs.empty(), "the manifest (read from the prototype) differs from an instance " + when + ": " +
                                      join(diffs, "; "));
  };
  for (int k = 1; k <= 2; ++k) {  // a second instance catches constructors that depend on earlier ones
    ComponentHandle c = p.create(type);
    compare(*c, "when constructed (instance " + std::to_string(k) + ")");
    try {
      (void)c->configure();
    } catch (const std::exception& e) {
      FAIL_CHECK(std::string("configure() with defaults threw: ") + e.what());
    }
    compare(*c, "after configure() with defaults (instance " + std::to_string(k) + ")");
  }
  const auto settings = settings_for(o, type);
  if (settings.empty()) return;
  ComponentHandle c = p.create(type);
  for (const auto& s : settings)
    if (auto e = c->set_parameter_text(s.param, s.value)) FAIL("--set " + s.str() + ": " + e->message);
  try {
    (void)c->configure();
  } catch (const std::exception& e) {
    FAIL_CHECK(std::string("configure() with the --set values threw: ") + e.what());
  }
  compare(*c, "after configure() with the --set values");
}

void check_defaults(const Options& o, const std::string& type) {
  PluginUnderTest p(o.library);
  const InterfaceInfo& manifest = p.type(type).manifest;
  ComponentHandle c = p.create(type);
  std::vector<std::pair<std::string, std::string>> as_text;
  for (const auto& spec : manifest.parameters) {
    const std::string shown = format_value(spec.default_value);
    const auto invalid = check_param(spec, spec.default_value);
    CONTRACT_CHECK(!invalid, "the default of parameter '" + spec.name + "' (" + shown +
                                 ") does not pass its own validation: " + (invalid ? invalid->message : ""));
    CONTRACT_CHECK(c->parameter(spec.name) == spec.default_value, "a fresh instance's parameter '" + spec.name +
                                                                      "' is " + format_value(c->parameter(spec.name)) +
                                                                      ", not its default " + shown);
    const auto parsed = parse_param(spec, shown);
    const auto* refused = std::get_if<ParamError>(&parsed);
    CONTRACT_CHECK(!refused, "the default of parameter '" + spec.name + "' as `agarre describe` shows it ('" + shown +
                                 "') is refused when written in a task: " + (refused ? refused->message : ""));
    as_text.emplace_back(spec.name, shown);
  }
  // The same through the task loader: no error on any <param> line.
  const ParamTask t = param_task(type, as_text);
  for (std::size_t i = 0; i < as_text.size(); ++i) {
    std::string all;
    const int line = t.first_param_line + static_cast<int>(i);
    const auto errors = errors_at_line(p.host, t, line, all);
    CONTRACT_CHECK(errors.empty(),
                   "the task loader refused the default of parameter '" + as_text[i].first + "': " + all);
  }
}

void check_bad_values_refused(const Options& o, const std::string& type) {
  PluginUnderTest p(o.library);
  for (const auto& spec : p.type(type).manifest.parameters) {
    for (const auto& bad : bad_values(spec)) {
      const ParamTask t = param_task(type, {{bad.param, bad.text}});
      std::string all;
      const auto errors = errors_at_line(p.host, t, t.first_param_line, all);
      const std::string what = "<param name=\"" + bad.param + "\" value=\"" + bad.text + "\"/> (" +
                               std::string(to_string(spec.type)) + " " + spec.constraint_text() + ")";
      CONTRACT_CHECK(errors.size() == 1, what + " gave " + std::to_string(errors.size()) +
                                             " errors on its line, expected 1; the loader reported:\n" + all);
      if (errors.empty()) continue;
      const std::string message = errors.front().message + " " + errors.front().hint;
      CONTRACT_CHECK(message.find("parameter '" + bad.param + "'") != std::string::npos,
                     what + " was refused without naming the parameter: " + errors.front().str());
      CONTRACT_CHECK(message.find(bad.must_mention) != std::string::npos,
                     what + " was refused without saying '" + bad.must_mention + "': " + errors.front().str());
    }
  }
}

void check_configure(const Options& o, const std::string& type) {
  PluginUnderTest p(o.library);
  {
    ComponentHandle c = p.create(type);
    Status st;
    try {
      st = c->configure();
    } catch (const std::exception& e) {
      FAIL(std::string("configure() with defaults threw instead of refusing: ") + e.what());
    }
    CONTRACT_CHECK(st || !st.message.empty(), "configure() with defaults refused without a message");
    if (st) check_dynamic_outputs_typed(*c);
  }
  const auto settings = settings_for(o, type);
  if (settings.empty()) return;
  ComponentHandle c = p.create(type);
  for (const auto& s : settings)
    if (auto e = c->set_parameter_text(s.param, s.value)) FAIL("--set " + s.str() + ": " + e->message);
  Status st;
  try {
    st = c->configure();
  } catch (const std::exception& e) {
    FAIL(std::string("configure() with the --set values threw: ") + e.what());
  }
  CONTRACT_REQUIRE(st, "configure() with the --set values refused: " + st.message);
  check_dynamic_outputs_typed(*c);
}

void check_absent_inputs(const Options& o, const std::string& type) {
  PluginUnderTest p(o.library);
  const InterfaceInfo& manifest = p.type(type).manifest;
  std::vector<InputFeed> feeds{InputFeed::all_silent};
  for (const auto& in : manifest.inputs)
    if (!in.required) {
      feeds.push_back(InputFeed::optional_unconnected);
      break;
    }
  for (const InputFeed feed : feeds) {
    const std::string how = feed == InputFeed::all_silent ? "every input bound to an absent value"
                                                          : "optional inputs unconnected, required ones absent";
    Harness h(p.host, type, settings_for(o, type), feed);
    h.start();
    for (unsigned k = 0; k < o.step_cycles; ++k) {
      const CycleSample s = h.step();
      CONTRACT_CHECK(s.failures.empty(), "with " + how + ", step() threw in cycle " + std::to_string(s.cycle) + ": " +
                                             join(s.failures, "; "));
      CONTRACT_CHECK(s.problems.empty(),
                     "with " + how + ", in cycle " + std::to_string(s.cycle) + ": " + join(s.problems, "; "));
    }
    h.stop();
  }
}

void check_determinism(const Options& o, const std::string& type) {
  PluginUnderTest p(o.library);
  const std::vector<CycleSample> alone = run_alone(p.host, type, o, false);
  std::vector<CycleSample> first, second;
  {
    Harness a(p.host, type, settings_for(o, type), InputFeed::all_silent);
    Harness b(p.host, type, settings_for(o, type), InputFeed::all_silent);
    a.start();
    b.start();
    for (unsigned k = 0; k < o.step_cycles; ++k) {
      first.push_back(a.step());
      second.push_back(b.step());
    }
    a.stop();
    b.stop();
  }
  const auto between = first_difference(first, second);
  CONTRACT_CHECK(between.empty(), "two instances stepped in turn with the same inputs differ: " + between);
  const auto shared = first_difference(alone, first);
  CONTRACT_CHECK(shared.empty(),
                 "an instance stepped alone differs from one stepped in turn with another (shared state?): " + shared);
}

void check_throwing_neighbour(const Options& o, const std::string& type) {
  PluginUnderTest p(o.library);
  const std::vector<CycleSample> plain = run_alone(p.host, type, o, false);
  Harness h(p.host, type, settings_for(o, type), InputFeed::all_silent, true);
  h.start();
  std::vector<CycleSample> beside;
  for (unsigned k = 0; k < o.step_cycles; ++k) {
    beside.push_back(h.step());
    std::size_t failed_signals = 0;
    for (const auto& sig : h.executor().last_cycle_signals())
      if (sig.component == Harness::kThrowerPath && sig.name == signal::failed &&
          sig.detail == Harness::kThrowerMessage)
        ++failed_signals;
    CONTRACT_CHECK(failed_signals == 1, "cycle " + std::to_string(k) + ": the executor raised " +
                                            std::to_string(failed_signals) +
                                            " 'failed' signals for the throwing neighbour, expected 1");
  }
  h.stop();
  std::size_t thrower_failures = 0;
  for (const auto& f : h.executor().failures())
    if (f.component == Harness::kThrowerPath && f.what == Harness::kThrowerMessage) ++thrower_failures;
  CONTRACT_CHECK(thrower_failures == o.step_cycles, "the executor reported " + std::to_string(thrower_failures) +
                                                        " step failures of the throwing neighbour in " +
                                                        std::to_string(o.step_cycles) + " cycles");
  const auto d = first_difference(plain, beside);
  CONTRACT_CHECK(d.empty(), "a neighbour's failing step changed what the component does: " + d);
}

}  // namespace agarre::contract

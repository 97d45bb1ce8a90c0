#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <memory>

#include "checks.hpp"

namespace agarre::contract {
namespace {

// A test case whose body is a closure (Catch2's macros only register plain functions).
class ContractCase final : public Catch::ITestInvoker {
 public:
  explicit ContractCase(std::function<void()> body) : body_(std::move(body)) {}
  void invoke() const override { body_(); }

 private:
  std::function<void()> body_;
};

void add_case(const std::string& name, const std::string& tags, std::function<void()> body) {
  // Catch2 copies the name and tags; the invoker is owned by its registry from here on.
  [[maybe_unused]] const Catch::AutoReg registration(new ContractCase(std::move(body)), CATCH_INTERNAL_LINEINFO,
                                                     Catch::StringRef(), Catch::NameAndTags{name, tags});
}

std::optional<std::string> check_settings(const std::vector<Setting>& settings, const PluginHost& host) {
  for (const auto& s : settings) {
    const ComponentType* t = host.find(s.type);
    if (!t) {
      auto hint = did_you_mean(s.type, host.type_names());
      if (hint.empty()) hint = "its types: " + join(host.type_names());
      return "--set " + s.str() + ": the library has no component type '" + s.type + "' (" + hint + ")";
    }
    if (!t->manifest.find_parameter(s.param)) {
      std::vector<std::string> names;
      for (const auto& p : t->manifest.parameters) names.push_back(p.name);
      auto hint = did_you_mean(s.param, names);
      if (hint.empty()) hint = names.empty() ? "it has no parameters" : "its parameters: " + join(names);
      return "--set " + s.str() + ": component type '" + s.type + "' has no parameter '" + s.param + "' (" + hint + ")";
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> register_contract_tests(const Options& options) {
  const auto o = std::make_shared<const Options>(options);
  const std::string lib = std::filesystem::path(options.library).filename().string();
  std::vector<std::pair<std::string, InterfaceInfo>> types;
  {
    // Only to list the types: this host is gone before the first test case runs, so the
    // load/unload check starts with the library unmapped.
    PluginHost host;
    (void)host.load_library(options.library, true);
    for (const ComponentType* t : host.types()) types.emplace_back(t->type_name, t->manifest);
    if (!types.empty())
      if (auto e = check_settings(options.settings, host)) return e;
  }

  add_case(lib + ": loads as an agarre plugin", "[contract][library]", [o] { check_library_loads(*o); });
  if (types.empty()) return std::nullopt;
  add_case(lib + ": loads and unloads " + std::to_string(options.load_cycles) + " times and is unmapped each time",
           "[contract][library]", [o] { check_load_unload_loop(*o); });
  for (const auto& [type, manifest] : types) {
    const std::string t = type;
    add_case(t + ": manifest equals fresh instances before and after configure", "[contract][manifest]",
             [o, t] { check_manifest(*o, t); });
    if (!manifest.parameters.empty())
      add_case(t + ": parameter defaults pass validation", "[contract][parameters]", [o, t] { check_defaults(*o, t); });
    if (count_bad_values(manifest) > 0)
      add_case(t + ": out-of-range and wrong-typed parameters are refused naming the parameter",
               "[contract][parameters]", [o, t] { check_bad_values_refused(*o, t); });
    add_case(t + ": configure with defaults succeeds or refuses with a message", "[contract][lifecycle]",
             [o, t] { check_configure(*o, t); });
    add_case(t + ": step with every input absent does not throw and outputs are absent or as declared",
             "[contract][step]", [o, t] { check_absent_inputs(*o, t); });
    add_case(t + ": same inputs give the same outputs and instances share no state", "[contract][determinism]",
             [o, t] { check_determinism(*o, t); });
    add_case(t + ": a throwing neighbour is reported and the task goes on", "[contract][failure]",
             [o, t] { check_throwing_neighbour(*o, t); });
  }
  return std::nullopt;
}

}  // namespace agarre::contract

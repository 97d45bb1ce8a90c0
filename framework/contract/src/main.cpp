// agarre-contract: runs the plugin contract checks on one plugin library.
//   agarre-contract --library path/to/plugin.so [--set type.param=value ...] [Catch2 options]
// Exit code: the number of failed test cases (Catch2's), 2 for a usage error.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <iostream>

#include "agarre/contract/kit.hpp"

int main(int argc, char** argv) {
  Catch::Session session;
  agarre::contract::Options options;
  std::vector<std::string> sets;
  using namespace Catch::clara;
  session.cli(session.cli() |
              Opt(options.library, "plugin.so")["--library"]("the plugin library to check (loaded from anywhere)") |
              Opt(sets, "type.param=value")["--set"](
                  "a parameter value for every instance of a component type, e.g. core.replay.file=run.agrec "
                  "(repeatable)"));
  if (const int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  if (session.configData().showHelp) return 0;
  if (options.library.empty()) {
    std::cerr << "agarre-contract: --library <plugin.so> is required\n";
    return 2;
  }
  for (const auto& s : sets) {
    auto parsed = agarre::contract::parse_setting(s);
    if (const auto* error = std::get_if<std::string>(&parsed)) {
      std::cerr << "agarre-contract: --set " << *error << "\n";
      return 2;
    }
    options.settings.push_back(std::get<agarre::contract::Setting>(std::move(parsed)));
  }
  if (const auto error = agarre::contract::register_contract_tests(options)) {
    std::cerr << "agarre-contract: " << *error << "\n";
    return 2;
  }
  return session.run();
}

// Errors that cannot live in a case file: a task file that is missing or unreadable, and
// --set overrides whose syntax is wrong (refused before any file is read).
#include <catch2/catch.hpp>

#include "test_support.hpp"

namespace agarre::test {

TEST_CASE("a missing task file is one error naming the file", "[xml]") {
  const std::string dir = scratch_dir("xml_missing_task");
  const Loaded l = load_file(dir + "/no_such_task.xml");
  CHECK(l.task == nullptr);
  CHECK(l.errors() == dir + "/no_such_task.xml: error: cannot read task file: no such file\n");
}

TEST_CASE("a task file that is a folder or a device is refused without reading it", "[xml]") {
  const std::string dir = scratch_dir("xml_task_folder");
  CHECK(load_file(dir).errors() == dir + ": error: cannot read task file: it is a directory\n");
  // /dev/zero never ends: reading it would not return.
  CHECK(load_file("/dev/zero").errors() == "/dev/zero: error: cannot read task file: it is not a regular file\n");
}

TEST_CASE("an empty task file is reported as empty", "[xml]") {
  const std::string dir = scratch_dir("xml_empty_task");
  const Loaded l = load_file(write_file(dir + "/empty.xml", ""));
  CHECK(l.task == nullptr);
  CHECK(l.errors() == dir + "/empty.xml: error: the file is empty\n");
}

// (A test name starting with "--" would be read as an option by the test runner.)
TEST_CASE("override text without '=' or without 'component.parameter' is refused", "[xml][override]") {
  const auto error_of = [](std::string_view text) {
    auto r = parse_override(text);
    return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : std::string("(accepted)");
  };
  CHECK(error_of("g.gain") == "expected 'component.parameter=value', got 'g.gain'");
  CHECK(error_of("gain=2") == "expected 'component.parameter=value', got 'gain=2'");
  CHECK(error_of(".gain=2") == "expected 'component.parameter=value', got '.gain=2'");
  CHECK(error_of("g.=2") == "expected 'component.parameter=value', got 'g.=2'");
  CHECK(error_of("=2") == "expected 'component.parameter=value', got '=2'");
  CHECK(error_of("") == "expected 'component.parameter=value', got ''");

  auto ok = parse_override("filter/smooth.alpha=0.25");
  REQUIRE(std::holds_alternative<ParamOverride>(ok));
  CHECK(std::get<ParamOverride>(ok).target == "filter/smooth.alpha");
  CHECK(std::get<ParamOverride>(ok).value == "0.25");
  // The value may hold '=' and '.'; only the first '=' separates it.
  auto eq = parse_override("c.label=a=b.c");
  REQUIRE(std::holds_alternative<ParamOverride>(eq));
  CHECK(std::get<ParamOverride>(eq).target == "c.label");
  CHECK(std::get<ParamOverride>(eq).value == "a=b.c");
}

}  // namespace agarre::test

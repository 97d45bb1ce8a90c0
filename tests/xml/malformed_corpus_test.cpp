// The malformed-XML corpus: every file in cases/ is loaded with the in-tree plugins, and the
// errors it gives must be exactly those its leading comment declares: a missing error, an
// extra one, a wrong line, message or hint each fail the case. One Catch2 test per file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <iterator>

#include "case_file.hpp"
#include "test_support.hpp"

namespace agarre::test {
namespace fs = std::filesystem;

namespace {

const std::string kCasesDir = AGARRE_XML_CASES_DIR;

std::vector<std::string> case_names() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kCasesDir))
    if (e.is_regular_file() && e.path().extension() == ".xml") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string listing(const std::vector<ExpectedError>& errors) {
  std::string out;
  for (const auto& e : errors) out += "  " + e.str() + "\n";
  return out.empty() ? "  (none)\n" : out;
}

void check_case(const std::string& name) {
  const CaseFile c = read_case_file(kCasesDir, name);
  INFO("case file " << kCasesDir << "/" << name);
  for (const auto& p : c.problems) FAIL_CHECK(p);
  REQUIRE(c.problems.empty());
  REQUIRE_FALSE(c.errors.empty());  // a case that expects nothing tests nothing

  std::vector<ParamOverride> overrides;
  for (const auto& text : c.overrides) {
    auto parsed = parse_override(text);
    INFO("set: " << text);
    REQUIRE(std::holds_alternative<ParamOverride>(parsed));
    overrides.push_back(std::get<ParamOverride>(parsed));
  }
  // Loaded by a relative name from the cases folder, so that messages name files exactly as
  // `agarre validate` run in that folder does.
  struct InCasesDir {
    fs::path previous = fs::current_path();
    InCasesDir() { fs::current_path(kCasesDir); }
    ~InCasesDir() { fs::current_path(previous); }
  };
  const Loaded l = [&] {
    const InCasesDir here;
    return load_file(name, overrides);
  }();

  auto expected = c.errors;
  auto actual = errors_of(l.diags);
  std::sort(expected.begin(), expected.end());
  std::sort(actual.begin(), actual.end());
  std::vector<ExpectedError> missing, extra;
  std::set_difference(expected.begin(), expected.end(), actual.begin(), actual.end(), std::back_inserter(missing));
  std::set_difference(actual.begin(), actual.end(), expected.begin(), expected.end(), std::back_inserter(extra));
  INFO("all diagnostics:\n" << l.errors());
  INFO("expected but not reported:\n" << listing(missing) << "reported but not expected:\n" << listing(extra));
  CHECK(missing.empty());
  CHECK(extra.empty());
  CHECK(l.task == nullptr);
}

// Registers one test per case file when the program starts, so that CTest lists each case.
class CaseInvoker final : public Catch::ITestInvoker {
 public:
  explicit CaseInvoker(std::string name) : name_(std::move(name)) {}
  void invoke() const override { check_case(name_); }

 private:
  std::string name_;
};

struct CaseRegistry {
  CaseRegistry() {
    for (const auto& name : case_names()) {
      const std::string& test_name = names.emplace_back("case " + name);
      const std::string& file = files.emplace_back(kCasesDir + "/" + name);
      regs.emplace_back(new CaseInvoker(name), Catch::SourceLineInfo(file.c_str(), 1), Catch::StringRef(),
                        Catch::NameAndTags(test_name, "[xml][corpus]"));
    }
  }
  std::deque<std::string> names, files;  // Catch keeps pointers into these
  std::deque<Catch::AutoReg> regs;
};
const CaseRegistry registry;

}  // namespace

TEST_CASE("the corpus covers at least 35 malformed files, each declaring its errors", "[xml][corpus]") {
  const auto names = case_names();
  CHECK(names.size() >= 35);
  std::size_t errors = 0;
  for (const auto& n : names) errors += read_case_file(kCasesDir, n).errors.size();
  CHECK(errors >= names.size());
}

TEST_CASE("a case file's leading comment gives its expected errors and overrides", "[xml][corpus]") {
  const std::string dir = scratch_dir("xml_case_format");
  write_file(dir + "/t.xml",
             "<?xml version=\"1.0\"?>\n"
             "<!-- Prose is ignored.\n"
             "     expect: 3: unknown element <x> in a task (did you mean 'run'?)\n"
             "     expect: behaviors/../b.xml:12: cycle without delay: a.out -> b.out -> a\n"
             "     expect: set g.gain=2: no component or composite named 'g'\n"
             "     expect: 0: cannot read task file: no such file\n"
             "     expect: nowhere: text\n"
             "     set: g.gain=2\n"
             "-->\n<task/>\n");
  const CaseFile c = read_case_file(dir, "t.xml");
  REQUIRE(c.errors.size() == 4);
  CHECK(c.errors[0] == ExpectedError{"t.xml", 3, "unknown element <x> in a task (did you mean 'run'?)"});
  CHECK(c.errors[1] == ExpectedError{"b.xml", 12, "cycle without delay: a.out -> b.out -> a"});
  CHECK(c.errors[2] == ExpectedError{"--set g.gain=2", 0, "no component or composite named 'g'"});
  CHECK(c.errors[3].str() == "t.xml: cannot read task file: no such file");
  CHECK(c.overrides == std::vector<std::string>{"g.gain=2"});
  CHECK(c.problems == std::vector<std::string>{"bad expect line: expect: nowhere: text"});

  write_file(dir + "/u.xml", "<task/>\n<!-- expect: 1: too late -->\n");
  CHECK(read_case_file(dir, "u.xml").problems ==
        std::vector<std::string>{"the file does not start with a comment declaring the expected errors"});
}

}  // namespace agarre::test

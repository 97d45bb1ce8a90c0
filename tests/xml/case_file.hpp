// A case of the malformed-XML corpus: a task file whose leading comment declares the
// errors loading it must give (format in tests/xml/README.md).
#pragma once

#include <string>
#include <vector>

#include "agarre/host/diagnostics.hpp"

namespace agarre::test {

// One error as the loader reports it: where (file as named from the cases folder, or
// "--set target=value"), line (0: none) and the text after "error: " (message, then hint).
struct ExpectedError {
  std::string file;
  int line = 0;
  std::string text;
  std::string str() const;  // "file:line: text", as `agarre validate` prints it
  friend bool operator<(const ExpectedError& a, const ExpectedError& b);
  friend bool operator==(const ExpectedError& a, const ExpectedError& b);
};

struct CaseFile {
  std::string name;                    // file name, relative to the cases folder
  std::vector<ExpectedError> errors;   // from "expect:" lines
  std::vector<std::string> overrides;  // from "set:" lines, as given to --set
  std::vector<std::string> problems;   // lines of the comment that do not follow the format
};

// Reads the leading comment of `dir/name`.
CaseFile read_case_file(const std::string& dir, const std::string& name);

// The errors of `diags` in the same form (warnings are left out).
std::vector<ExpectedError> errors_of(const Diagnostics& diags);

}  // namespace agarre::test

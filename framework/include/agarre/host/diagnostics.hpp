// Errors and warnings found while loading plugins and tasks, each tied to a place in a
// file, so that every problem is reported at once as `file:line: error: what is wrong`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace agarre {

struct SourceLocation {
  std::string file;  // as the user named it (relative paths stay relative)
  int line = 0;      // 1-based; 0 when the problem is not tied to a line
  std::string str() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
};

enum class Severity { warning, error };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLocation where;
  std::string message;
  std::string hint;  // "did you mean 'x'?", or what would be valid
  std::string str() const;
};

class Diagnostics {
 public:
  void error(SourceLocation where, std::string message, std::string hint = {});
  void warning(SourceLocation where, std::string message, std::string hint = {});
  bool has_errors() const { return errors_ > 0; }
  std::size_t error_count() const { return errors_; }
  const std::vector<Diagnostic>& all() const { return items_; }
  std::string str() const;  // one line per diagnostic
  void append(const Diagnostics& other);

 private:
  std::vector<Diagnostic> items_;
  std::size_t errors_ = 0;
};

// "did you mean 'gain'?" for the closest candidate within a small edit distance, else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);
std::size_t edit_distance(std::string_view a, std::string_view b);
// "a, b, c" for messages listing what would be valid.
std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");

}  // namespace agarre

// Reading attributes of one XML element against what the element accepts, with every problem
// reported as "file:line: error: ..." (the same form as task files): unknown attributes (with a
// "did you mean"), missing required ones, numbers that do not parse or lie out of range.
// Used by the scene file; small enough that tinyxml2 plus this is simpler than a schema tool.
#pragma once

#include <tinyxml2.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace agarre::sim {

// The problems of one file, in file order.
class XmlProblems {
 public:
  explicit XmlProblems(std::string file) : file_(std::move(file)) {}
  void error(int line, const std::string& message);
  const std::vector<std::string>& errors() const { return errors_; }
  bool empty() const { return errors_.empty(); }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> errors_;
};

struct NumberRange {
  double min = -1e300;
  double max = 1e300;
};

// Reads the attributes of `element`; finish() reports every attribute that no read asked for.
class XmlElementReader {
 public:
  XmlElementReader(const tinyxml2::XMLElement& element, XmlProblems& problems);
  ~XmlElementReader() { finish(); }
  XmlElementReader(const XmlElementReader&) = delete;
  XmlElementReader& operator=(const XmlElementReader&) = delete;

  // The value, or `fallback` when absent; an unparsable or out-of-range value is reported and
  // gives `fallback`.
  double number(const char* name, double fallback, NumberRange range, const char* meaning);
  std::optional<double> optional_number(const char* name, NumberRange range, const char* meaning);
  double required_number(const char* name, NumberRange range, const char* meaning);
  int whole(const char* name, int fallback, int min, int max, const char* meaning);
  bool flag(const char* name, bool fallback);
  std::string text(const char* name, std::string fallback);
  std::optional<std::string> required_text(const char* name, const char* meaning);
  // One of `choices`; reported otherwise.
  std::string choice(const char* name, const std::string& fallback, const std::vector<std::string>& choices);
  // Three numbers "x y z".
  Eigen::Vector3d vector3(const char* name, const Eigen::Vector3d& fallback, const char* meaning);
  // Two numbers "low high" (or one, meaning low = high), low <= high, inside `range`.
  Eigen::Vector2d interval(const char* name, const Eigen::Vector2d& fallback, NumberRange range, const char* meaning);
  bool has(const char* name) const { return element_.Attribute(name) != nullptr; }
  int line() const { return element_.GetLineNum(); }
  // "<table>" for messages.
  std::string tag() const;
  void finish();

 private:
  const char* raw(const char* name);
  std::optional<std::vector<double>> numbers(const char* name, const char* raw_text, const char* meaning);

  const tinyxml2::XMLElement& element_;
  XmlProblems& problems_;
  std::vector<std::string> asked_;
  bool finished_ = false;
};

// Reports children of `parent` whose names are not in `allowed`.
void check_children(const tinyxml2::XMLElement& parent, const std::vector<std::string>& allowed, XmlProblems& problems);

}  // namespace agarre::sim

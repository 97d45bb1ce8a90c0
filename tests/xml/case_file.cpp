#include "case_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

namespace agarre::test {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kOverridePrefix = "--set ";

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// Files are compared as the loader names them from the cases folder ("behaviors/x.xml").
std::string normal_file(const std::string& file) {
  if (file.rfind(kOverridePrefix, 0) == 0) return file;
  return fs::path(file).lexically_normal().string();
}

// "7: text", "behaviors/x.xml:7: text" or "set g.gain=2: text".
bool parse_expect(const std::string& body, const std::string& case_name, ExpectedError& out) {
  const auto sep = body.find(": ");
  if (sep == std::string::npos) return false;
  const std::string where = body.substr(0, sep);
  out.text = trim(body.substr(sep + 2));
  if (out.text.empty()) return false;
  if (all_digits(where)) {
    out.file = case_name;
    out.line = std::stoi(where);
    return true;
  }
  if (where.rfind("set ", 0) == 0) {
    out.file = std::string(kOverridePrefix) + trim(where.substr(4));
    out.line = 0;
    return true;
  }
  const auto colon = where.rfind(':');
  if (colon == std::string::npos || !all_digits(where.substr(colon + 1))) return false;
  out.file = normal_file(where.substr(0, colon));
  out.line = std::stoi(where.substr(colon + 1));
  return true;
}

}  // namespace

std::string ExpectedError::str() const {
  return (line > 0 ? file + ":" + std::to_string(line) : file) + ": " + text;
}

bool operator<(const ExpectedError& a, const ExpectedError& b) {
  return std::tie(a.file, a.line, a.text) < std::tie(b.file, b.line, b.text);
}

bool operator==(const ExpectedError& a, const ExpectedError& b) {
  return std::tie(a.file, a.line, a.text) == std::tie(b.file, b.line, b.text);
}

CaseFile read_case_file(const std::string& dir, const std::string& name) {
  CaseFile c;
  c.name = name;
  std::ifstream in(fs::path(dir) / name, std::ios::binary);
  if (!in) {
    c.problems.push_back("cannot read the file");
    return c;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // Only an XML declaration and blanks may come before the comment.
  std::size_t pos = text.find_first_not_of(" \t\r\n");
  if (pos != std::string::npos && text.compare(pos, 5, "<?xml") == 0) {
    const auto end = text.find("?>", pos);
    pos = end == std::string::npos ? end : text.find_first_not_of(" \t\r\n", end + 2);
  }
  if (pos == std::string::npos || text.compare(pos, 4, "<!--") != 0) {
    c.problems.push_back("the file does not start with a comment declaring the expected errors");
    return c;
  }
  const auto end = text.find("-->", pos + 4);
  if (end == std::string::npos) {
    c.problems.push_back("the leading comment is not closed");
    return c;
  }
  std::istringstream lines(text.substr(pos + 4, end - pos - 4));
  std::string line;
  while (std::getline(lines, line)) {
    const std::string t = trim(line);
    if (t.rfind("expect:", 0) == 0) {
      ExpectedError e;
      if (parse_expect(trim(t.substr(7)), name, e)) c.errors.push_back(std::move(e));
      else c.problems.push_back("bad expect line: " + t);
    } else if (t.rfind("set:", 0) == 0) {
      c.overrides.push_back(trim(t.substr(4)));
    }
  }
  return c;
}

std::vector<ExpectedError> errors_of(const Diagnostics& diags) {
  std::vector<ExpectedError> out;
  for (const auto& d : diags.all()) {
    if (d.severity != Severity::error) continue;
    out.push_back({normal_file(d.where.file), d.where.line, d.hint.empty() ? d.message : d.message + " (" + d.hint + ")"});
  }
  return out;
}

}  // namespace agarre::test

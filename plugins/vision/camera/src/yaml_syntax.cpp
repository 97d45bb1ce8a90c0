#include "yaml_syntax.hpp"

#include <yaml.h>

#include <algorithm>

namespace agarre::vision {

namespace {

// libyaml reads "----/" as the start of a plain text, which OpenCV's parser loops on: a line of
// three dashes and more is refused (no calibration file has one).
std::optional<YamlProblem> bad_document_marker(const std::string& text) {
  std::size_t line_start = 0;
  for (int line = 1; line_start < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', line_start), text.size());
    if (text.compare(line_start, 3, "---") == 0 && line_start + 3 < end && text[line_start + 3] != ' ' && text[line_start + 3] != '\r')
      return YamlProblem{line, "'" + text.substr(line_start, std::min<std::size_t>(end - line_start, 20)) +
                                   "' is not a YAML document marker ('---' alone or followed by a space)"};
    line_start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

std::optional<YamlProblem> yaml_syntax_problem(const std::string& text) {
  if (auto marker = bad_document_marker(text)) return marker;
  // OpenCV writes "%YAML:1.0", which is not a YAML directive; the rest of its files is YAML.
  // The line is blanked (not removed: line numbers stay), since a real directive would need
  // the "---" that OpenCV's files may leave out.
  std::string doc = text;
  if (doc.rfind("%YAML:", 0) == 0) doc.replace(0, doc.find('\n') == std::string::npos ? doc.size() : doc.find('\n'), "");
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) return YamlProblem{0, "cannot start the YAML parser"};
  yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(doc.data()), doc.size());
  std::optional<YamlProblem> problem;
  for (bool done = false; !done;) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      // The line where the construct that failed begins (a flow list left open is told where
      // it opens, not at the end of the file), and what was expected.
      const yaml_mark_t& at = parser.context ? parser.context_mark : parser.problem_mark;
      std::string what = parser.problem ? parser.problem : "malformed YAML";
      if (parser.context) what += std::string(" (") + parser.context + ")";
      problem = YamlProblem{static_cast<int>(at.line) + 1, what};
      break;
    }
    done = event.type == YAML_STREAM_END_EVENT;
    yaml_event_delete(&event);
  }
  yaml_parser_delete(&parser);
  return problem;
}

}  // namespace agarre::vision

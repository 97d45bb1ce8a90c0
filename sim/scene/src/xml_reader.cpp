#include "agarre/sim/xml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "agarre/host/diagnostics.hpp"

namespace agarre::sim {

namespace {

std::string trimmed(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return std::string(text);
}

std::optional<double> parse_number(std::string_view text) {
  const std::string t = trimmed(text);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string range_text(NumberRange r) {
  if (r.min <= -1e299) return "at most " + shortest(r.max);
  if (r.max >= 1e299) return "at least " + shortest(r.min);
  return "between " + shortest(r.min) + " and " + shortest(r.max);
}

}  // namespace

void XmlProblems::error(int line, const std::string& message) {
  errors_.push_back(file_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": error: " + message);
}

XmlElementReader::XmlElementReader(const tinyxml2::XMLElement& element, XmlProblems& problems)
    : element_(element), problems_(problems) {}

std::string XmlElementReader::tag() const { return "<" + std::string(element_.Name()) + ">"; }

const char* XmlElementReader::raw(const char* name) {
  asked_.emplace_back(name);
  return element_.Attribute(name);
}

double XmlElementReader::number(const char* name, double fallback, NumberRange range, const char* meaning) {
  return optional_number(name, range, meaning).value_or(fallback);
}

std::optional<double> XmlElementReader::optional_number(const char* name, NumberRange range, const char* meaning) {
  const char* text = raw(name);
  if (!text) return std::nullopt;
  const auto value = parse_number(text);
  if (!value) {
    problems_.error(line(), tag() + " " + name + " is '" + text + "', expected a number (" + meaning + ")");
    return std::nullopt;
  }
  if (*value < range.min || *value > range.max) {
    problems_.error(line(), tag() + " " + name + " is " + trimmed(text) + ", expected a value " + range_text(range) +
                                " (" + meaning + ")");
    return std::nullopt;
  }
  return value;
}

double XmlElementReader::required_number(const char* name, NumberRange range, const char* meaning) {
  if (!element_.Attribute(name)) {
    asked_.emplace_back(name);
    problems_.error(line(), tag() + " is missing " + name + " (" + meaning + ")");
    return 0.0;
  }
  return number(name, 0.0, range, meaning);
}

int XmlElementReader::whole(const char* name, int fallback, int min, int max, const char* meaning) {
  const char* text = raw(name);
  if (!text) return fallback;
  const auto value = parse_number(text);
  if (!value || std::floor(*value) != *value || *value < min || *value > max) {
    problems_.error(line(), tag() + " " + name + " is '" + text + "', expected a whole number between " +
                                std::to_string(min) + " and " + std::to_string(max) + " (" + meaning + ")");
    return fallback;
  }
  return static_cast<int>(*value);
}

bool XmlElementReader::flag(const char* name, bool fallback) {
  const char* text = raw(name);
  if (!text) return fallback;
  const std::string t = trimmed(text);
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  problems_.error(line(), tag() + " " + name + " is '" + text + "', expected true or false");
  return fallback;
}

std::string XmlElementReader::text(const char* name, std::string fallback) {
  const char* t = raw(name);
  return t ? std::string(t) : std::move(fallback);
}

std::optional<std::string> XmlElementReader::required_text(const char* name, const char* meaning) {
  const char* t = raw(name);
  if (!t || trimmed(t).empty()) {
    problems_.error(line(), tag() + " is missing " + name + " (" + meaning + ")");
    return std::nullopt;
  }
  return std::string(t);
}

std::string XmlElementReader::choice(const char* name, const std::string& fallback,
                                     const std::vector<std::string>& choices) {
  const char* t = raw(name);
  if (!t) return fallback;
  const std::string value = trimmed(t);
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  const std::string hint = did_you_mean(value, choices);
  problems_.error(line(), tag() + " " + name + " is '" + value + "', expected one of " + join(choices) +
                              (hint.empty() ? "" : "; " + hint));
  return fallback;
}

std::optional<std::vector<double>> XmlElementReader::numbers(const char* name, const char* raw_text,
                                                             const char* meaning) {
  std::vector<double> out;
  std::istringstream words{std::string(raw_text)};
  std::string word;
  while (words >> word) {
    const auto v = parse_number(word);
    if (!v) {
      problems_.error(line(), tag() + " " + name + " has '" + word + "', not a number (" + meaning + ")");
      return std::nullopt;
    }
    out.push_back(*v);
  }
  return out;
}

Eigen::Vector3d XmlElementReader::vector3(const char* name, const Eigen::Vector3d& fallback, const char* meaning) {
  const char* t = raw(name);
  if (!t) return fallback;
  const auto values = numbers(name, t, meaning);
  if (!values) return fallback;
  if (values->size() != 3) {
    problems_.error(line(), tag() + " " + name + " has " + std::to_string(values->size()) +
                                " numbers, expected 3 (" + meaning + ")");
    return fallback;
  }
  return {(*values)[0], (*values)[1], (*values)[2]};
}

Eigen::Vector2d XmlElementReader::interval(const char* name, const Eigen::Vector2d& fallback, NumberRange range,
                                           const char* meaning) {
  const char* t = raw(name);
  if (!t) return fallback;
  const auto values = numbers(name, t, meaning);
  if (!values) return fallback;
  if (values->empty() || values->size() > 2) {
    problems_.error(line(), tag() + " " + name + " has " + std::to_string(values->size()) +
                                " numbers, expected 'low high' or one value (" + meaning + ")");
    return fallback;
  }
  const Eigen::Vector2d v(values->front(), values->back());
  if (v.x() > v.y()) {
    problems_.error(line(), tag() + " " + name + " is '" + t + "': the low end exceeds the high end (" + meaning + ")");
    return fallback;
  }
  if (v.x() < range.min || v.y() > range.max) {
    problems_.error(line(), tag() + " " + name + " is '" + t + "', expected values " + range_text(range) + " (" +
                                meaning + ")");
    return fallback;
  }
  return v;
}

void XmlElementReader::finish() {
  if (finished_) return;
  finished_ = true;
  for (const tinyxml2::XMLAttribute* a = element_.FirstAttribute(); a; a = a->Next()) {
    const std::string name = a->Name();
    if (std::find(asked_.begin(), asked_.end(), name) != asked_.end()) continue;
    const std::string hint = did_you_mean(name, asked_);
    problems_.error(line(), tag() + " has an unknown attribute '" + name + "'; expected " + join(asked_) +
                                (hint.empty() ? "" : "; " + hint));
  }
}

void check_children(const tinyxml2::XMLElement& parent, const std::vector<std::string>& allowed,
                    XmlProblems& problems) {
  for (const tinyxml2::XMLElement* c = parent.FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string name = c->Name();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    const std::string hint = did_you_mean(name, allowed);
    problems.error(c->GetLineNum(), "unknown element <" + name + "> in <" + parent.Name() + ">; expected <" +
                                        join(allowed, ">, <") + ">" + (hint.empty() ? "" : "; " + hint));
  }
}

}  // namespace agarre::sim

#include "number_list.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace agarre::sim::detail {

std::optional<double> parse_number(const char* text) {
  if (text == nullptr) return std::nullopt;
  while (std::isspace(static_cast<unsigned char>(*text))) ++text;
  if (*text == '\0') return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  while (std::isspace(static_cast<unsigned char>(*end))) ++end;
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::vector<double>> parse_number_list(const char* text, std::string* error) {
  std::vector<double> values;
  if (text == nullptr) return values;
  const auto separator = [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == ','; };
  const char* p = text;
  while (true) {
    while (*p != '\0' && separator(*p)) ++p;
    if (*p == '\0') return values;
    const char* word = p;
    while (*p != '\0' && !separator(*p)) ++p;
    const std::string token(word, p);
    const std::optional<double> value = parse_number(token.c_str());
    if (!value) {
      if (error) *error = "number " + std::to_string(values.size() + 1) + " \"" + token + "\" is not a finite number";
      return std::nullopt;
    }
    values.push_back(*value);
  }
}

}  // namespace agarre::sim::detail

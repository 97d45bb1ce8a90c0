// Checks of command-line values that say what was expected in words: CLI11's own range check
// prints the type's whole range ("0.000000 to 1797693...") and lets NaN through.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace agarre::cli {

// A whole number >= `min`: "a whole number of cycles, 0 or more, not '1e3'".
inline CLI::Validator whole_number(long long min, const std::string& of_what) {
  return CLI::Validator(
      [min, of_what](std::string& text) -> std::string {
        long long value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec == std::errc() && end == text.data() + text.size() && value >= min) return {};
        return "expects a whole number of " + of_what + ", " + std::to_string(min) + " or more, not '" + text + "'";
      },
      "COUNT");
}

// A finite number in [low, high]: "seconds between 0.01 and 60, not 'nan'".
inline CLI::Validator finite_between(double low, double high, const std::string& of_what) {
  const auto shown = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (!text.empty() && *end == '\0' && std::isfinite(value) && value >= low && value <= high) return {};
        return "expects " + of_what + " between " + shown(low) + " and " + shown(high) + ", not '" + text + "'";
      },
      "NUMBER");
}

}  // namespace agarre::cli

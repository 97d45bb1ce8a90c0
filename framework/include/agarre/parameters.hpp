// Typed, named, documented parameters with defaults, units and valid ranges (thesis §3.1.1:
// "for each parameter not specified ... a default value will be assumed").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace agarre {

enum class ParamType { boolean, integer, real, text, real_list };
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

std::string_view to_string(ParamType t);
std::string format_value(const ParamValue& v);
ParamType type_of(const ParamValue& v);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  ParamValue default_value;
  std::string doc;
  std::string unit;                  // "m", "px", "rad", "s", ... empty when unitless
  std::optional<double> min, max;    // inclusive; for lists, applies to every element
  std::vector<std::string> choices;  // for text: the accepted values, empty = any

  ParamSpec& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParamSpec& at_least(double lo) {
    min = lo;
    return *this;
  }
  ParamSpec& units(std::string u) {
    unit = std::move(u);
    return *this;
  }
  ParamSpec& one_of(std::vector<std::string> c) {
    choices = std::move(c);
    return *this;
  }
  // "[0, 10] px", "one of {otsu, histogram}", or "" when unconstrained.
  std::string constraint_text() const;
};

// Why a parameter value was refused, without the component context (the caller adds it).
struct ParamError {
  std::string message;
};

// Parses XML/command-line text for `spec`: type, then range and choices.
std::variant<ParamValue, ParamError> parse_param(const ParamSpec& spec, std::string_view text);
// Checks an already typed value: type, range and choices. Empty when valid.
std::optional<ParamError> check_param(const ParamSpec& spec, const ParamValue& value);

}  // namespace agarre

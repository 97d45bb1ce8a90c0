// Numbers in object files: one attribute value, or a list of coordinates in an element's text.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace agarre::sim::detail {

// The whole text as one finite number, or nothing.
std::optional<double> parse_number(const char* text);

// Numbers separated by white space or commas; on failure nothing, with the offending word and
// its position (1-based) in *error.
std::optional<std::vector<double>> parse_number_list(const char* text, std::string* error);

}  // namespace agarre::sim::detail

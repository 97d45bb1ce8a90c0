// Numbers in messages and files: the shortest text that reads back to the same double.
#pragma once

#include <string>

namespace agarre::vision {

std::string format_number(double value);

}  // namespace agarre::vision

// A number with a fixed count of decimals, for the sentences and tables people read.
#pragma once

#include <string>

namespace agarre::text {

// `value` rounded to `decimals` digits after the point, as printf's "%.*f" writes it in the C
// locale: fixed(12.345, 1) == "12.3", fixed(2.0, 0) == "2", fixed(NaN, 2) == "nan".
std::string fixed(double value, int decimals);

}  // namespace agarre::text

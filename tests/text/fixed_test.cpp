// fixed: printf's "%.*f", as the status sentences and reports print numbers.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "agarre/text/fixed.hpp"

using agarre::text::fixed;

TEST_CASE("a number with the asked count of decimals, rounded") {
  CHECK(fixed(12.345, 1) == "12.3");
  CHECK(fixed(12.35, 3) == "12.350");
  CHECK(fixed(2.0, 0) == "2");
  CHECK(fixed(0.5, 0) == "0");  // round half to even, as printf
  CHECK(fixed(-0.004, 2) == "-0.00");
  CHECK(fixed(1234567.0, 2) == "1234567.00");
}

TEST_CASE("values without digits and very large values") {
  CHECK(fixed(std::numeric_limits<double>::quiet_NaN(), 2) == "nan");
  CHECK(fixed(-std::numeric_limits<double>::infinity(), 1) == "-inf");
  const std::string largest = fixed(std::numeric_limits<double>::max(), 3);
  CHECK(largest.size() == 309 + 4);  // every digit: no buffer cuts it
  CHECK(largest.substr(largest.size() - 4) == ".000");
}

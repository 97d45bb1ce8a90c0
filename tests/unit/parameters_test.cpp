// Parameter parsing, checking and formatting (framework/src/core/parameters.cpp).
#include <catch2/catch.hpp>

#include "agarre/parameters.hpp"

using namespace agarre;

namespace {
ParamSpec real_spec() {
  ParamSpec s;
  s.name = "sigma";
  s.type = ParamType::real;
  s.default_value = 1.0;
  s.range(0.0, 10.0).units("px");
  return s;
}
}  // namespace

TEST_CASE("a real parameter parses numbers and refuses the rest", "[parameters]") {
  const auto s = real_spec();
  CHECK(std::get<double>(std::get<ParamValue>(parse_param(s, "2.5"))) == 2.5);
  CHECK(std::get<double>(std::get<ParamValue>(parse_param(s, " 3 "))) == 3.0);
  auto bad = parse_param(s, "abc");
  REQUIRE(std::holds_alternative<ParamError>(bad));
  CHECK(std::get<ParamError>(bad).message == "value 'abc' is not a number");
  auto nan = parse_param(s, "nan");
  CHECK(std::holds_alternative<ParamError>(nan));
  auto trailing = parse_param(s, "2.5x");
  CHECK(std::holds_alternative<ParamError>(trailing));
}

TEST_CASE("a value out of range names the range and the unit", "[parameters]") {
  auto r = parse_param(real_spec(), "12");
  REQUIRE(std::holds_alternative<ParamError>(r));
  CHECK(std::get<ParamError>(r).message == "value 12 is out of range [0, 10] px");
  CHECK(std::holds_alternative<ParamValue>(parse_param(real_spec(), "10")));  // inclusive
  CHECK(std::holds_alternative<ParamValue>(parse_param(real_spec(), "0")));
}

TEST_CASE("integers, bools, text choices and lists", "[parameters]") {
  ParamSpec i;
  i.name = "k";
  i.type = ParamType::integer;
  i.default_value = std::int64_t{3};
  i.range(1, 50);
  CHECK(std::get<std::int64_t>(std::get<ParamValue>(parse_param(i, "7"))) == 7);
  CHECK(std::get<ParamError>(parse_param(i, "7.5")).message == "value '7.5' is not an integer");
  CHECK(std::get<ParamError>(parse_param(i, "0")).message == "value 0 is out of range [1, 50]");

  ParamSpec b;
  b.name = "loop";
  b.type = ParamType::boolean;
  b.default_value = false;
  CHECK(std::get<bool>(std::get<ParamValue>(parse_param(b, "true"))));
  CHECK_FALSE(std::get<bool>(std::get<ParamValue>(parse_param(b, "off"))));
  CHECK(std::get<ParamError>(parse_param(b, "maybe")).message == "value 'maybe' is not a bool (true or false)");

  ParamSpec t;
  t.name = "method";
  t.type = ParamType::text;
  t.default_value = std::string("otsu");
  t.one_of({"otsu", "histogram", "adaptive"});
  CHECK(std::get<std::string>(std::get<ParamValue>(parse_param(t, "histogram"))) == "histogram");
  CHECK(std::get<ParamError>(parse_param(t, "mean")).message == "value 'mean' is not one of {otsu, histogram, adaptive}");

  ParamSpec l;
  l.name = "weights";
  l.type = ParamType::real_list;
  l.default_value = std::vector<double>{1, 1, 1};
  l.range(0, 1);
  CHECK(std::get<std::vector<double>>(std::get<ParamValue>(parse_param(l, "0.5, 0.25 1"))) == std::vector<double>{0.5, 0.25, 1});
  CHECK(std::get<ParamError>(parse_param(l, "0.5 x")).message == "element 'x' of '0.5 x' is not a number");
  CHECK(std::get<ParamError>(parse_param(l, "0.5 2")).message == "value 2 is out of range [0, 1]");
}

TEST_CASE("check_param refuses a value of the wrong type", "[parameters]") {
  auto e = check_param(real_spec(), ParamValue{std::string("x")});
  REQUIRE(e);
  CHECK(e->message == "expects a double, got a string");
  CHECK_FALSE(check_param(real_spec(), ParamValue{5.0}));
}

TEST_CASE("values format back to text that parses to the same value", "[parameters]") {
  CHECK(format_value(ParamValue{0.1}) == "0.1");
  CHECK(format_value(ParamValue{std::int64_t{-4}}) == "-4");
  CHECK(format_value(ParamValue{true}) == "true");
  CHECK(format_value(ParamValue{std::vector<double>{1.5, 2}}) == "1.5 2");
  const auto s = real_spec();
  CHECK(std::get<double>(std::get<ParamValue>(parse_param(s, format_value(ParamValue{3.25}))) ) == 3.25);
}

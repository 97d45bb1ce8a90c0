#include "agarre/parameters.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace agarre {
namespace {

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_double(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_int(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<ParamError> check_range(const ParamSpec& spec, double v) {
  if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max))
    return ParamError{"value " + format_number(v) + " is out of range " + spec.constraint_text()};
  return std::nullopt;
}

}  // namespace

std::string_view to_string(ParamType t) {
  switch (t) {
    case ParamType::boolean: return "bool";
    case ParamType::integer: return "int";
    case ParamType::real: return "double";
    case ParamType::text: return "string";
    case ParamType::real_list: return "list of double";
  }
  return "?";
}

ParamType type_of(const ParamValue& v) { return static_cast<ParamType>(v.index()); }

std::string format_value(const ParamValue& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_number(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& l) const {
      std::string out;
      // Appends piecewise: `"literal" + std::string&&` trips g++ 12's -Wrestrict at -O3 (GCC PR105329).
      for (std::size_t i = 0; i < l.size(); ++i) {
        if (i) out += ' ';
        out += format_number(l[i]);
      }
      return out;
    }
  };
  return std::visit(Visitor{}, v);
}

std::string ParamSpec::constraint_text() const {
  std::string out;
  if (!choices.empty()) {
    out = "one of {";
    for (std::size_t i = 0; i < choices.size(); ++i) out += (i ? ", " : "") + choices[i];
    return out + "}";
  }
  if (!min && !max) return out;
  if (min && max) out = std::string("[") + format_number(*min) + ", " + format_number(*max) + "]";  // see format_value
  else if (min) out = ">= " + format_number(*min);
  else out = "<= " + format_number(*max);
  if (!unit.empty()) out += " " + unit;
  return out;
}

std::optional<ParamError> check_param(const ParamSpec& spec, const ParamValue& value) {
  if (type_of(value) != spec.type)
    return ParamError{"expects a " + std::string(to_string(spec.type)) + ", got a " +
                      std::string(to_string(type_of(value)))};
  switch (spec.type) {
    case ParamType::integer: return check_range(spec, static_cast<double>(std::get<std::int64_t>(value)));
    case ParamType::real: return check_range(spec, std::get<double>(value));
    case ParamType::real_list:
      for (double d : std::get<std::vector<double>>(value))
        if (auto e = check_range(spec, d)) return e;
      return std::nullopt;
    case ParamType::text: {
      const auto& s = std::get<std::string>(value);
      if (spec.choices.empty()) return std::nullopt;
      for (const auto& c : spec.choices)
        if (c == s) return std::nullopt;
      return ParamError{"value '" + s + "' is not " + spec.constraint_text()};
    }
    case ParamType::boolean: return std::nullopt;
  }
  return std::nullopt;
}

std::variant<ParamValue, ParamError> parse_param(const ParamSpec& spec, std::string_view text) {
  const auto expected = [&](std::string_view what) {
    return ParamError{"value '" + std::string(text) + "' is not " + std::string(what)};
  };
  ParamValue value;
  switch (spec.type) {
    case ParamType::boolean: {
      const auto t = trim(text);
      if (t == "true" || t == "1" || t == "yes" || t == "on") value = true;
      else if (t == "false" || t == "0" || t == "no" || t == "off") value = false;
      else return expected("a bool (true or false)");
      break;
    }
    case ParamType::integer: {
      const auto v = parse_int(text);
      if (!v) return expected("an integer");
      value = *v;
      break;
    }
    case ParamType::real: {
      const auto v = parse_double(text);
      if (!v) return expected("a number");
      value = *v;
      break;
    }
    case ParamType::text: value = std::string(text); break;
    case ParamType::real_list: {
      std::vector<double> list;
      std::string s(text);
      for (char& c : s)
        if (c == ',' || c == ';') c = ' ';
      std::istringstream is(s);
      std::string item;
      while (is >> item) {
        const auto v = parse_double(item);
        if (!v) return ParamError{"element '" + item + "' of '" + std::string(text) + "' is not a number"};
        list.push_back(*v);
      }
      value = std::move(list);
      break;
    }
  }
  if (auto e = check_param(spec, value)) return *e;
  return value;
}

}  // namespace agarre

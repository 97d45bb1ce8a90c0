#include "agarre/interface.hpp"

namespace agarre {

std::string_view to_string(ComponentKind k) {
  switch (k) {
    case ComponentKind::sensor: return "sensor";
    case ComponentKind::filter: return "filter";
    case ComponentKind::actuator: return "actuator";
  }
  return "?";
}

std::string PortInfo::type_str() const {
  if (type_name == "*") return dynamic ? "any (fixed at configure)" : "any";
  return TypeTag{type_name, type_version, type_size}.str();
}

namespace {
template <class T>
const T* find_by_name(const std::vector<T>& v, std::string_view n) {
  for (const auto& x : v)
    if (x.name == n) return &x;
  return nullptr;
}

void compare_ports(const char* what, const std::vector<PortInfo>& expected, const std::vector<PortInfo>& actual,
                   std::vector<std::string>& out) {
  for (const auto& e : expected) {
    const auto* a = find_by_name(actual, e.name);
    if (!a) {
      out.push_back(std::string(what) + " '" + e.name + "' is missing");
    } else if (a->type_name != e.type_name || a->type_version != e.type_version || a->type_size != e.type_size) {
      out.push_back(std::string(what) + " '" + e.name + "' has type " + a->type_str() + ", expected " + e.type_str());
    } else if (a->required != e.required) {
      out.push_back(std::string(what) + " '" + e.name + "' is " + (a->required ? "required" : "optional") +
                    ", expected " + (e.required ? "required" : "optional"));
    }
  }
  for (const auto& a : actual)
    if (!find_by_name(expected, a.name)) out.push_back(std::string(what) + " '" + a.name + "' is not declared");
}
}  // namespace

const PortInfo* InterfaceInfo::find_input(std::string_view n) const { return find_by_name(inputs, n); }
const PortInfo* InterfaceInfo::find_output(std::string_view n) const { return find_by_name(outputs, n); }
const ParamSpec* InterfaceInfo::find_parameter(std::string_view n) const { return find_by_name(parameters, n); }

std::vector<std::string> interface_differences(const InterfaceInfo& expected, const InterfaceInfo& actual,
                                               bool compare_parameter_defaults) {
  std::vector<std::string> out;
  compare_ports("input", expected.inputs, actual.inputs, out);
  compare_ports("output", expected.outputs, actual.outputs, out);
  for (const auto& e : expected.parameters) {
    const auto* a = find_by_name(actual.parameters, e.name);
    if (!a) {
      out.push_back("parameter '" + e.name + "' is missing");
    } else if (a->type != e.type) {
      out.push_back("parameter '" + e.name + "' has type " + std::string(to_string(a->type)) + ", expected " +
                    std::string(to_string(e.type)));
    } else if (compare_parameter_defaults &&
               (a->default_value != e.default_value || a->min != e.min || a->max != e.max || a->choices != e.choices)) {
      out.push_back("parameter '" + e.name + "' has default " + format_value(a->default_value) + " " +
                    a->constraint_text() + ", expected " + format_value(e.default_value) + " " + e.constraint_text());
    }
  }
  for (const auto& a : actual.parameters)
    if (!find_by_name(expected.parameters, a.name)) out.push_back("parameter '" + a.name + "' is not declared");
  return out;
}

}  // namespace agarre

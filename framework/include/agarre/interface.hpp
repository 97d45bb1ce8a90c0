// Plain-data description of a component's interfaces (ports and parameters): what a
// manifest lists, what `agarre describe` prints, what type checking compares.
#pragma once

#include <string>
#include <vector>

#include "agarre/parameters.hpp"
#include "agarre/port_type.hpp"

namespace agarre {

enum class ComponentKind { sensor, filter, actuator };
std::string_view to_string(ComponentKind k);

struct PortInfo {
  std::string name;
  std::string type_name;  // registered name, "*" for any
  std::uint32_t type_version = 0;
  std::uint32_t type_size = 0;
  std::string doc;
  bool required = true;  // inputs only
  bool dynamic = false;  // outputs whose type is fixed at configure time
  bool operator==(const PortInfo&) const = default;
  std::string type_str() const;
};

struct InterfaceInfo {
  std::vector<PortInfo> inputs;
  std::vector<PortInfo> outputs;
  std::vector<ParamSpec> parameters;
  // Not empty for a safety component (a guard): why it refuses live changes (docs/reliability.md).
  std::string safety;

  // The thesis's rule: the kind follows from the interfaces (§3.1.1).
  ComponentKind kind() const {
    if (inputs.empty()) return ComponentKind::sensor;
    if (outputs.empty()) return ComponentKind::actuator;
    return ComponentKind::filter;
  }
  const PortInfo* find_input(std::string_view n) const;
  const PortInfo* find_output(std::string_view n) const;
  const ParamSpec* find_parameter(std::string_view n) const;
};

// Differences between two interfaces, one sentence each (empty when equal). Used to check
// a manifest against an instance and a replacement against the component it replaces.
std::vector<std::string> interface_differences(const InterfaceInfo& expected, const InterfaceInfo& actual,
                                               bool compare_parameter_defaults = true);

}  // namespace agarre

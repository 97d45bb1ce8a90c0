// Human- and editor-facing descriptions generated from the loaded plugins: the text of
// `agarre describe`, the Markdown plugin reference, and the XSD of task files.
#pragma once

#include <string>

#include "agarre/host/plugin_host.hpp"
#include "agarre/host/task_model.hpp"

namespace agarre {

// Port diagram, parameters with defaults/ranges/units/docs, library and version.
std::string describe_text(const ComponentType& type);
std::string describe_markdown(const ComponentType& type);
// Interface of a composite (behavior) file: exported ports and parameters.
std::string describe_composite_text(const CompositeDef& def);
// Every loaded component type, grouped by package.
std::string reference_markdown(const PluginHost& host);
// XSD 1.0 schema for task and composite files; component types and parameter names are
// enumerated from the loaded plugins so that editors complete them.
std::string task_schema_xsd(const PluginHost& host);

}  // namespace agarre

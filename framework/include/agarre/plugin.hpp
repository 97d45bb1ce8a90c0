// Writing a plugin: one class per component and one registration line, plus one
// AGARRE_PLUGIN line per library:
//
//   class Gain final : public agarre::Component { ... };
//   AGARRE_COMPONENT(Gain, "demo.gain", "Multiplies a number by a constant gain.")
//   AGARRE_PLUGIN("demo", "1.0.0")     // in exactly one source file of the library
//
// The host first reads the plain-C symbol `agarre_plugin_abi` (refusing a library built
// for another ABI without calling into it), then `agarre_plugin_entry`.
#pragma once

#include <boost/config.hpp>
#include <memory>
#include <string>
#include <vector>

#include "agarre/component.hpp"
#include "agarre/config.hpp"
#include "agarre/version.hpp"

namespace agarre {

using ComponentMaker = std::unique_ptr<Component> (*)();

struct ComponentFactory {
  std::string type_name;  // "package.component"
  std::string summary;    // one sentence for `agarre plugins`
  ComponentMaker make;
};

struct PluginInfo {
  std::string package;
  std::string library_version;
  std::vector<ComponentFactory> components;
};

namespace plugin_detail {
// One per library (hidden visibility: never merged with another library's registry).
__attribute__((visibility("hidden"))) PluginInfo& plugin_info();

struct Registrar {
  Registrar(const char* type_name, const char* summary, ComponentMaker make) {
    plugin_info().components.push_back(ComponentFactory{type_name, summary, make});
  }
};
}  // namespace plugin_detail

}  // namespace agarre

#define AGARRE_DETAIL_CONCAT2(a, b) a##b
#define AGARRE_DETAIL_CONCAT(a, b) AGARRE_DETAIL_CONCAT2(a, b)

#define AGARRE_PLUGIN(PACKAGE, LIBRARY_VERSION)                                                   \
  extern "C" BOOST_SYMBOL_EXPORT const agarre::AbiStamp agarre_plugin_abi;                        \
  extern "C" BOOST_SYMBOL_EXPORT const agarre::AbiStamp agarre_plugin_abi =                       \
      agarre::current_abi_stamp(AGARRE_VERSION_STRING);                                           \
  agarre::PluginInfo& agarre::plugin_detail::plugin_info() {                                      \
    static agarre::PluginInfo info{PACKAGE, LIBRARY_VERSION, {}};                                 \
    return info;                                                                                  \
  }                                                                                               \
  extern "C" BOOST_SYMBOL_EXPORT const agarre::PluginInfo* agarre_plugin_entry();                 \
  extern "C" BOOST_SYMBOL_EXPORT const agarre::PluginInfo* agarre_plugin_entry() {                \
    return &agarre::plugin_detail::plugin_info();                                                 \
  }

#define AGARRE_COMPONENT(CLASS, TYPE_NAME, SUMMARY)                                               \
  static const agarre::plugin_detail::Registrar AGARRE_DETAIL_CONCAT(agarre_registrar_, __LINE__){ \
      TYPE_NAME, SUMMARY, +[]() -> std::unique_ptr<agarre::Component> { return std::make_unique<CLASS>(); }};

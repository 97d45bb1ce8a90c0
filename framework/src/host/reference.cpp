#include "agarre/host/reference.hpp"

#include "agarre/host/sequencer.hpp"
#include "agarre/host/sequencing.hpp"
#include "agarre/text/markup_escape.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace agarre {

namespace {

std::string param_line(const ParamSpec& p) {
  std::string out = p.name + " : " + std::string(to_string(p.type)) + " = " + format_value(p.default_value);
  if (p.type == ParamType::text) out = p.name + " : string = \"" + format_value(p.default_value) + "\"";
  const auto c = p.constraint_text();
  if (!c.empty()) out += "  " + c;
  else if (!p.unit.empty()) out += "  [" + p.unit + "]";
  return out;
}

// Drake-style port diagram: inputs on the left, outputs on the right.
std::string port_diagram(const std::string& name, const InterfaceInfo& m) {
  std::ostringstream os;
  std::size_t left = 0;
  for (const auto& i : m.inputs) left = std::max(left, i.name.size() + (i.required ? 0 : 2));
  const std::size_t rows = std::max({m.inputs.size(), m.outputs.size(), std::size_t{1}});
  const std::size_t width = std::max<std::size_t>(name.size() + 4, 20);
  const std::string pad(left + 4, ' ');
  os << pad << "+" << std::string(width, '-') << "+\n";
  os << pad << "| " << name << std::string(width - name.size() - 1, ' ') << "|\n";
  for (std::size_t r = 0; r < rows; ++r) {
    std::string l, rr;
    if (r < m.inputs.size()) l = m.inputs[r].required ? m.inputs[r].name : "(" + m.inputs[r].name + ")";
    if (r < m.outputs.size()) rr = m.outputs[r].name;
    os << std::string(left - l.size(), ' ') << l << (l.empty() ? "    |" : " -->|") << std::string(width, ' ') << "|"
       << (rr.empty() ? "" : "--> " + rr) << "\n";
  }
  os << pad << "+" << std::string(width, '-') << "+\n";
  return os.str();
}

}  // namespace

std::string describe_text(const ComponentType& t) {
  std::ostringstream os;
  os << t.type_name << " (" << to_string(t.manifest.kind()) << ")\n  " << t.summary << "\n\n";
  os << port_diagram(t.type_name, t.manifest) << "\n";
  if (!t.manifest.safety.empty()) os << "safety component: refuses live changes while a task runs: " << t.manifest.safety << "\n\n";
  os << "inputs:\n";
  if (t.manifest.inputs.empty()) os << "  (none)\n";
  for (const auto& i : t.manifest.inputs)
    os << "  " << i.name << " : " << i.type_str() << (i.required ? "" : "  [optional]") << "\n      " << i.doc << "\n";
  os << "outputs:\n";
  if (t.manifest.outputs.empty()) os << "  (none)\n";
  for (const auto& o : t.manifest.outputs) os << "  " << o.name << " : " << o.type_str() << "\n      " << o.doc << "\n";
  os << "parameters:\n";
  if (t.manifest.parameters.empty()) os << "  (none)\n";
  for (const auto& p : t.manifest.parameters) os << "  " << param_line(p) << "\n      " << p.doc << "\n";
  os << "library: " << t.library.string() << " (package " << t.package << " " << t.library_version << ")\n";
  return os.str();
}

std::string describe_markdown(const ComponentType& t) {
  std::ostringstream os;
  // A sequencer has no ports (the reference would call it a sensor): its machine is what a task
  // binds, so its states and events are shown instead of a port diagram.
  std::string error;
  const ComponentHandle instance = make_instance(t, error);
  if (const Sequencer* seq = instance ? as_sequencer(instance.get()) : nullptr) {
    os << "### `" << t.type_name << "` — sequencer\n\n" << t.summary << "\n\n";
    os << "| state | outcome | description |\n|---|---|---|\n";
    for (const auto& st : seq->states())
      os << "| `" << st.name << "` | " << (st.terminal() ? std::string(to_string(st.outcome)) : std::string("running"))
         << " | " << st.doc << " |\n";
    os << "\n| event | description |\n|---|---|\n";
    for (const auto& ev : seq->events()) os << "| `" << ev.name << "` | " << ev.doc << " |\n";
    os << "\n";
  } else {
    os << "### `" << t.type_name << "` — " << to_string(t.manifest.kind()) << "\n\n" << t.summary << "\n\n";
  }
  if (!t.manifest.safety.empty())
    os << "**Safety component**: it refuses live changes (hot swap, `set`, reload) while a task runs: " << t.manifest.safety << "\n\n";
  if (!instance || !as_sequencer(instance.get())) os << "```\n" << port_diagram(t.type_name, t.manifest) << "```\n\n";
  if (!t.manifest.inputs.empty()) {
    os << "| input | type | required | description |\n|---|---|---|---|\n";
    for (const auto& i : t.manifest.inputs)
      os << "| `" << i.name << "` | `" << i.type_name << "` | " << (i.required ? "yes" : "no") << " | " << i.doc << " |\n";
    os << "\n";
  }
  if (!t.manifest.outputs.empty()) {
    os << "| output | type | description |\n|---|---|---|\n";
    for (const auto& o : t.manifest.outputs)
      os << "| `" << o.name << "` | `" << (o.dynamic ? "any (fixed at configure)" : o.type_name) << "` | " << o.doc << " |\n";
    os << "\n";
  }
  if (!t.manifest.parameters.empty()) {
    os << "| parameter | type | default | valid | unit | description |\n|---|---|---|---|---|---|\n";
    for (const auto& p : t.manifest.parameters) {
      std::string c = p.constraint_text();
      if (!p.unit.empty() && c.size() > p.unit.size()) c = c.substr(0, c.size() - p.unit.size() - 1);
      os << "| `" << p.name << "` | " << to_string(p.type) << " | `" << format_value(p.default_value) << "` | " << c
         << " | " << p.unit << " | " << p.doc << " |\n";
    }
    os << "\n";
  }
  return os.str();
}

std::string describe_composite_text(const CompositeDef& def) {
  std::ostringstream os;
  InterfaceInfo m;
  for (const auto& i : def.inputs) m.inputs.push_back({i.name, "*", 0, 0, i.doc, true, false});
  for (const auto& o : def.outputs) m.outputs.push_back({o.name, "*", 0, 0, o.doc, true, false});
  os << def.name << " (composite " << to_string(m.kind()) << ", " << def.file << ")\n  " << def.doc << "\n\n";
  os << port_diagram(def.name, m) << "\n";
  os << "inputs:\n";
  for (const auto& i : def.inputs) {
    std::vector<std::string> t;
    for (const auto& e : i.targets) t.push_back(e.str());
    os << "  " << i.name << " -> " << join(t) << "\n      " << i.doc << "\n";
  }
  os << "outputs:\n";
  for (const auto& o : def.outputs) os << "  " << o.name << " <- " << o.source.str() << "\n      " << o.doc << "\n";
  os << "parameters:\n";
  for (const auto& p : def.params) {
    std::vector<std::string> t;
    for (const auto& e : p.targets) t.push_back(e.str());
    for (const auto& id : p.type_of) t.push_back("type of " + id);
    os << "  " << p.name << (p.default_value ? " = " + *p.default_value : "") << " -> " << join(t) << "\n      " << p.doc << "\n";
  }
  os << "components:\n";
  for (const auto& c : def.components) os << "  " << c.id << " : " << c.type << "\n";
  for (const auto& c : def.composites) os << "  " << c.id << " : composite " << c.file << "\n";
  return os.str();
}

std::string reference_markdown(const PluginHost& host) {
  std::map<std::string, std::vector<const ComponentType*>> by_package;
  for (const auto* t : host.types()) by_package[t->package].push_back(t);
  std::ostringstream os;
  os << "# Plugin reference\n\nGenerated by `agarre describe --markdown` from the installed plugins; do not edit.\n\n";
  for (const auto& [pkg, types] : by_package) {
    os << "## Package `" << pkg << "` (" << types.front()->library.filename().string() << ", version "
       << types.front()->library_version << ")\n\n";
    for (const auto* t : types) os << describe_markdown(*t);
  }
  return os.str();
}

std::string task_schema_xsd(const PluginHost& host) {
  std::set<std::string> params;
  for (const auto* t : host.types())
    for (const auto& p : t->manifest.parameters) params.insert(p.name);
  std::ostringstream os;
  os << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated by `agarre schema` from the installed plugins. Task and composite files of agarre. -->
<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema" elementFormDefault="qualified">
  <xs:simpleType name="ComponentType">
    <xs:union memberTypes="xs:string">
      <xs:simpleType>
        <xs:restriction base="xs:string">
)";
  for (const auto* t : host.types())
    os << "          <xs:enumeration value=\"" << text::escape_markup(t->type_name) << "\"><xs:annotation><xs:documentation>"
       << text::escape_markup(t->summary) << "</xs:documentation></xs:annotation></xs:enumeration>\n";
  os << R"(        </xs:restriction>
      </xs:simpleType>
    </xs:union>
  </xs:simpleType>
  <xs:simpleType name="ParameterName">
    <xs:union memberTypes="xs:string">
      <xs:simpleType>
        <xs:restriction base="xs:string">
)";
  for (const auto& p : params) os << "          <xs:enumeration value=\"" << text::escape_markup(p) << "\"/>\n";
  os << R"(        </xs:restriction>
      </xs:simpleType>
    </xs:union>
  </xs:simpleType>
  <xs:simpleType name="Id"><xs:restriction base="xs:string"><xs:pattern value="[A-Za-z0-9_\-]+"/></xs:restriction></xs:simpleType>
  <xs:simpleType name="Endpoint"><xs:restriction base="xs:string"><xs:pattern value="[A-Za-z0-9_\-]+\.[A-Za-z0-9_\-]+"/></xs:restriction></xs:simpleType>
  <xs:simpleType name="Endpoints"><xs:list itemType="Endpoint"/></xs:simpleType>
  <xs:complexType name="Param">
    <xs:attribute name="name" type="ParameterName" use="required"/>
    <xs:attribute name="value" type="xs:string" use="required"/>
  </xs:complexType>
  <xs:complexType name="Component">
    <xs:sequence><xs:element name="param" type="Param" minOccurs="0" maxOccurs="unbounded"/></xs:sequence>
    <xs:attribute name="id" type="Id" use="required"/>
    <xs:attribute name="type" type="ComponentType" use="required"/>
  </xs:complexType>
  <xs:complexType name="CompositeRef">
    <xs:sequence><xs:element name="param" type="Param" minOccurs="0" maxOccurs="unbounded"/></xs:sequence>
    <xs:attribute name="id" type="Id" use="required"/>
    <xs:attribute name="file" type="xs:string" use="required"/>
  </xs:complexType>
  <xs:complexType name="Connect">
    <xs:attribute name="from" type="Endpoint" use="required"/>
    <xs:attribute name="to" type="Endpoint" use="required"/>
    <xs:attribute name="delay" type="xs:nonNegativeInteger"/>
  </xs:complexType>
  <xs:complexType name="Sequencer">
    <xs:choice minOccurs="0" maxOccurs="unbounded">
      <xs:element name="param" type="Param"/>
      <xs:element name="state"><xs:complexType>
        <xs:attribute name="name" type="Id" use="required"/>
        <xs:attribute name="behaviors" type="xs:string"/>
        <xs:attribute name="timeout_s" type="xs:double"/>
      </xs:complexType></xs:element>
      <xs:element name="event"><xs:complexType>
        <xs:attribute name="name" type="Id" use="required"/>
        <xs:attribute name="signal" type="xs:string" use="required"/>
      </xs:complexType></xs:element>
    </xs:choice>
    <xs:attribute name="name" type="Id"/>
    <xs:attribute name="type" type="ComponentType" use="required"/>
  </xs:complexType>
  <xs:group name="GraphElements">
    <xs:choice>
      <xs:element name="component" type="Component"/>
      <xs:element name="composite" type="CompositeRef"/>
      <xs:element name="behavior" type="CompositeRef"/>
      <xs:element name="connect" type="Connect"/>
    </xs:choice>
  </xs:group>
  <xs:element name="task">
    <xs:complexType>
      <xs:choice minOccurs="0" maxOccurs="unbounded">
        <xs:element name="plugins"><xs:complexType><xs:attribute name="path" type="xs:string" use="required"/></xs:complexType></xs:element>
        <xs:element name="clock"><xs:complexType>
          <xs:attribute name="mode"><xs:simpleType><xs:restriction base="xs:string">
            <xs:enumeration value="wall"/><xs:enumeration value="free"/><xs:enumeration value="lockstep"/>
          </xs:restriction></xs:simpleType></xs:attribute>
          <xs:attribute name="period" type="xs:double"/>
          <xs:attribute name="source" type="Id"/>
        </xs:complexType></xs:element>
        <xs:element name="run"><xs:complexType>
          <xs:attribute name="cycles" type="xs:nonNegativeInteger"/>
          <xs:attribute name="duration" type="xs:double"/>
        </xs:complexType></xs:element>
        <xs:element name="executor"><xs:complexType>
          <xs:attribute name="threads" type="xs:positiveInteger"/>
          <xs:attribute name="step_deadline" type="xs:double"/>
          <xs:attribute name="realtime_priority"><xs:simpleType><xs:restriction base="xs:nonNegativeInteger">
            <xs:maxInclusive value="99"/>
          </xs:restriction></xs:simpleType></xs:attribute>
          <xs:attribute name="on_error"><xs:simpleType><xs:restriction base="xs:string">
            <xs:enumeration value="continue"/><xs:enumeration value="stop"/>
          </xs:restriction></xs:simpleType></xs:attribute>
        </xs:complexType></xs:element>
        <xs:element name="sequencer" type="Sequencer"/>
        <xs:element name="set"><xs:complexType>
          <xs:attribute name="param" type="xs:string"/>
          <xs:attribute name="value" type="xs:string"/>
          <xs:attribute name="component" type="xs:string"/>
          <xs:attribute name="type" type="ComponentType"/>
          <xs:attribute name="behavior" type="xs:string"/>
          <xs:attribute name="composite" type="xs:string"/>
          <xs:attribute name="file" type="xs:string"/>
        </xs:complexType></xs:element>
        <xs:group ref="GraphElements"/>
      </xs:choice>
      <xs:attribute name="name" type="xs:string"/>
      <xs:attribute name="doc" type="xs:string"/>
      <xs:attribute name="extends" type="xs:string"/>
    </xs:complexType>
  </xs:element>
  <xs:complexType name="CompositeBody">
    <xs:choice minOccurs="0" maxOccurs="unbounded">
      <xs:element name="input"><xs:complexType>
        <xs:attribute name="name" type="Id" use="required"/>
        <xs:attribute name="to" type="Endpoints" use="required"/>
        <xs:attribute name="doc" type="xs:string"/>
      </xs:complexType></xs:element>
      <xs:element name="output"><xs:complexType>
        <xs:attribute name="name" type="Id" use="required"/>
        <xs:attribute name="from" type="Endpoint" use="required"/>
        <xs:attribute name="doc" type="xs:string"/>
      </xs:complexType></xs:element>
      <xs:element name="param"><xs:complexType>
        <xs:attribute name="name" type="Id" use="required"/>
        <xs:attribute name="to" type="Endpoints"/>
        <xs:attribute name="type_of" type="xs:string"/>
        <xs:attribute name="default" type="xs:string"/>
        <xs:attribute name="doc" type="xs:string"/>
      </xs:complexType></xs:element>
      <xs:group ref="GraphElements"/>
    </xs:choice>
    <xs:attribute name="name" type="xs:string"/>
    <xs:attribute name="doc" type="xs:string"/>
  </xs:complexType>
  <xs:element name="composite" type="CompositeBody"/>
  <xs:element name="behavior" type="CompositeBody"/>
</xs:schema>
)";
  return os.str();
}

}  // namespace agarre

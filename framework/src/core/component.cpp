#include "agarre/component.hpp"

#include "agarre/version.hpp"
#include "agarre/config.hpp"

namespace agarre {

const char* framework_version() { return AGARRE_VERSION_STRING; }

void InputBase::bind(const SlotBase* source, unsigned delay) {
  source_ = source;
  delay_line_.clear();
  for (unsigned i = 0; i < delay; ++i) delay_line_.push_back(make_slot());
}

void InputBase::copy_delay_line_from(const InputBase& other) {
  delay_line_.clear();
  for (const auto& old : other.delay_line_) {
    delay_line_.push_back(make_slot());
    delay_line_.back()->copy_from(*old);
  }
}

void InputBase::latch() {
  if (delay_line_.empty()) return;
  for (std::size_t i = delay_line_.size() - 1; i > 0; --i) delay_line_[i]->copy_from(*delay_line_[i - 1]);
  if (source_) delay_line_.front()->copy_from(*source_);
}

namespace {
PortInfo port_info(const InputBase& p) {
  return PortInfo{p.name(), std::string(p.type().name), p.type().version, p.type().size, p.doc(), p.required(), false};
}
PortInfo port_info(const OutputBase& p) {
  return PortInfo{p.name(), std::string(p.type().name), p.type().version, p.type().size, p.doc(), true, p.is_dynamic()};
}
}  // namespace

InterfaceInfo Component::interface_info() const {
  InterfaceInfo info;
  for (const auto& i : inputs_) info.inputs.push_back(port_info(*i));
  for (const auto& o : outputs_) info.outputs.push_back(port_info(*o));
  for (const auto& p : params_) info.parameters.push_back(p.spec);
  info.safety = safety_role_;
  return info;
}

InputBase* Component::find_input(std::string_view name) const {
  for (const auto& i : inputs_)
    if (i->name() == name) return i.get();
  return nullptr;
}

OutputBase* Component::find_output(std::string_view name) const {
  for (const auto& o : outputs_)
    if (o->name() == name) return o.get();
  return nullptr;
}

const ParamSpec* Component::find_parameter(std::string_view name) const {
  for (const auto& p : params_)
    if (p.spec.name == name) return &p.spec;
  return nullptr;
}

// Inputs and outputs are separate name spaces: a connection says which side it means.
void Component::check_new_port_name(const std::string& name, bool is_input) const {
  if (name.empty() || name.find_first_of(". /") != std::string::npos)
    throw std::logic_error("invalid port name '" + name + "': it must be non-empty, without '.', '/' or spaces");
  if (is_input ? find_input(name) != nullptr : find_output(name) != nullptr)
    throw std::logic_error(std::string(is_input ? "input" : "output") + " '" + name + "' is declared twice");
}

ParamSpec& Component::add_parameter(ParamSpec spec, std::function<void(const ParamValue&)> assign) {
  if (find_parameter(spec.name)) throw std::logic_error("parameter '" + spec.name + "' is declared twice");
  ParamValue current = spec.default_value;
  params_.push_back(BoundParam{std::move(spec), std::move(current), std::move(assign)});
  return params_.back().spec;
}

std::optional<ParamError> Component::set_parameter_text(std::string_view name, std::string_view text) {
  for (auto& p : params_) {
    if (p.spec.name != name) continue;
    auto parsed = parse_param(p.spec, text);
    if (auto* e = std::get_if<ParamError>(&parsed)) return *e;
    p.current = std::get<ParamValue>(std::move(parsed));
    p.assign(p.current);
    return std::nullopt;
  }
  return ParamError{"no parameter named '" + std::string(name) + "'"};
}

std::optional<ParamError> Component::set_parameter(std::string_view name, const ParamValue& value) {
  for (auto& p : params_) {
    if (p.spec.name != name) continue;
    if (auto e = check_param(p.spec, value)) return e;
    p.current = value;
    p.assign(p.current);
    return std::nullopt;
  }
  return ParamError{"no parameter named '" + std::string(name) + "'"};
}

ParamValue Component::parameter(std::string_view name) const {
  for (const auto& p : params_)
    if (p.spec.name == name) return p.current;
  throw std::out_of_range("no parameter named '" + std::string(name) + "'");
}

}  // namespace agarre

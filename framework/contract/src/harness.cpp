#include "agarre/contract/harness.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace agarre::contract {
namespace {

// Feeds the inputs of the component under test and never writes: every input is absent.
// Typed inputs get a slot of their own type (made by the input, as a replay output's would
// be); inputs that accept any type read an absent double.
class SilentSource final : public Component {
 public:
  SilentSource(const Component& consumer, InputFeed feed) {
    for (const auto& in : consumer.inputs()) {
      if (feed == InputFeed::optional_unconnected && !in->required()) continue;
      if (in->type().is_any()) {
        declare_output<double>(in->name(), "never written");
      } else {
        declare_dynamic_output(in->name(), "never written")
            .declare_type(std::string(in->type().name), in->type().version, in->type().size);
      }
      fed.push_back(in->name());
    }
  }
  void step(const StepContext&) override {}
  std::vector<std::string> fed;
};

// A neighbour whose step always throws, to see the executor contain the failure.
class Thrower final : public Component {
 public:
  void step(const StepContext&) override { throw std::runtime_error(Harness::kThrowerMessage); }
};

// Holds the encoded value a dynamic output writes (what a bridge to another process would
// receive), so that any recorded type can be observed without its C++ type.
class RawSlot final : public SlotBase {
 public:
  explicit RawSlot(TypeTag type) : SlotBase(type) {}
  bool serializable() const override { return true; }
  void serialize(ByteWriter& w) const override { w.put_bytes(bytes_.data(), bytes_.size()); }
  void deserialize(ByteReader& r) override {
    clear();
    const auto n = r.remaining();
    const auto* p = r.take(n);
    bytes_.assign(p, p + n);
  }
  // From a slot of any class with this type tag (a pass-through copies its input's slot here):
  // through the other's encoding, which for a RawSlot is its bytes.
  void copy_from(const SlotBase& other) override {
    bytes_.clear();
    if (other.serializable()) {
      ByteWriter w(bytes_);
      other.serialize(w);
    }
    if (other.present())
      mark_present(other.stamp());
    else
      clear();
  }

 private:
  std::vector<std::uint8_t> bytes_;
};

std::string describe_stamp(const Stamp& s) {
  std::ostringstream os;
  os.precision(17);
  os << "cycle " << s.cycle << ", t=" << s.time_s << " s";
  return os.str();
}

std::string list(const std::vector<std::string>& v) { return "[" + join(v) + "]"; }

}  // namespace

std::variant<Setting, std::string> parse_setting(std::string_view text) {
  const std::string usage = "expected <type>.<param>=<value>, e.g. core.replay.file=run.agrec";
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) return "'" + std::string(text) + "' has no '=': " + usage;
  const std::string_view target = text.substr(0, eq);
  const auto dot = target.rfind('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == target.size())
    return "'" + std::string(target) + "' does not name a component type and a parameter: " + usage;
  return Setting{std::string(target.substr(0, dot)), std::string(target.substr(dot + 1)),
                 std::string(text.substr(eq + 1))};
}

Harness::Harness(PluginHost& host, const std::string& type, const std::vector<Setting>& settings, InputFeed feed,
                 bool throwing_neighbour)
    : type_(type) {
  const ComponentType* t = host.find(type);
  if (!t) throw HarnessError("the library provides no component type '" + type + "'");
  manifest_ = t->manifest;
  std::string error;
  ComponentHandle c = host.create(type, error);
  if (!c) throw HarnessError(error);
  for (const auto& s : settings) {
    if (s.type != type) continue;
    if (auto e = c->set_parameter_text(s.param, s.value)) throw HarnessError("--set " + s.str() + ": " + e->message);
  }
  Status st;
  try {
    st = c->configure();
  } catch (const std::exception& e) {
    throw HarnessError(std::string("configure() threw: ") + e.what());
  }
  if (!st)
    throw HarnessError("configure() refused: " + st.message + " (give it what it needs with --set " + type +
                       ".<param>=<value>)");
  for (const auto& o : c->outputs()) {
    if (!o->is_dynamic()) continue;
    auto& d = static_cast<DynamicOutput&>(*o);
    if (!d.follows().empty()) continue;  // typed from its input when the task is wired, below
    if (d.declared_type().is_any())
      throw HarnessError("output '" + o->name() +
                         "' is fixed at configure time, but configure() declared no type for it");
    d.adopt_slot(std::make_unique<RawSlot>(d.declared_type()));
  }

  std::vector<TaskNode> nodes;
  std::vector<FlatEdge> edges;
  if (throwing_neighbour)
    nodes.push_back(TaskNode{kThrowerPath, "contract.thrower", {}, make_local_component<Thrower>()});
  auto source = make_local_component<SilentSource>(*c, feed);
  const std::vector<std::string> fed = static_cast<SilentSource&>(*source).fed;
  if (!fed.empty()) nodes.push_back(TaskNode{"silent_source", "contract.silent_source", {}, std::move(source)});
  node_ = nodes.size();
  nodes.push_back(TaskNode{kPath, type, {}, std::move(c)});
  for (const auto& port : fed) edges.push_back(FlatEdge{node_ - 1, port, node_, port, 0, {}});

  TaskSettings ts;
  ts.name = "contract";
  ts.clock = ClockMode::free;
  ts.period_s = kPeriodS;
  Diagnostics diags;
  task_ = Task::assemble(std::move(nodes), std::move(edges), ts, diags);
  if (!task_) throw HarnessError("the one-component task around it was refused:\n" + diags.str());
  for (const auto& o : component().outputs()) {
    if (!o->is_dynamic() || o->slot()) continue;
    auto& d = static_cast<DynamicOutput&>(*o);
    if (!d.declared_type().is_any()) d.adopt_slot(std::make_unique<RawSlot>(d.declared_type()));
  }
  executor_ = std::make_unique<Executor>(*task_);
}

Harness::~Harness() {
  // The executor stops the components; it must go before the task that owns them.
  executor_.reset();
  task_.reset();
}

Component& Harness::component() const { return *task_->nodes()[node_].component; }

void Harness::start() {
  if (auto st = executor_->start(); !st) throw HarnessError("start() refused: " + st.message);
}

void Harness::stop() { executor_->stop(); }

CycleSample Harness::step() {
  CycleSample s;
  s.cycle = executor_->cycle();
  executor_->step_cycle(static_cast<double>(s.cycle) * kPeriodS);
  for (const auto& o : component().outputs()) {
    OutputSample os;
    os.port = o->name();
    os.present = o->present();
    if (os.present) {
      const SlotBase& slot = *o->slot();
      os.stamp = slot.stamp();
      os.type = slot.type().str();
      os.serializable = slot.serializable();
      const PortInfo* declared = manifest_.find_output(o->name());
      const TypeTag expected = o->is_dynamic() ? static_cast<const DynamicOutput&>(*o).declared_type()
                               : declared ? TypeTag{declared->type_name, declared->type_version, declared->type_size}
                                          : o->type();
      if (!(slot.type() == expected))
        s.problems.push_back("output '" + o->name() + "' holds a value of type " + os.type + ", declared " +
                             expected.str());
      if (os.stamp.cycle != s.cycle)
        s.problems.push_back("output '" + o->name() + "' was written in cycle " + std::to_string(s.cycle) +
                             " but is stamped with cycle " + std::to_string(os.stamp.cycle));
      if (os.serializable) {
        try {
          ByteWriter w(os.bytes);
          slot.serialize(w);
        } catch (const std::exception& e) {
          s.problems.push_back("output '" + o->name() + "' could not be serialized: " + e.what());
        }
      }
    }
    s.outputs.push_back(std::move(os));
  }
  for (const auto& sig : executor_->last_cycle_signals())
    if (sig.component == kPath) s.signals.push_back(sig.name + (sig.detail.empty() ? "" : ": " + sig.detail));
  const auto& failures = executor_->failures();
  for (; failures_seen_ < failures.size(); ++failures_seen_)
    if (failures[failures_seen_].component == kPath) s.failures.push_back(failures[failures_seen_].what);
  return s;
}

std::string first_difference(const std::vector<CycleSample>& a, const std::vector<CycleSample>& b) {
  if (a.size() != b.size())
    return "the runs have " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " cycles";
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string at = "cycle " + std::to_string(a[k].cycle);
    if (a[k].failures != b[k].failures)
      return at + ": step failures differ: " + list(a[k].failures) + " vs " + list(b[k].failures);
    if (a[k].signals != b[k].signals)
      return at + ": signals differ: " + list(a[k].signals) + " vs " + list(b[k].signals);
    for (std::size_t i = 0; i < a[k].outputs.size() && i < b[k].outputs.size(); ++i) {
      const auto& x = a[k].outputs[i];
      const auto& y = b[k].outputs[i];
      const std::string where = at + ", output '" + x.port + "': ";
      if (x.present != y.present)
        return where + "present in " + (x.present ? "the first" : "the second") + " run, absent in the other";
      if (!x.present) continue;
      if (!(x.stamp == y.stamp))
        return where + "stamps differ (" + describe_stamp(x.stamp) + " vs " + describe_stamp(y.stamp) + ")";
      if (x.bytes != y.bytes) {
        std::size_t at_byte = 0;
        while (at_byte < x.bytes.size() && at_byte < y.bytes.size() && x.bytes[at_byte] == y.bytes[at_byte]) ++at_byte;
        return where + "serialized values differ (" + std::to_string(x.bytes.size()) + " vs " +
               std::to_string(y.bytes.size()) + " bytes, first difference at byte " + std::to_string(at_byte) + ")";
      }
    }
  }
  return {};
}

std::size_t count_mappings(const std::string& file) {
  std::error_code ec;
  const std::string target = std::filesystem::weakly_canonical(file, ec).string();
  std::ifstream maps("/proc/self/maps");
  std::size_t n = 0;
  std::string line;
  while (std::getline(maps, line)) {
    // address perms offset device inode [path]
    std::istringstream is(line);
    std::string field;
    for (int i = 0; i < 5; ++i) is >> field;
    std::string path;
    std::getline(is >> std::ws, path);
    if (path == target) ++n;
  }
  return n;
}

}  // namespace agarre::contract

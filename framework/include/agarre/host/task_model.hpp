// What a task or composite file says, before any plugin is involved: components,
// composites by file, connections, exported ports and parameters, each with its line.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agarre/host/diagnostics.hpp"

namespace agarre {

// "component.port" in a connection.
struct Endpoint {
  std::string component;
  std::string port;
  std::string str() const { return component + "." + port; }
};

struct ParamAssignment {
  std::string name;
  std::string value;
  SourceLocation where;
};

struct ComponentDecl {
  std::string id;
  std::string type;
  std::vector<ParamAssignment> params;
  SourceLocation where;
  SourceLocation type_where;  // where the type was chosen: `where`, or a <set component type>
};

struct CompositeDef;

struct CompositeRef {
  std::string id;
  std::string file;  // as written, relative to the including file
  std::vector<ParamAssignment> params;
  SourceLocation where;
  std::shared_ptr<const CompositeDef> def;  // null when the file could not be read
};

struct ConnectionDecl {
  Endpoint from;
  Endpoint to;
  unsigned delay = 0;  // cycles; > 0 makes a feedback edge legal
  SourceLocation where;
};

struct ExportedInput {
  std::string name;
  std::vector<Endpoint> targets;  // inner inputs fed by this input
  std::string doc;
  SourceLocation where;
};

struct ExportedOutput {
  std::string name;
  Endpoint source;  // the inner output this output shows
  std::string doc;
  SourceLocation where;
};

struct ExportedParam {
  std::string name;
  std::vector<Endpoint> targets;  // inner component.parameter pairs set by this parameter
  // type_of="binarize": the inner components whose type this parameter chooses (its value is a
  // component type), or "inner.name" for an inner composite's own type parameter. Empty: `targets`.
  std::vector<std::string> type_of;
  std::optional<std::string> default_value;
  std::string doc;
  SourceLocation where;
};

// The body shared by tasks and composites.
struct GraphDef {
  std::vector<ComponentDecl> components;
  std::vector<CompositeRef> composites;
  std::vector<ConnectionDecl> connections;
};

// A composite (a behavior is one): a graph of components with exported interfaces, which is
// itself a component of the kind its interfaces give (thesis §3.1.1).
struct CompositeDef : GraphDef {
  std::string name;
  std::string doc;
  std::string file;
  SourceLocation where;
  std::vector<ExportedInput> inputs;
  std::vector<ExportedOutput> outputs;
  std::vector<ExportedParam> params;
};

// <sequencer> (thesis §7.3): a state machine of a plugin, its states bound to the task's
// behaviors and its events to component signals (docs/task-xml.md#sequencer).
struct SignalRef {
  std::string component;  // a node or composite path, or "*" for any component
  std::string signal;
  std::string str() const { return component + ":" + signal; }
};

struct SequencerStateDecl {
  std::string name;
  std::vector<std::string> behaviors;  // ids or paths of components and composites of the task
  std::optional<double> timeout_s;
  SourceLocation where;
};

struct SequencerEventDecl {
  std::string name;
  std::vector<SignalRef> signals;
  SourceLocation where;
};

struct SequencerDecl {
  std::string name;
  std::string type;
  std::vector<ParamAssignment> params;
  std::vector<SequencerStateDecl> states;
  std::vector<SequencerEventDecl> events;
  SourceLocation where;
};

// <splice output="path.port" through="id"/> (docs/task-xml.md#splice): every consumer of a
// node's output reads the task-level component `through` instead, which reads the output. A
// fault injector or a probe goes into any connection, even inside behaviors, by XML alone.
struct SpliceDecl {
  Endpoint output;           // node path and output port, e.g. mission/approach/law.velocity
  std::string through;       // a task-level component id
  std::string in_port = "in";
  std::string out_port = "out";
  SourceLocation where;
};

// <set param="path.name" value="..."/> (docs/task-xml.md#extends-and-set): a parameter of a node or an
// exported parameter of a composite, by path, applied after every value the files give.
struct ParamSetDecl {
  std::string path;  // "sim", "mission/approach/law"
  std::string param;
  std::string value;
  SourceLocation where;
};

enum class ClockMode { wall, free, lockstep };
enum class ErrorPolicy { continue_run, stop_run };

struct TaskDef : GraphDef {
  std::string name;
  std::string file;
  SourceLocation where;
  std::vector<std::string> plugin_paths;  // resolved against the task file's folder
  ClockMode clock = ClockMode::wall;
  double period_s = 0.04;
  std::string clock_source;  // component id for lockstep
  SourceLocation clock_where;
  std::optional<std::uint64_t> cycles;
  std::optional<double> duration_s;
  unsigned threads = 1;
  ErrorPolicy on_error = ErrorPolicy::continue_run;
  double step_deadline_s = 1.0;  // a step that takes longer fails (the executor's watchdog)
  int realtime_priority = 0;     // SCHED_FIFO priority of the run's threads (1-99); 0: the normal scheduler
  std::optional<SequencerDecl> sequencer;  // at most one per task
  std::vector<SpliceDecl> splices;
  // <task extends="..."> (docs/task-xml.md#extends-and-set): the tasks this one extends, nearest first,
  // and the <set param> lines of all of them, the base's first.
  std::vector<std::string> extends;
  std::vector<ParamSetDecl> param_sets;
  // A behavior file checked alone (agarre validate behaviors/x.xml): the task is that one
  // behavior, and the inputs it exports may stay unconnected.
  bool open_inputs = false;
};

}  // namespace agarre

#include "agarre/host/xml_loader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace agarre {
namespace fs = std::filesystem;
using tinyxml2::XMLElement;

namespace {

// Reads one file tree (a task and the composites it includes), sharing parsed composites.
class Reader {
 public:
  explicit Reader(Diagnostics& diags) : diags_(diags) {}

  TaskDef task_from_text(const std::string& text, const std::string& path) {
    TaskDef task;
    task.file = path;
    tinyxml2::XMLDocument doc;
    const XMLElement* root = parse(doc, text, path);
    if (!root) return task;
    if (std::string_view(root->Name()) != "task") {
      diags_.error(at(path, root), "the root element is <" + std::string(root->Name()) + ">, a task file needs <task>",
                   root_hint(root->Name(), "task"));
      return task;
    }
    stack_.push_back({canonical(path), path});
    extending_.push_back({canonical(path), path});
    read_task(root, path, task);
    extending_.pop_back();
    stack_.pop_back();
    return task;
  }

  // A behavior file as a task of that one behavior, its inputs open (TaskDef::open_inputs).
  TaskDef task_of_behavior(const std::string& path) {
    TaskDef task;
    task.file = path;
    task.where = {path, 0};
    task.name = fs::path(path).stem().string();
    task.open_inputs = true;
    CompositeRef ref{task.name, fs::path(path).filename().string(), {}, task.where, nullptr};
    ref.def = composite_file(path, task.where);
    task.composites.push_back(std::move(ref));
    return task;
  }

  // The root element's name, or "" when the file cannot be read or parsed (the real read says why).
  std::string root_name(const std::string& path) {
    std::string text;
    tinyxml2::XMLDocument doc;
    if (!read_file(path, text) || doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return "";
    return doc.RootElement()->Name();
  }

  std::shared_ptr<const CompositeDef> composite_file(const std::string& path, const SourceLocation& included_at) {
    const std::string key = canonical(path);
    const auto first = std::find_if(stack_.begin(), stack_.end(), [&](const Including& f) { return f.key == key; });
    if (first != stack_.end()) {
      std::vector<std::string> chain;
      for (auto it = first; it != stack_.end(); ++it) chain.push_back(it->shown);
      chain.push_back(path);
      diags_.error(included_at, "composite file '" + path + "' includes itself (" + join(chain, " -> ") + ")");
      return nullptr;
    }
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    std::string text;
    if (!read_file(path, text)) {
      diags_.error(included_at, "cannot read composite file '" + path + "': " + last_io_error_);
      return nullptr;
    }
    tinyxml2::XMLDocument doc;
    const XMLElement* root = parse(doc, text, path);
    if (!root) return nullptr;
    const std::string_view rn = root->Name();
    if (rn != "composite" && rn != "behavior") {
      diags_.error(at(path, root), "the root element is <" + std::string(rn) + ">, a composite file needs <composite> or <behavior>",
                   root_hint(root->Name(), "composite"));
      return nullptr;
    }
    auto def = std::make_shared<CompositeDef>();
    def->file = path;
    def->where = at(path, root);
    stack_.push_back({key, path});
    read_composite(root, path, *def);
    stack_.pop_back();
    cache_[key] = def;
    return def;
  }

  bool read_file(const std::string& path, std::string& out) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      last_io_error_ = "it is a directory";
      return false;
    }
    // A device or a pipe (/dev/zero, /dev/stdin) would block or never end.
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
      last_io_error_ = "it is not a regular file";
      return false;
    }
    // Task files are small; a huge one is not a task (and /proc/kcore would never end).
    constexpr std::uintmax_t max_bytes = 16u << 20;
    if (const auto size = fs::file_size(path, ec); !ec && size > max_bytes) {
      last_io_error_ = "it is larger than 16 MiB";
      return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      last_io_error_ = fs::exists(path, ec) ? "permission denied" : "no such file";
      return false;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return true;
  }
  std::string last_io_error_;

 private:
  static std::string canonical(const std::string& path) {
    std::error_code ec;
    auto p = fs::weakly_canonical(path, ec);
    return ec ? path : p.string();
  }
  static SourceLocation at(const std::string& file, const XMLElement* e) { return {file, e ? e->GetLineNum() : 0}; }
  // "line 12" in the file being read, "base.xml:12" in another (a task it extends).
  static std::string place(const SourceLocation& first, const std::string& file) {
    return first.file == file ? "line " + std::to_string(first.line) : first.str();
  }
  static std::string root_hint(const char* got, const char* want) {
    return did_you_mean(got, {want}).empty() ? "" : "did you mean <" + std::string(want) + ">?";
  }

  // tinyxml2's error text is "Error=XML_ERROR_... ErrorID=n (0x..) Line number=n: XMLElement
  // name=x", which does not say what is wrong; this says it in words.
  static std::string parse_error_text(const tinyxml2::XMLDocument& doc) {
    using namespace tinyxml2;
    std::string element;
    if (const char* s = doc.ErrorStr()) {
      const std::string_view text = s;
      constexpr std::string_view key = "XMLElement name=";
      if (auto p = text.find(key); p != std::string_view::npos) element = "<" + std::string(text.substr(p + key.size())) + ">";
    }
    const std::string in = element.empty() ? "" : " in " + element;
    switch (doc.ErrorID()) {
      case XML_ERROR_MISMATCHED_ELEMENT:
        return (element.empty() ? "an element" : element) + " is not closed, or is closed by another element's end tag";
      case XML_ERROR_PARSING_ATTRIBUTE:
        return "bad attribute" + in + ": write each attribute once, as name=\"value\"";
      case XML_ERROR_PARSING_ELEMENT: return "cannot read an element" + in + " (a '<' in text is written &lt;)";
      case XML_ERROR_PARSING:
        return "cannot read the markup here (a '<' in text is written &lt;; element names start with a letter)";
      case XML_ERROR_PARSING_TEXT: return "cannot read the text" + in;
      case XML_ERROR_PARSING_CDATA: return "a CDATA section is not closed";
      case XML_ERROR_PARSING_COMMENT: return "a comment is not closed";
      case XML_ERROR_PARSING_DECLARATION: return "bad <?...?> declaration";
      case XML_ERROR_PARSING_UNKNOWN: return "a <!...> construct is not closed";
      case XML_ELEMENT_DEPTH_EXCEEDED: return "elements are nested more than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + " deep";
      default: return std::string("cannot parse the document (") + doc.ErrorName() + ")";
    }
  }

  const XMLElement* parse(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& path) {
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      if (doc.ErrorID() == tinyxml2::XML_ERROR_EMPTY_DOCUMENT) diags_.error({path, 0}, "the file is empty");
      else diags_.error({path, doc.ErrorLineNum()}, "malformed XML: " + parse_error_text(doc));
      return nullptr;
    }
    const XMLElement* root = doc.RootElement();
    if (!root) {
      diags_.error({path, 1}, "the file has no root element");
      return nullptr;
    }
    // tinyxml2 accepts several top-level elements; everything after the first would be ignored.
    if (const XMLElement* extra = root->NextSiblingElement())
      diags_.error(at(path, extra), "a second root element <" + std::string(extra->Name()) + ">: a file has one, here <" +
                                        root->Name() + "> at line " + std::to_string(root->GetLineNum()));
    return root;
  }

  // Reports attributes of `e` not in `allowed`.
  void check_attributes(const XMLElement* e, const std::string& file, std::initializer_list<const char*> allowed) {
    std::vector<std::string> names(allowed.begin(), allowed.end());
    for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
      if (std::find(names.begin(), names.end(), a->Name()) == names.end())
        diags_.error(at(file, e), "unknown attribute '" + std::string(a->Name()) + "' on <" + e->Name() + ">",
                     hint_or_list(a->Name(), names, "attributes"));
    }
  }
  static std::string hint_or_list(const std::string& word, const std::vector<std::string>& names, const char* what) {
    auto h = did_you_mean(word, names);
    return h.empty() ? std::string("valid ") + what + ": " + join(names) : h;
  }

  // A required attribute; reports its absence.
  std::optional<std::string> required(const XMLElement* e, const std::string& file, const char* name) {
    const char* v = e->Attribute(name);
    if (!v || !*v) {
      diags_.error(at(file, e), "<" + std::string(e->Name()) + "> needs a non-empty '" + name + "' attribute");
      return std::nullopt;
    }
    return std::string(v);
  }

  // tinyxml2's Query*Attribute reads with sscanf: "20ms" would be 20 and "1.5" would be 1.
  // Here the whole text must be the number.
  static std::optional<double> number(std::string_view text) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  }
  static std::optional<std::int64_t> whole_number(std::string_view text) {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return v;
  }

  static bool valid_id(std::string_view id) {
    if (id.empty()) return false;
    for (char c : id)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    return true;
  }

  std::optional<Endpoint> endpoint(const std::string& text, const SourceLocation& where, const char* attr) {
    const auto dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size() || text.find('.', dot + 1) != std::string::npos) {
      diags_.error(where, "'" + std::string(attr) + "' must be 'component.port', got '" + text + "'");
      return std::nullopt;
    }
    return Endpoint{text.substr(0, dot), text.substr(dot + 1)};
  }

  std::vector<Endpoint> endpoints(const std::string& text, const SourceLocation& where, const char* attr) {
    std::vector<Endpoint> out;
    std::istringstream is(text);
    std::string item;
    while (is >> item)
      if (auto ep = endpoint(item, where, attr)) out.push_back(*ep);
    return out;
  }

  std::vector<ParamAssignment> params_of(const XMLElement* e, const std::string& file) {
    std::vector<ParamAssignment> out;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string_view(c->Name()) != "param") {
        diags_.error(at(file, c), "unexpected <" + std::string(c->Name()) + "> inside <" + e->Name() + ">",
                     did_you_mean(c->Name(), {"param"}).empty() ? "only <param name=\"...\" value=\"...\"/> is allowed here"
                                                                  : "did you mean <param>?");
        continue;
      }
      check_attributes(c, file, {"name", "value"});
      auto name = required(c, file, "name");
      const char* value = c->Attribute("value");
      if (!value) {
        diags_.error(at(file, c), "<param> needs a 'value' attribute");
        continue;
      }
      if (!name) continue;
      for (const auto& p : out)
        if (p.name == *name)
          diags_.error(at(file, c), "parameter '" + *name + "' is set twice (first at line " + std::to_string(p.where.line) + ")");
      out.push_back({*name, value, at(file, c)});
    }
    return out;
  }

  // Reads a graph element (component, composite, connect) into `g`; false if `e` is not one.
  bool read_graph_element(const XMLElement* e, const std::string& file, GraphDef& g, std::map<std::string, SourceLocation>& ids) {
    const std::string_view name = e->Name();
    const auto claim_id = [&](const std::string& id) {
      if (!valid_id(id)) {
        diags_.error(at(file, e), "invalid id '" + id + "': use letters, digits, '_' and '-' only");
        return false;
      }
      if (auto it = ids.find(id); it != ids.end()) {
        diags_.error(at(file, e), "duplicate id '" + id + "' (first used at " + place(it->second, file) + ")");
        return false;
      }
      ids[id] = at(file, e);
      return true;
    };
    if (name == "component") {
      check_attributes(e, file, {"id", "type"});
      auto id = required(e, file, "id");
      auto type = required(e, file, "type");
      auto params = params_of(e, file);
      if (id && type && claim_id(*id)) g.components.push_back({*id, *type, std::move(params), at(file, e), at(file, e)});
      return true;
    }
    if (name == "composite" || name == "behavior") {
      check_attributes(e, file, {"id", "file"});
      auto id = required(e, file, "id");
      auto rel = required(e, file, "file");
      auto params = params_of(e, file);
      if (!id || !rel || !claim_id(*id)) return true;
      const fs::path resolved = fs::path(file).parent_path() / *rel;
      CompositeRef ref{*id, *rel, std::move(params), at(file, e), nullptr};
      ref.def = composite_file(resolved.lexically_normal().string(), ref.where);
      g.composites.push_back(std::move(ref));
      return true;
    }
    if (name == "connect") {
      check_attributes(e, file, {"from", "to", "delay"});
      auto from = required(e, file, "from");
      auto to = required(e, file, "to");
      const auto where = at(file, e);
      unsigned delay = 0;
      if (const char* d = e->Attribute("delay")) {
        const std::string_view s = d;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), delay);
        if (ec != std::errc() || end != s.data() + s.size() || delay > 1000) {
          diags_.error(where, "delay must be a whole number of cycles from 0 to 1000, got '" + std::string(s) + "'");
          delay = 0;
        }
      }
      if (!from || !to) return true;
      auto f = endpoint(*from, where, "from");
      auto t = endpoint(*to, where, "to");
      if (f && t) g.connections.push_back({*f, *t, delay, where});
      return true;
    }
    return false;
  }

  void read_task(const XMLElement* root, const std::string& file, TaskDef& task) {
    check_attributes(root, file, {"name", "doc", "extends"});
    std::map<std::string, SourceLocation> ids;
    if (const char* base = root->Attribute("extends")) {
      read_base(root, file, base, task);
      for (const auto& c : task.components) ids.emplace(c.id, c.where);
      for (const auto& c : task.composites) ids.emplace(c.id, c.where);
    }
    task.file = file;
    task.where = at(file, root);
    task.name = root->Attribute("name") ? root->Attribute("name") : fs::path(file).stem().string();
    // The name is a folder name (${out} is out/<name> without --out): no path may hide in it.
    if (root->Attribute("name") && !valid_id(task.name))
      diags_.error(task.where, "invalid task name '" + task.name + "': it names the output folder out/<name>; use letters, digits, '_' and '-' only");
    std::map<std::string, int> settings_seen;  // <clock>, <run>, <executor>: line of each
    const fs::path dir = fs::path(file).parent_path();
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view n = e->Name();
      if (read_graph_element(e, file, task, ids)) continue;
      if (n == "clock" || n == "run" || n == "executor") {
        // A second one would silently replace the first.
        if (auto [it, fresh] = settings_seen.emplace(std::string(n), e->GetLineNum()); !fresh) {
          diags_.error(at(file, e), "<" + std::string(n) + "> is given twice (first at line " + std::to_string(it->second) + ")");
          continue;
        }
      }
      if (n == "plugins") {
        check_attributes(e, file, {"path"});
        if (auto p = required(e, file, "path")) task.plugin_paths.push_back((dir / *p).lexically_normal().string());
      } else if (n == "clock") {
        check_attributes(e, file, {"mode", "period", "source"});
        task.clock_where = at(file, e);
        const std::string mode = e->Attribute("mode") ? e->Attribute("mode") : "wall";
        if (mode == "wall") task.clock = ClockMode::wall;
        else if (mode == "free") task.clock = ClockMode::free;
        else if (mode == "lockstep") task.clock = ClockMode::lockstep;
        else diags_.error(task.clock_where, "unknown clock mode '" + mode + "'", hint_or_list(mode, {"wall", "free", "lockstep"}, "modes"));
        if (const char* p = e->Attribute("period")) {
          if (const auto v = number(p); v && *v > 0 && *v <= 3600) task.period_s = *v;
          else diags_.error(task.clock_where, "clock period must be a number of seconds in (0, 3600], got '" + std::string(p) + "'");
        }
        if (const char* s = e->Attribute("source")) task.clock_source = s;
        if (task.clock == ClockMode::lockstep && task.clock_source.empty())
          diags_.error(task.clock_where, "a lockstep clock needs a 'source' attribute naming the component that provides simulated time");
      } else if (n == "run") {
        check_attributes(e, file, {"cycles", "duration"});
        if (const char* c = e->Attribute("cycles")) {
          if (const auto v = whole_number(c); v && *v >= 0) task.cycles = static_cast<std::uint64_t>(*v);
          else diags_.error(at(file, e), "cycles must be a whole number >= 0, got '" + std::string(c) + "'");
        }
        if (const char* d = e->Attribute("duration")) {
          if (const auto v = number(d); v && *v > 0) task.duration_s = *v;
          else diags_.error(at(file, e), "duration must be a positive number of seconds, got '" + std::string(d) + "'");
        }
      } else if (n == "executor") {
        check_attributes(e, file, {"threads", "on_error", "step_deadline", "realtime_priority"});
        if (const char* p = e->Attribute("realtime_priority")) {
          if (const auto v = whole_number(p); v && *v >= 0 && *v <= 99) task.realtime_priority = static_cast<int>(*v);
          else diags_.error(at(file, e), "realtime_priority must be a whole number from 0 (the normal scheduler) to 99, got '" + std::string(p) + "'");
        }
        if (const char* d = e->Attribute("step_deadline")) {
          if (const auto v = number(d); v && *v >= 0 && *v <= 3600) task.step_deadline_s = *v;
          else diags_.error(at(file, e), "step_deadline must be a number of seconds from 0 (none) to 3600, got '" + std::string(d) + "'");
        }
        if (const char* t = e->Attribute("threads")) {
          if (const auto v = whole_number(t); v && *v >= 1 && *v <= 64) task.threads = static_cast<unsigned>(*v);
          else diags_.error(at(file, e), "threads must be a whole number from 1 to 64, got '" + std::string(t) + "'");
        }
        if (const char* p = e->Attribute("on_error")) {
          const std::string_view s = p;
          if (s == "continue") task.on_error = ErrorPolicy::continue_run;
          else if (s == "stop") task.on_error = ErrorPolicy::stop_run;
          else diags_.error(at(file, e), "on_error must be 'continue' or 'stop', got '" + std::string(s) + "'");
        }
      } else if (n == "splice") {
        check_attributes(e, file, {"output", "through", "in", "out"});
        auto output = required(e, file, "output");
        auto through = required(e, file, "through");
        if (!output || !through) continue;
        const auto where = at(file, e);
        if (auto ep = endpoint(*output, where, "output")) {
          SpliceDecl sp{*ep, *through, "in", "out", where};
          if (const char* in = e->Attribute("in")) sp.in_port = in;
          if (const char* out = e->Attribute("out")) sp.out_port = out;
          task.splices.push_back(std::move(sp));
        }
      } else if (n == "sequencer") {
        if (task.sequencer) {
          diags_.error(at(file, e), "<sequencer> is given twice (first at " + place(task.sequencer->where, file) +
                                        "): a task has at most one sequencer");
          continue;
        }
        task.sequencer = read_sequencer(e, file);
      } else if (n == "set") {
        read_set(e, file, task);
      } else {
        // A near miss of <sequencer> gets its hint; the list stays the graph and settings elements
        // (tests/xml/cases/unknown_element.xml pins its text).
        const std::vector<std::string> listed{"plugins", "clock", "run", "executor", "component", "composite", "connect", "splice"};
        std::string hint = did_you_mean(std::string(n), {"sequencer", "set"});
        if (hint.empty()) hint = hint_or_list(std::string(n), listed, "elements");
        diags_.error(at(file, e), "unknown element <" + std::string(n) + "> in a task", hint);
      }
    }
  }

  // <task extends="base.xml">: reads the base task (and the ones it extends) into `task`, which
  // this file then changes. The path is relative to this file; chains are bounded and acyclic.
  void read_base(const XMLElement* root, const std::string& file, const std::string& rel, TaskDef& task) {
    const auto where = at(file, root);
    if (rel.empty()) {
      diags_.error(where, "'extends' names no file", "extends=\"task.xml\", relative to this file");
      return;
    }
    const std::string path = (fs::path(file).parent_path() / rel).lexically_normal().string();
    const std::string key = canonical(path);
    const auto chain = [&] {
      std::vector<std::string> names;
      for (const auto& f : extending_) names.push_back(f.shown);
      names.push_back(path);
      return join(names, " -> ");
    };
    if (std::any_of(extending_.begin(), extending_.end(), [&](const Including& f) { return f.key == key; })) {
      diags_.error(where, "task '" + path + "' extends itself (" + chain() + ")");
      return;
    }
    if (extending_.size() > kMaxExtendsDepth) {
      diags_.error(where, "tasks extend each other more than " + std::to_string(kMaxExtendsDepth) + " deep (" + chain() + ")",
                   "extend the task that has what you need directly");
      return;
    }
    std::string text;
    if (!read_file(path, text)) {
      diags_.error(where, "cannot read the task it extends, '" + path + "': " + last_io_error_);
      return;
    }
    tinyxml2::XMLDocument doc;
    const XMLElement* base = parse(doc, text, path);
    if (!base) return;
    if (std::string_view(base->Name()) != "task") {
      diags_.error(where, "'" + path + "' is not a task (its root element is <" + base->Name() + ">): a task extends a task",
                   "include a behavior with <behavior id=\"...\" file=\"" + rel + "\"/>");
      return;
    }
    extending_.push_back({key, path});
    read_task(base, path, task);
    extending_.pop_back();
    task.extends.insert(task.extends.begin(), path);
  }

  // <set param="path.name" value="..."/>, <set component="path" type="..."/> or
  // <set behavior="path" file="..."/> (docs/task-xml.md#extends-and-set). Types and files change the
  // declarations here; parameters apply after flattening, over every value the files give.
  void read_set(const XMLElement* e, const std::string& file, TaskDef& task) {
    check_attributes(e, file, {"param", "value", "component", "type", "behavior", "composite", "file", "state", "timeout_s"});
    const auto where = at(file, e);
    struct Form {
      const char* target;
      const char* with;
    };
    static constexpr Form forms[] = {
        {"param", "value"}, {"component", "type"}, {"behavior", "file"}, {"composite", "file"}, {"state", "timeout_s"}};
    const Form* form = nullptr;
    int targets = 0;
    for (const auto& f : forms)
      if (e->Attribute(f.target)) form = &f, ++targets;
    const std::string usage =
        "<set param=\"path.name\" value=\"...\"/>, <set component=\"path\" type=\"...\"/>, <set behavior=\"path\" file=\"...\"/> "
        "or <set state=\"name\" timeout_s=\"...\"/>";
    if (targets != 1) {
      diags_.error(where, targets == 0 ? "<set> names nothing to change" : "<set> names more than one thing to change", usage);
      return;
    }
    for (const auto& f : forms)
      if (e->Attribute(f.with) && std::string_view(f.with) != form->with)
        diags_.error(where, "'" + std::string(f.with) + "' does not go with '" + form->target + "' in a <set>", usage);
    const char* with = e->Attribute(form->with);
    if (!with) {
      diags_.error(where, "<set " + std::string(form->target) + "> needs a '" + form->with + "' attribute", usage);
      return;
    }
    const std::string target = e->Attribute(form->target);
    if (std::string_view(form->target) == "param") {
      const auto dot = target.rfind('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == target.size()) {
        diags_.error(where, "'param' must be 'path.parameter', got '" + target + "'", "for example sim.scene or mission/approach/law.gain");
        return;
      }
      const std::string path = target.substr(0, dot), name = target.substr(dot + 1);
      if (sets_sequencer(task, path)) {
        auto& params = task.sequencer->params;
        auto p = std::find_if(params.begin(), params.end(), [&](const ParamAssignment& a) { return a.name == name; });
        if (p != params.end()) *p = {name, with, where};
        else params.push_back({name, with, where});
        return;
      }
      task.param_sets.push_back({path, name, with, where});
      return;
    }
    if (!*with) {
      diags_.error(where, "<set " + std::string(form->target) + "> needs a non-empty '" + form->with + "' attribute");
      return;
    }
    if (std::string_view(form->target) == "state") {
      set_state_timeout(task, target, with, where);
      return;
    }
    const Declaration found = declaration(task, target, where);
    if (std::string_view(form->target) == "component") {
      if (found.composite)
        diags_.error(where, "'" + target + "' is a behavior, not a component", "choose its file with <set behavior=\"" + target + "\" file=\"...\"/>");
      if (!found.component) return;
      found.component->type = with;
      found.component->type_where = where;
      return;
    }
    if (found.component)
      diags_.error(where, "'" + target + "' is a component, not a behavior", "choose its type with <set component=\"" + target + "\" type=\"...\"/>");
    if (!found.composite) return;
    found.composite->file = with;
    found.composite->def = composite_file((fs::path(file).parent_path() / with).lexically_normal().string(), where);
  }

  // <set state="grasp_approach" timeout_s="60"/>: a state of the task's sequencer, bound already.
  void set_state_timeout(TaskDef& task, const std::string& state, const std::string& value, const SourceLocation& where) {
    if (!task.sequencer) {
      diags_.error(where, "<set state>: the task has no <sequencer>");
      return;
    }
    auto& states = task.sequencer->states;
    auto st = std::find_if(states.begin(), states.end(), [&](const SequencerStateDecl& d) { return d.name == state; });
    if (st == states.end()) {
      std::vector<std::string> names;
      for (const auto& d : states) names.push_back(d.name);
      diags_.error(where, "<set state>: the sequencer binds no state '" + state + "'", hint_or_list(state, names, "states"));
      return;
    }
    const auto v = number(value);
    if (!v || *v <= 0) {
      diags_.error(where, "timeout_s must be a positive number of seconds, got '" + value + "'");
      return;
    }
    st->timeout_s = *v;
  }

  // "sequencer.max_retries": the sequencer's name, unless a component or behavior has it too.
  static bool sets_sequencer(const TaskDef& task, const std::string& path) {
    if (!task.sequencer || task.sequencer->name != path) return false;
    const auto named = [&](const auto& d) { return d.id == path; };
    return std::none_of(task.components.begin(), task.components.end(), named) &&
           std::none_of(task.composites.begin(), task.composites.end(), named);
  }

  struct Declaration {
    ComponentDecl* component = nullptr;
    CompositeRef* composite = nullptr;
  };
  // The declaration `path` names ("mission/approach/tracker": tracker, in the behavior approach,
  // in the behavior mission of the task), or an error at `where` with did-you-mean. Each behavior
  // on the way is copied, so that the change is this use's only, not every user's of the file.
  Declaration declaration(GraphDef& task, const std::string& path, const SourceLocation& where) {
    GraphDef* graph = &task;
    std::string inside = "the task";
    std::string walked;
    for (std::size_t begin = 0;;) {
      const auto slash = path.find('/', begin);
      const std::string id = path.substr(begin, slash == std::string::npos ? std::string::npos : slash - begin);
      const bool last = slash == std::string::npos;
      auto c = std::find_if(graph->components.begin(), graph->components.end(), [&](const ComponentDecl& d) { return d.id == id; });
      auto b = std::find_if(graph->composites.begin(), graph->composites.end(), [&](const CompositeRef& r) { return r.id == id; });
      if (c == graph->components.end() && b == graph->composites.end()) {
        std::vector<std::string> ids;
        for (const auto& d : graph->components) ids.push_back(d.id);
        for (const auto& r : graph->composites) ids.push_back(r.id);
        std::string hint = did_you_mean(id, ids);
        if (hint.empty()) hint = ids.empty() ? "there is nothing there" : "there: " + join(ids);
        diags_.error(where, "<set>: no component or behavior '" + id + "' in " + inside, hint);
        return {};
      }
      if (last) return c != graph->components.end() ? Declaration{&*c, nullptr} : Declaration{nullptr, &*b};
      if (c != graph->components.end()) {
        diags_.error(where, "<set>: '" + (walked.empty() ? id : walked + "/" + id) + "' is a component: nothing is inside it");
        return {};
      }
      if (!b->def) return {};  // its file could not be read: reported where it is included
      auto copy = std::make_shared<CompositeDef>(*b->def);
      graph = copy.get();
      b->def = std::move(copy);
      walked = walked.empty() ? id : walked + "/" + id;
      inside = "behavior '" + walked + "' (" + b->file + ")";
      begin = slash + 1;
    }
  }

  // <sequencer name type> with <param>, <state name behaviors timeout_s>, <event name signal>.
  // Names are checked against the machine and the task later (sequencing.cpp); here the syntax.
  SequencerDecl read_sequencer(const XMLElement* e, const std::string& file) {
    SequencerDecl seq;
    seq.where = at(file, e);
    check_attributes(e, file, {"name", "type"});
    seq.name = e->Attribute("name") ? e->Attribute("name") : "sequencer";
    if (!valid_id(seq.name)) diags_.error(seq.where, "invalid sequencer name '" + seq.name + "': use letters, digits, '_' and '-' only");
    if (auto type = required(e, file, "type")) seq.type = *type;
    std::map<std::string, int> states_seen, events_seen;
    const auto once = [&](std::map<std::string, int>& seen, const XMLElement* c, const std::string& what, const std::string& name) {
      if (auto [it, fresh] = seen.emplace(name, c->GetLineNum()); !fresh) {
        diags_.error(at(file, c), what + " '" + name + "' is bound twice (first at line " + std::to_string(it->second) + ")");
        return false;
      }
      return true;
    };
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view n = c->Name();
      const auto where = at(file, c);
      if (n == "param") {
        check_attributes(c, file, {"name", "value"});
        auto name = required(c, file, "name");
        const char* value = c->Attribute("value");
        if (!value) {
          diags_.error(where, "<param> needs a 'value' attribute");
          continue;
        }
        if (!name) continue;
        for (const auto& p : seq.params)
          if (p.name == *name)
            diags_.error(where, "parameter '" + *name + "' is set twice (first at line " + std::to_string(p.where.line) + ")");
        seq.params.push_back({*name, value, where});
      } else if (n == "state") {
        check_attributes(c, file, {"name", "behaviors", "timeout_s"});
        auto name = required(c, file, "name");
        if (!name || !once(states_seen, c, "state", *name)) continue;
        SequencerStateDecl st{*name, {}, std::nullopt, where};
        std::istringstream is(c->Attribute("behaviors") ? c->Attribute("behaviors") : "");
        for (std::string b; is >> b;) st.behaviors.push_back(b);
        if (const char* t = c->Attribute("timeout_s")) {
          if (const auto v = number(t); v && *v > 0) st.timeout_s = *v;
          else diags_.error(where, "timeout_s must be a positive number of seconds, got '" + std::string(t) + "'");
        }
        seq.states.push_back(std::move(st));
      } else if (n == "event") {
        check_attributes(c, file, {"name", "signal"});
        auto name = required(c, file, "name");
        auto signal = required(c, file, "signal");
        if (!name || !signal || !once(events_seen, c, "event", *name)) continue;
        SequencerEventDecl ev{*name, {}, where};
        std::istringstream is(*signal);
        for (std::string ref; is >> ref;) {
          const auto colon = ref.rfind(':');
          if (colon == std::string::npos || colon == 0 || colon + 1 == ref.size()) {
            diags_.error(where, "'signal' must be 'component:signal' (or '*:signal' for any component), got '" + ref + "'");
            continue;
          }
          ev.signals.push_back({ref.substr(0, colon), ref.substr(colon + 1)});
        }
        seq.events.push_back(std::move(ev));
      } else {
        diags_.error(where, "unknown element <" + std::string(n) + "> in a <sequencer>",
                     hint_or_list(std::string(n), {"param", "state", "event"}, "elements"));
      }
    }
    return seq;
  }

  void read_composite(const XMLElement* root, const std::string& file, CompositeDef& def) {
    check_attributes(root, file, {"name", "doc"});
    def.name = root->Attribute("name") ? root->Attribute("name") : fs::path(file).stem().string();
    def.doc = root->Attribute("doc") ? root->Attribute("doc") : "";
    std::map<std::string, SourceLocation> ids;
    std::map<std::string, int> exported;
    const auto claim_export = [&](const XMLElement* e, const std::string& kind, const std::string& n) {
      auto key = kind + ":" + n;
      if (auto it = exported.find(key); it != exported.end()) {
        diags_.error(at(file, e), "composite " + kind + " '" + n + "' is declared twice (first at line " + std::to_string(it->second) + ")");
        return false;
      }
      exported[key] = e->GetLineNum();
      return true;
    };
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view n = e->Name();
      if (read_graph_element(e, file, def, ids)) continue;
      const auto where = at(file, e);
      const std::string doc = e->Attribute("doc") ? e->Attribute("doc") : "";
      if (n == "input") {
        check_attributes(e, file, {"name", "to", "doc"});
        auto name = required(e, file, "name");
        auto to = required(e, file, "to");
        if (name && to && claim_export(e, "input", *name)) def.inputs.push_back({*name, endpoints(*to, where, "to"), doc, where});
      } else if (n == "output") {
        check_attributes(e, file, {"name", "from", "doc"});
        auto name = required(e, file, "name");
        auto from = required(e, file, "from");
        if (!name || !from || !claim_export(e, "output", *name)) continue;
        if (auto ep = endpoint(*from, where, "from")) def.outputs.push_back({*name, *ep, doc, where});
      } else if (n == "param") {
        check_attributes(e, file, {"name", "to", "type_of", "default", "doc"});
        auto name = required(e, file, "name");
        const char* type_of = e->Attribute("type_of");
        if (type_of && e->Attribute("to")) {
          diags_.error(where, "<param> has both 'to' and 'type_of'",
                       "'to' names the parameters it sets, 'type_of' the components whose type it chooses: give one");
          continue;
        }
        auto to = type_of ? std::optional<std::string>("") : required(e, file, "to");
        if (!name || !to || !claim_export(e, "parameter", *name)) continue;
        ExportedParam p{*name, type_of ? std::vector<Endpoint>{} : endpoints(*to, where, "to"), {}, std::nullopt, doc, where};
        std::istringstream chosen(type_of ? type_of : "");
        for (std::string id; chosen >> id;) p.type_of.push_back(id);
        if (type_of && p.type_of.empty()) diags_.error(where, "'type_of' names no component");
        if (const char* d = e->Attribute("default")) p.default_value = d;
        def.params.push_back(std::move(p));
      } else {
        diags_.error(where, "unknown element <" + std::string(n) + "> in a composite",
                     hint_or_list(std::string(n), {"input", "output", "param", "component", "composite", "connect"}, "elements"));
      }
    }
  }

  Diagnostics& diags_;
  struct Including {
    std::string key;    // canonical path, to recognise a file however it is named
    std::string shown;  // as named in messages
  };
  std::vector<Including> stack_;
  std::vector<Including> extending_;  // the task files being read, the extending one first
  std::map<std::string, std::shared_ptr<const CompositeDef>> cache_;
};

}  // namespace

TaskDef load_task_text(const std::string& text, const std::string& path, Diagnostics& diags) {
  Reader r(diags);
  return r.task_from_text(text, path);
}

TaskDef load_task_file(const std::string& path, Diagnostics& diags) {
  Reader r(diags);
  std::string text;
  if (!r.read_file(path, text)) {
    diags.error({path, 0}, "cannot read task file: " + r.last_io_error_);
    TaskDef t;
    t.file = path;
    return t;
  }
  return r.task_from_text(text, path);
}

TaskDef load_task_or_behavior_file(const std::string& path, Diagnostics& diags) {
  Reader r(diags);
  const std::string root = r.root_name(path);
  if (root == "behavior" || root == "composite") return r.task_of_behavior(path);
  return load_task_file(path, diags);
}

std::shared_ptr<const CompositeDef> load_composite_file(const std::string& path, Diagnostics& diags) {
  Reader r(diags);
  return r.composite_file(path, {path, 0});
}

}  // namespace agarre

// The executor: order, delayed feedback, parallel levels, signals, failures, clocks, replacement.
#include <catch2/catch.hpp>

#include "agarre/host/executor.hpp"
#include "test_components.hpp"
#include "test_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {
std::unique_ptr<Task> assemble(std::vector<TaskNode> nodes, std::vector<FlatEdge> edges, unsigned threads = 1) {
  Diagnostics d;
  TaskSettings s;
  s.clock = ClockMode::free;
  s.period_s = 0.1;
  s.threads = threads;
  auto t = Task::assemble(std::move(nodes), std::move(edges), s, d);
  INFO(d.str());
  REQUIRE(t);
  return t;
}
}  // namespace

TEST_CASE("components step in topological order, ties in declaration order", "[executor]") {
  std::vector<std::string> trace;
  std::vector<TaskNode> nodes;
  nodes.push_back(node("late", make_local_component<Adder>(&trace, "late")));     // 0: fed by 2
  nodes.push_back(node("source", make_local_component<CycleCounter>()));         // 1
  nodes.push_back(node("early", make_local_component<Adder>(&trace, "early")));  // 2: fed by 1
  nodes.push_back(node("side", make_local_component<Adder>(&trace, "side")));    // 3: fed by 1
  auto task = assemble(std::move(nodes), {edge(2, "out", 0, "a"), edge(1, "out", 2, "a"), edge(1, "out", 3, "a")});
  CHECK(task->order() == std::vector<std::size_t>{1, 2, 0, 3});
  REQUIRE(task->levels().size() == 3);
  CHECK(task->levels()[1] == std::vector<std::size_t>{2, 3});
  Executor ex(*task);
  REQUIRE(ex.start());
  ex.step_cycle(0.0);
  CHECK(trace == std::vector<std::string>{"early", "late", "side"});
}

TEST_CASE("a delayed feedback connection closes a loop one cycle late", "[executor]") {
  // acc.out = source + acc.out(previous cycle): running sum of cycle numbers.
  std::vector<TaskNode> nodes;
  nodes.push_back(node("source", make_local_component<CycleCounter>()));
  nodes.push_back(node("acc", make_local_component<Adder>()));
  nodes.push_back(node("sink", make_local_component<Sink>()));
  auto task = assemble(std::move(nodes), {edge(0, "out", 1, "a"), edge(1, "out", 1, "b", 1), edge(1, "out", 2, "in")});
  Executor ex(*task);
  REQUIRE(ex.start());
  for (int i = 0; i < 5; ++i) ex.step_cycle(i * 0.1);
  const auto& sink = static_cast<Sink&>(*task->nodes()[2].component);
  CHECK(sink.values == std::vector<double>{0, 1, 3, 6, 10});
}

TEST_CASE("a loop without delay is refused and named", "[executor]") {
  std::vector<TaskNode> nodes;
  nodes.push_back(node("x", make_local_component<Adder>()));
  nodes.push_back(node("y", make_local_component<Adder>()));
  Diagnostics d;
  auto task = Task::assemble(std::move(nodes), {edge(0, "out", 1, "a"), edge(1, "out", 0, "a")}, TaskSettings{}, d);
  CHECK_FALSE(task);
  REQUIRE(d.error_count() == 1);
  CHECK(d.all()[0].message == "cycle without delay: x.out -> y.out -> x (connections at test, test)");
}

TEST_CASE("outputs not written in a cycle are absent downstream, never stale", "[executor]") {
  std::vector<TaskNode> nodes;
  nodes.push_back(node("source", make_local_component<CycleCounter>(3)));  // gap on cycles 2, 5
  nodes.push_back(node("sink", make_local_component<Sink>()));
  auto task = assemble(std::move(nodes), {edge(0, "out", 1, "in")});
  Executor ex(*task);
  REQUIRE(ex.start());
  for (int i = 0; i < 6; ++i) ex.step_cycle(i * 0.1);
  const auto& sink = static_cast<Sink&>(*task->nodes()[1].component);
  CHECK(sink.values == std::vector<double>{0, 1, -1, 3, 4, -1});
  CHECK(sink.stamps[3] == Stamp{4, 0.4});
}

TEST_CASE("parallel levels give the same results as sequential execution", "[executor]") {
  const auto run = [](unsigned threads) {
    std::vector<TaskNode> nodes;
    nodes.push_back(node("left_src", make_local_component<CycleCounter>()));
    nodes.push_back(node("right_src", make_local_component<CycleCounter>(4)));
    std::vector<FlatEdge> edges;
    for (int k = 0; k < 6; ++k) {  // two independent chains of adders with feedback
      nodes.push_back(node("l" + std::to_string(k), make_local_component<Adder>()));
      nodes.push_back(node("r" + std::to_string(k), make_local_component<Adder>()));
      const std::size_t l = nodes.size() - 2, r = nodes.size() - 1;
      edges.push_back(edge(k == 0 ? 0 : l - 2, "out", l, "a"));
      edges.push_back(edge(k == 0 ? 1 : r - 2, "out", r, "a"));
      edges.push_back(edge(l, "out", r, "b", 1));  // crossing feedback, delayed
    }
    nodes.push_back(node("sink", make_local_component<Sink>()));
    edges.push_back(edge(nodes.size() - 2, "out", nodes.size() - 1, "in"));
    auto task = assemble(std::move(nodes), std::move(edges), threads);
    Executor ex(*task);
    REQUIRE(ex.start());
    for (int i = 0; i < 40; ++i) ex.step_cycle(i * 0.1);
    return static_cast<Sink&>(*task->nodes().back().component).values;
  };
  const auto sequential = run(1);
  CHECK(sequential.size() == 40);
  CHECK(run(2) == sequential);
  CHECK(run(3) == sequential);
}

TEST_CASE("a throwing step is reported with a failed signal and outputs cleared", "[executor]") {
  std::vector<TaskNode> nodes;
  nodes.push_back(node("driver", make_local_component<Thrower>(1)));
  nodes.push_back(node("sink", make_local_component<Sink>()));
  auto task = assemble(std::move(nodes), {edge(0, "out", 1, "in")});
  Executor ex(*task);
  REQUIRE(ex.start());
  for (int i = 0; i < 3; ++i) ex.step_cycle(i * 0.1);
  const auto& sink = static_cast<Sink&>(*task->nodes()[1].component);
  CHECK(sink.values == std::vector<double>{1, -1, 1});
  REQUIRE(ex.failures().size() == 1);
  CHECK(ex.failures()[0].component == "driver");
  CHECK(ex.failures()[0].cycle == 1);
  CHECK(ex.failures()[0].what == "sensor unplugged");
}

TEST_CASE("on_error=stop ends the run at the first failure; continue keeps going", "[executor]") {
  for (auto policy : {ErrorPolicy::stop_run, ErrorPolicy::continue_run}) {
    std::vector<TaskNode> nodes;
    nodes.push_back(node("driver", make_local_component<Thrower>(2)));
    Diagnostics d;
    TaskSettings s;
    s.clock = ClockMode::free;
    s.cycles = 10;
    s.on_error = policy;
    auto task = Task::assemble(std::move(nodes), {}, s, d);
    REQUIRE(task);
    Executor ex(*task);
    std::vector<Signal> seen;
    ex.on_signal([&](const Signal& sig) { seen.push_back(sig); });
    const RunResult r = ex.run();
    REQUIRE(seen.size() == 1);
    CHECK(seen[0].name == "failed");
    CHECK(seen[0].detail == "sensor unplugged");
    CHECK(seen[0].cycle == 2);
    if (policy == ErrorPolicy::stop_run) {
      CHECK(r.cycles == 3);
      CHECK(r.stop_reason == "failure in driver: sensor unplugged");
    } else {
      CHECK(r.cycles == 10);
      CHECK(r.stop_reason == "cycles");
    }
    CHECK_FALSE(r.ok());
  }
}

TEST_CASE("a lockstep clock takes task time from the simulator component", "[executor]") {
  std::vector<TaskNode> nodes;
  nodes.push_back(node("sim", make_local_component<SimClock>(0.004)));
  nodes.push_back(node("sink", make_local_component<Sink>()));
  Diagnostics d;
  TaskSettings s;
  s.clock = ClockMode::lockstep;
  s.clock_source = 0;
  s.duration_s = 0.02;
  auto task = Task::assemble(std::move(nodes), {edge(0, "time", 1, "in")}, s, d);
  REQUIRE(task);
  Executor ex(*task);
  const RunResult r = ex.run();
  CHECK(r.stop_reason == "duration");
  const auto& sink = static_cast<Sink&>(*task->nodes()[1].component);
  REQUIRE(sink.values.size() == 5);
  CHECK(sink.values[4] == Approx(0.016));
  CHECK(r.time_s == Approx(0.02));
}

TEST_CASE("the demo task's done signal ends a run", "[executor]") {
  auto l = load_text(R"(<task name="t">
    <clock mode="free" period="0.01"/>
    <run cycles="1000"/>
    <component id="src" type="demo.ramp"><param name="slope" value="1"/></component>
    <component id="mon" type="demo.monitor">
      <param name="target" value="0.5"/><param name="tolerance" value="0.001"/><param name="done_after" value="1"/>
    </component>
    <connect from="src.value" to="mon.value"/>
  </task>)");
  INFO(l.errors());
  REQUIRE(l.task);
  Executor ex(*l.task);
  const RunResult r = ex.run();
  CHECK(r.cycles == 51);
  CHECK(r.stop_reason == "done signal from mon");
  REQUIRE(r.signals.size() == 2);
  CHECK(r.signals[0].name == "converged");
  CHECK(r.signals[1].name == "done");
  CHECK(r.signals[1].detail == "converged for 1 cycles");
}

TEST_CASE("replacing a component between cycles keeps connections and hands state over", "[executor]") {
  auto l = load_text(R"(<task name="t">
    <clock mode="free" period="0.1"/>
    <component id="src" type="demo.ramp"><param name="slope" value="10"/></component>
    <component id="lp" type="demo.lowpass"><param name="alpha" value="0.5"/></component>
    <component id="g" type="demo.gain"/>
    <connect from="src.value" to="lp.in"/>
    <connect from="lp.out" to="g.in"/>
    <connect from="lp.out" to="lp.in" delay="1"/>
  </task>)");
  // lp.in connected twice: the loader must refuse that.
  CHECK_FALSE(l.task);
  CHECK_THAT(l.errors(), Catch::Contains("input 'in' of component 'lp' (demo.lowpass) is already connected at inline.xml:6"));

  auto ok = load_text(R"(<task name="t">
    <clock mode="free" period="0.1"/>
    <component id="src" type="demo.ramp"><param name="slope" value="10"/></component>
    <component id="lp" type="demo.lowpass"><param name="alpha" value="0.5"/></component>
    <component id="g" type="demo.gain"/>
    <connect from="src.value" to="lp.in"/>
    <connect from="lp.out" to="g.in"/>
  </task>)");
  INFO(ok.errors());
  REQUIRE(ok.task);
  Executor ex(*ok.task);
  REQUIRE(ex.start());
  for (int i = 0; i < 3; ++i) ex.step_cycle(i * 0.1);  // lp: 0, 0.5, 1.25
  const std::size_t lp = ok.task->find("lp");
  std::string err;
  auto fresh = ok.host->create("demo.lowpass", err);
  REQUIRE(fresh);
  REQUIRE_FALSE(ex.replace(lp, std::move(fresh)));
  ex.step_cycle(0.3);  // 1.25 + 0.5 * (3 - 1.25) with the carried-over alpha and state
  const auto* g = ok.task->nodes()[ok.task->find("g")].component->find_output("out");
  REQUIRE(g->present());
  CHECK(static_cast<const TypedSlot<double>*>(g->slot())->value == Approx(2.125));
  CHECK(std::get<double>(ok.task->nodes()[lp].component->parameter("alpha")) == 0.5);

  auto wrong = ok.host->create("demo.image_source", err);
  auto why = ex.replace(lp, std::move(wrong));
  REQUIRE(why);
  CHECK_THAT(*why, Catch::StartsWith("the replacement's interfaces differ: input 'in' is missing"));
  ex.step_cycle(0.4);  // the old instance still runs
  CHECK(static_cast<const TypedSlot<double>*>(g->slot())->value == Approx(2.125 + 0.5 * (4 - 2.125)));
}

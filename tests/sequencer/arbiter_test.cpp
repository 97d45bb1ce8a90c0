// The arbiter (plugins/sequencing): priority with suppression, inhibition, weighted sums, as an
// algorithm and as the sequencing.arbiter component in a task.
#include <catch2/catch.hpp>

#include "agarre/sequencing/arbitration.hpp"
#include "sequencer_support.hpp"

using namespace agarre::sequencing;

namespace {

const std::vector<double> kA{1, 2, 3};
const std::vector<double> kB{10, 20, 30};
const std::vector<double> kC{-1, 0, 1};

Arbitrated combine(const ArbitrationSettings& s, std::vector<CommandInput> in) {
  auto r = arbitrate(s, in);
  REQUIRE(std::holds_alternative<std::optional<Arbitrated>>(r));
  const auto& a = std::get<0>(r);
  REQUIRE(a);
  return *a;
}

}  // namespace

TEST_CASE("priority: the highest-priority present command suppresses those below", "[arbiter]") {
  ArbitrationSettings s{ArbitrationPolicy::priority, {2, 0, 1}, {}, true};
  auto r = combine(s, {{&kA}, {&kB}, {&kC}});
  CHECK(r.command == kC);
  CHECK(r.winners == std::vector<int>{2});
  r = combine(s, {{&kA}, {&kB}, {nullptr}});  // input 2 silent: input 0 takes over
  CHECK(r.command == kA);
  CHECK(r.winners == std::vector<int>{0});
  // inhibited: the winner's command is zeros (a safety stop), and it still suppresses the others
  r = combine(s, {{&kA, true}, {&kB}, {nullptr}});
  CHECK(r.command == std::vector<double>{0, 0, 0});
  CHECK(r.winners == std::vector<int>{0});
  // every input silent: nothing; present inputs not in the order never win
  CHECK_FALSE(std::get<0>(arbitrate(s, {{nullptr}, {nullptr}, {nullptr}})));
  CHECK_FALSE(std::get<0>(arbitrate(ArbitrationSettings{ArbitrationPolicy::priority, {1}, {}, true}, {{&kA}, {nullptr}})));
}

TEST_CASE("inhibit: the present commands add up, each zeroed while its inhibition is true", "[arbiter]") {
  ArbitrationSettings s{ArbitrationPolicy::inhibit, {}, {}, true};
  auto r = combine(s, {{&kA}, {&kB, true}, {nullptr}});
  CHECK(r.command == kA);
  CHECK(r.winners == std::vector<int>{0});
  r = combine(s, {{&kA, true}});
  CHECK(r.command == std::vector<double>{0, 0, 0});
  CHECK(r.winners.empty());
}

TEST_CASE("weighted_sum: motor schemas, normalised by the present inputs' weights or not", "[arbiter]") {
  ArbitrationSettings s{ArbitrationPolicy::weighted_sum, {}, {1, 3, 1, 1}, true};
  auto r = combine(s, {{&kA}, {&kB}, {nullptr}, {nullptr}});
  CHECK(r.command[0] == Approx((1 * 1 + 3 * 10) / 4.0));
  CHECK(r.command[2] == Approx((1 * 3 + 3 * 30) / 4.0));
  CHECK(r.winners == std::vector<int>{0, 1});
  r = combine(s, {{&kA}, {nullptr}, {nullptr}, {nullptr}});  // one behavior alone passes unchanged
  CHECK(r.command == kA);
  s.normalize = false;
  r = combine(s, {{&kA}, {&kB}, {nullptr}, {nullptr}});
  CHECK(r.command[1] == Approx(2 + 60));
}

TEST_CASE("commands of different sizes and inconsistent settings are refused with a reason", "[arbiter]") {
  const std::vector<double> six(6, 0.0);
  auto r = arbitrate({}, {{&kA}, {&six}});
  REQUIRE(std::holds_alternative<std::string>(r));
  CHECK(std::get<std::string>(r) == "input 1 has 6 values, input 0 has 3");
  CHECK(check({ArbitrationPolicy::priority, {0, 4}, {}, true}, 4) == "order names input 4, valid are 0 to 3");
  CHECK(check({ArbitrationPolicy::priority, {1, 1}, {}, true}, 4) == "order names input 1 twice");
  CHECK(check({ArbitrationPolicy::weighted_sum, {}, {1, 1}, true}, 4) ==
        "weights has 2 values, expected one per input (4)");
  CHECK_FALSE(check({ArbitrationPolicy::weighted_sum, {0, 1, 2, 3}, {1, 1, 1, 1}, true}, 4));
}

TEST_CASE("sequencing.arbiter in a task: the safety behavior inhibits the approach, a retreat takes over", "[arbiter]") {
  using namespace agarre;
  using namespace agarre::test;
  auto l = load_with_fixture(R"(<task><clock mode="free" period="0.1"/>
  <component id="approach" type="seqtest.script"><param name="command" value="1 2 3"/></component>
  <component id="retreat" type="seqtest.script"><param name="command" value="-1 -1 -1"/></component>
  <component id="safety" type="seqtest.script"><param name="inhibit" value="true"/></component>
  <component id="arm" type="sequencing.arbiter">
    <param name="policy" value="priority"/><param name="order" value="1 0"/>
  </component>
  <connect from="approach.command" to="arm.in0"/>
  <connect from="retreat.command" to="arm.in1"/>
  <connect from="safety.inhibit" to="arm.inhibit1"/>
</task>)",
                             "arbiter.xml");
  INFO(l.errors());
  REQUIRE(l.task);
  Executor ex(*l.task);
  REQUIRE(ex.start());
  ex.step_cycle(0.0);
  // retreat has priority but is inhibited: zeros, and it still suppresses the approach
  REQUIRE(output_value<std::vector<double>>(*l.task, "arm", "out"));
  CHECK(*output_value<std::vector<double>>(*l.task, "arm", "out") == std::vector<double>{0, 0, 0});
  CHECK(*output_value<std::string>(*l.task, "arm", "winner") == "in1");
  // the retreat behavior goes silent (its state is over): the approach's command passes
  ex.set_active(l.task->find("retreat"), false);
  ex.step_cycle(0.1);
  CHECK(*output_value<std::vector<double>>(*l.task, "arm", "out") == std::vector<double>{1, 2, 3});
  CHECK(*output_value<std::string>(*l.task, "arm", "winner") == "in0");
  // every behavior silent: so is the arbiter
  ex.set_active(l.task->find("approach"), false);
  ex.step_cycle(0.2);
  CHECK_FALSE(output_value<std::vector<double>>(*l.task, "arm", "out"));
  ex.stop();
}

TEST_CASE("sequencing.arbiter refuses an order or weights that do not fit its four inputs", "[arbiter]") {
  using namespace agarre::test;
  auto l = load_with_fixture(R"(<task>
  <component id="a" type="sequencing.arbiter"><param name="order" value="0 0"/></component>
  <component id="b" type="sequencing.arbiter"><param name="policy" value="weighted_sum"/><param name="weights" value="1 2"/></component>
  <component id="c" type="sequencing.arbiter"><param name="policy" value="vote"/></component>
</task>)",
                             "arbiters.xml");
  CHECK_FALSE(l.task);
  const auto e = l.errors();
  CHECK_THAT(e, Catch::Contains("arbiters.xml:2: error: component 'a' (sequencing.arbiter) refused its configuration: order names input 0 twice"));
  CHECK_THAT(e, Catch::Contains("arbiters.xml:3: error: component 'b' (sequencing.arbiter) refused its configuration: weights has 2 values"));
  CHECK_THAT(e, Catch::Contains("arbiters.xml:4: error: parameter 'policy' of component 'c' (sequencing.arbiter)"));
}

// How images move through a running task: consumers of one output read the producer's
// buffer itself (no copy), and a delayed connection holds a deep copy of last cycle's image.
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "agarre/types/image.hpp"
#include "test_support.hpp"

using namespace agarre;

namespace {

//            +--------------+
//            |  fill_source |--> image
//            +--------------+
// Writes a 64x48 image filled with the cycle number (mod 256) into its own buffer.
class FillSource final : public Component {
 public:
  void step(const StepContext& ctx) override {
    Image& img = out_.write();
    img.pixels.create(48, 64, CV_8UC1);
    img.pixels.setTo(cv::Scalar(static_cast<double>(ctx.cycle() % 256)));
    img.camera = "left";
    buffer = img.pixels.data;
  }
  const uchar* buffer = nullptr;  // where this cycle's image was written

 private:
  Output<Image>& out_ = declare_output<Image>("image", "Image filled with the cycle number");
};

//           +---------+
//   image ->|  probe  |
//           +---------+
// Records, during its step, which buffer it read and the values in it.
class Probe final : public Component {
 public:
  void step(const StepContext&) override {
    const Image* img = in_.get();
    present = img != nullptr;
    if (!present) return;
    buffer = img->pixels.data;
    cv::minMaxLoc(img->pixels, &lowest, &highest);
  }
  bool present = false;
  const uchar* buffer = nullptr;
  double lowest = -1.0, highest = -1.0;

 private:
  Input<Image>& in_ = declare_input<Image>("image", "Image to look at");
};

TaskNode node(std::string path, ComponentHandle c) { return TaskNode{std::move(path), "test", {}, std::move(c)}; }

FlatEdge edge(std::size_t from, std::size_t to, unsigned delay = 0) { return FlatEdge{from, "image", to, "image", delay, {}}; }

std::unique_ptr<Task> assemble(std::vector<TaskNode> nodes, std::vector<FlatEdge> edges) {
  Diagnostics d;
  TaskSettings s;
  s.clock = ClockMode::free;
  auto t = Task::assemble(std::move(nodes), std::move(edges), s, d);
  INFO(d.str());
  REQUIRE(t);
  return t;
}

template <class C>
C& component(Task& t, std::size_t i) {
  return static_cast<C&>(*t.nodes()[i].component);
}

}  // namespace

TEST_CASE("three consumers of one image output read the producer's buffer, not copies", "[alloc][fan-out]") {
  std::vector<TaskNode> nodes;
  nodes.push_back(node("source", make_local_component<FillSource>()));
  for (const char* id : {"a", "b", "c"}) nodes.push_back(node(id, make_local_component<Probe>()));
  auto task = assemble(std::move(nodes), {edge(0, 1), edge(0, 2), edge(0, 3)});
  Executor ex(*task);
  REQUIRE(ex.start());
  for (int cycle = 0; cycle < 3; ++cycle) {
    ex.step_cycle(cycle * 0.04);
    const uchar* produced = component<FillSource>(*task, 0).buffer;
    REQUIRE(produced != nullptr);
    for (std::size_t i = 1; i <= 3; ++i) {
      INFO("consumer " << task->nodes()[i].path << ", cycle " << cycle);
      const auto& probe = component<Probe>(*task, i);
      REQUIRE(probe.present);
      CHECK(probe.buffer == produced);
      CHECK(probe.lowest == cycle);
      CHECK(probe.highest == cycle);
    }
  }
}

TEST_CASE("a delayed image keeps last cycle's pixels while the producer overwrites its buffer", "[alloc][delay]") {
  std::vector<TaskNode> nodes;
  nodes.push_back(node("source", make_local_component<FillSource>()));
  nodes.push_back(node("now", make_local_component<Probe>()));
  nodes.push_back(node("late", make_local_component<Probe>()));
  auto task = assemble(std::move(nodes), {edge(0, 1), edge(0, 2, 1)});
  Executor ex(*task);
  REQUIRE(ex.start());
  const auto& source = component<FillSource>(*task, 0);
  const auto& now = component<Probe>(*task, 1);
  const auto& late = component<Probe>(*task, 2);

  ex.step_cycle(0.0);
  CHECK_FALSE(late.present);  // nothing was produced before the first cycle
  const uchar* producer_buffer = source.buffer;
  const uchar* delay_buffer = nullptr;
  for (int cycle = 1; cycle < 5; ++cycle) {
    INFO("cycle " << cycle);
    ex.step_cycle(cycle * 0.04);
    // The producer overwrote the very buffer it wrote last cycle...
    REQUIRE(source.buffer == producer_buffer);
    CHECK(now.lowest == cycle);
    // ...and the delayed reader still sees last cycle's pixels, in a buffer of its own.
    REQUIRE(late.present);
    CHECK(late.buffer != producer_buffer);
    CHECK(late.lowest == cycle - 1);
    CHECK(late.highest == cycle - 1);
    // The delay line reuses its copy's buffer from cycle to cycle.
    if (delay_buffer) CHECK(late.buffer == delay_buffer);
    delay_buffer = late.buffer;
  }
}

// Steady-state cycles of an image chain allocate nothing: images pass from output to input
// in place and every filter writes into its own reused buffer (issue 2).
#include <catch2/catch.hpp>
#include <opencv2/core.hpp>

#include "agarre/types/image.hpp"
#include "allocation_counter.hpp"
#include "image_chain.hpp"
#include "test_support.hpp"

using namespace agarre;
using agarre::alloc::AllocationCount;

namespace {

constexpr int kWarmUpCycles = 10;
constexpr int kMeasuredCycles = 50;

// Allocations made by `kMeasuredCycles` cycles after `kWarmUpCycles` warm-up cycles.
AllocationCount steady_state_allocations(Executor& ex) {
  REQUIRE(ex.start());
  int cycle = 0;
  for (; cycle < kWarmUpCycles; ++cycle) ex.step_cycle(cycle * 0.04);
  const AllocationCount before = alloc::allocations_so_far();
  for (; cycle < kWarmUpCycles + kMeasuredCycles; ++cycle) ex.step_cycle(cycle * 0.04);
  const AllocationCount used = alloc::allocations_so_far() - before;
  REQUIRE(ex.failures().empty());
  ex.stop();
  return used;
}

//           +----------+
//   image ->|  cloner  |--> image
//           +----------+
// Allocates on purpose: a fresh matrix every cycle instead of reusing its buffer.
class Cloner final : public Component {
 public:
  void step(const StepContext&) override {
    if (const Image* img = in_.get()) out_.write().pixels = img->pixels.clone();
  }

 private:
  Input<Image>& in_ = declare_input<Image>("image", "Input image");
  Output<Image>& out_ = declare_output<Image>("image", "A new copy of the input");
};

}  // namespace

TEST_CASE("a chain of ten image filters allocates nothing per cycle when run sequentially", "[alloc]") {
  alloc::count_mat_allocations();
  auto loaded = test::load_text(alloc::image_chains_xml(1, 10, 1));
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  REQUIRE(loaded.task->nodes().size() == 11);
  Executor ex(*loaded.task);
  const AllocationCount used = steady_state_allocations(ex);
  CHECK(used.operator_new == 0);
  CHECK(used.mat_buffers == 0);
}

TEST_CASE("two image chains on two threads allocate nothing per cycle", "[alloc]") {
  alloc::count_mat_allocations();
  auto loaded = test::load_text(alloc::image_chains_xml(2, 10, 2));
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  // Every level holds one component of each chain, so the thread pool runs each level.
  REQUIRE(loaded.task->levels().size() == 11);
  for (const auto& level : loaded.task->levels()) REQUIRE(level.size() == 2);
  Executor ex(*loaded.task);
  const AllocationCount used = steady_state_allocations(ex);
  CHECK(used.operator_new == 0);
  CHECK(used.mat_buffers == 0);
}

TEST_CASE("the counter sees a component that allocates a matrix every cycle", "[alloc]") {
  // Proves the zero counts above are measured, not a counter that never counts.
  alloc::count_mat_allocations();
  auto loaded = test::load_text(alloc::image_chains_xml(1, 1, 1));
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  const std::size_t filter = loaded.task->find("left_f0");
  REQUIRE(filter < loaded.task->nodes().size());
  Executor ex(*loaded.task);
  REQUIRE(ex.replace(filter, make_local_component<Cloner>()) == std::nullopt);
  const AllocationCount used = steady_state_allocations(ex);
  CHECK(used.mat_buffers == kMeasuredCycles);
  CHECK(used.operator_new >= kMeasuredCycles);  // at least the buffer's UMatData header
}

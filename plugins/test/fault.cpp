// test.fault: spliced into any connection (<splice output="a/b.port" through="fault"/>,
// docs/task-xml.md#splice), it passes values on unchanged until its window opens, then injects
// one kind of fault (docs/reliability.md): the faults a mission meets on a real robot.
//
//          +--------------- test.fault ---------------+
//   in --->|  throw | hang | nan | inf | absurd |     |---> out     the value, or the fault
//          |  drop | stale | delay                    |---> active  true on the cycles it acts
//          +-------------------------------------------+
#include <chrono>
#include <deque>
#include <memory>
#include <thread>

#include "agarre/plugin.hpp"
#include "fault_schedule.hpp"
#include "value_faults.hpp"

namespace agarre::test {
namespace {

class Fault final : public Component {
 public:
  Fault() {
    out_.follow_type_of("in");
    declare_parameter("kind", kind_, std::string("throw"),
                      "throw: the step throws; hang: the step sleeps hang_s, then passes the value on; nan, inf, absurd: the value "
                      "corrupted (numbers set to NaN, infinity or absurd_value); drop: the value absent; stale: the last value "
                      "before the fault repeated with its old stamp; delay: each value delay_cycles late")
        .one_of({"throw", "hang", "nan", "inf", "absurd", "drop", "stale", "delay"});
    declare_parameter("from_cycle", from_cycle_, std::int64_t{0}, "First cycle the fault may act in").range(0, 1e15);
    declare_parameter("from_s", from_s_, 0.0, "And not before this task time").range(0.0, 1e9).units("s");
    declare_parameter("cycles", cycles_, std::int64_t{0}, "How many cycles the window lasts; 0: until the run ends").range(0, 1e15);
    declare_parameter("probability", probability_, 1.0, "Chance that the fault acts in each cycle of the window").range(0.0, 1.0);
    declare_parameter("seed", seed_, std::int64_t{1}, "Seed of the per-cycle draws (probability < 1)").range(0, 1e15);
    declare_parameter("hang_s", hang_s_, 1.0, "hang: how long each faulty step sleeps (wall-clock time)").range(0.0, 3600.0).units("s");
    declare_parameter("delay_cycles", delay_cycles_, std::int64_t{5}, "delay: how many cycles late each value arrives").range(1, 10000);
    declare_parameter("absurd_value", absurd_value_, 1.0e6, "absurd: the number every element becomes").range(-1e300, 1e300);
  }

  Status configure() override {
    schedule_ = std::make_unique<FaultSchedule>(FaultWindow{static_cast<std::uint64_t>(from_cycle_), static_cast<std::uint64_t>(cycles_),
                                                            from_s_, probability_, static_cast<std::uint64_t>(seed_)});
    return Status::success();
  }

  Status start() override {
    if (!in_.effective()) return Status::refuse("input 'in' is not connected: splice the fault into a connection");
    const TypeTag t = in_.source_type();
    if (kind_ == "nan" || kind_ == "inf" || kind_ == "absurd")
      if (auto why = corruption_refusal(t, corruption())) return Status::refuse("kind '" + kind_ + "' on input 'in': " + *why);
    if (kind_ == "delay" && !in_.effective()->serializable())
      return Status::refuse("kind 'delay' needs a serializable type; " + t.str() + " has no serializer");
    delayed_.clear();
    held_stamp_.reset();
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    SlotBase* out = out_.slot();
    const SlotBase* in = in_.effective();
    if (!out || !in) return;
    const bool on = schedule_->active(ctx.cycle(), ctx.time_s());
    if (kind_ == "delay") {
      active_.set(on);
      return step_delay(*in, *out, on);
    }
    // The other kinds act on a value passing through: an absent one stays absent (a stale
    // fault still repeats the last value, which is the point of it).
    if (!in->present() && kind_ != "stale") {
      active_.set(false);
      out->clear();
      return;
    }
    active_.set(on);
    if (!on) {
      out->copy_from(*in);
      if (out->present()) held_stamp_ = out->stamp();
      return;
    }
    if (kind_ == "throw")
      throw std::runtime_error("injected fault (test.fault, kind throw) at cycle " + std::to_string(ctx.cycle()));
    if (kind_ == "hang") {
      std::this_thread::sleep_for(std::chrono::duration<double>(hang_s_));
      out->copy_from(*in);
    } else if (kind_ == "drop") {
      out->clear();
    } else if (kind_ == "stale") {
      if (held_stamp_) out->mark_present(*held_stamp_);  // the slot still holds that value
    } else {
      out->copy_from(*in);
      if (out->present()) corrupt(*out, corruption(), absurd_value_);
    }
  }

 private:
  Corruption corruption() const {
    return kind_ == "nan" ? Corruption::nan : kind_ == "inf" ? Corruption::inf : Corruption::absurd;
  }

  // Values go through a queue of their bytes; outside the window they pass straight again.
  void step_delay(const SlotBase& in, SlotBase& out, bool on) {
    if (!on) {
      delayed_.clear();
      out.copy_from(in);
      return;
    }
    Delayed d;
    d.present = in.present();
    d.stamp = in.stamp();
    if (d.present) {
      ByteWriter w(d.bytes);
      in.serialize(w);
    }
    delayed_.push_back(std::move(d));
    if (delayed_.size() <= static_cast<std::size_t>(delay_cycles_)) return;  // nothing old enough yet: absent
    const Delayed& old = delayed_.front();
    if (old.present) {
      ByteReader r(old.bytes.data(), old.bytes.size());
      out.deserialize(r);
      out.mark_present(old.stamp);
    }
    delayed_.pop_front();
  }

  struct Delayed {
    bool present = false;
    Stamp stamp{};
    std::vector<std::uint8_t> bytes;
  };

  AnyInput& in_ = declare_any_input("in", "The connection's value (any type)");
  DynamicOutput& out_ = declare_dynamic_output("out", "The value passed on, or the fault; the type of 'in'");
  Output<bool>& active_ = declare_output<bool>("active", "True on the cycles the fault acts");
  std::string kind_;
  std::int64_t from_cycle_ = 0, cycles_ = 0, seed_ = 1, delay_cycles_ = 5;
  double from_s_ = 0.0, probability_ = 1.0, hang_s_ = 1.0, absurd_value_ = 1e6;
  std::unique_ptr<FaultSchedule> schedule_;
  std::deque<Delayed> delayed_;
  std::optional<Stamp> held_stamp_;
};

}  // namespace
}  // namespace agarre::test

AGARRE_COMPONENT(agarre::test::Fault, "test.fault",
                 "Passes a connection's values on, then injects a fault: throw, hang, NaN, infinity, absurd values, drop, stale or delay.")

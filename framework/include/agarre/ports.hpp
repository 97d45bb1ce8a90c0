// Typed, named input and output ports. An output owns the slot its value lives in; an
// input reads the connected output's slot in place, or its own delay line when the
// connection is delayed. Components never learn who is on the other end.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "agarre/slot.hpp"

namespace agarre {

enum class Presence { required, optional };

// Thrown by Input::value() when the value is absent; reported with the port name.
struct PortAbsent : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class InputBase {
 public:
  InputBase(std::string name, std::string doc, TypeTag type, Presence presence)
      : name_(std::move(name)), doc_(std::move(doc)), type_(type), presence_(presence) {}
  InputBase(const InputBase&) = delete;
  InputBase& operator=(const InputBase&) = delete;
  virtual ~InputBase() = default;

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const TypeTag& type() const { return type_; }
  bool required() const { return presence_ == Presence::required; }

  bool connected() const { return source_ != nullptr; }
  bool present() const { return effective() != nullptr && effective()->present(); }
  // Stamp of the value read this cycle; meaningful only when present().
  Stamp stamp() const { return present() ? effective()->stamp() : Stamp{}; }
  // The slot read this cycle (the source's, or the end of the delay line); may be null.
  const SlotBase* effective() const { return delay_line_.empty() ? source_ : delay_line_.back().get(); }

  // ---- executor side (not for component code) ----
  // Connects to `source`; `delay` cycles > 0 gives the input its own delay line.
  void bind(const SlotBase* source, unsigned delay);
  void unbind() { source_ = nullptr; delay_line_.clear(); }
  // The connected output's slot (before any delay line); null when unconnected.
  const SlotBase* source() const { return source_; }
  // Points at another source of the same type, keeping the delay line (hot swap).
  void retarget(const SlotBase* source) { source_ = source; }
  unsigned delay() const { return static_cast<unsigned>(delay_line_.size()); }
  // End of cycle: shift the delay line by one (deep copies, buffers reused).
  void latch();
  // A fresh slot of this input's type (delay buffers; dynamic outputs that feed it).
  virtual std::unique_ptr<SlotBase> make_slot() const = 0;
  // Copies the delay line's values from another input of the same type (hot swap hand-over).
  // Copies, not moves: the old line's slots were made by the old instance's library, which
  // is unmapped after a reload once the old instance is gone.
  void copy_delay_line_from(const InputBase& other);

 protected:
  [[noreturn]] void throw_absent() const { throw PortAbsent("input '" + name_ + "' has no value this cycle"); }

 private:
  std::string name_;
  std::string doc_;
  TypeTag type_;
  Presence presence_;
  const SlotBase* source_ = nullptr;
  std::vector<std::unique_ptr<SlotBase>> delay_line_;
};

template <PortType T>
class Input final : public InputBase {
 public:
  Input(std::string name, std::string doc, Presence presence)
      : InputBase(std::move(name), std::move(doc), type_tag<T>(), presence) {}

  // The value this cycle, or nullptr when absent.
  const T* get() const {
    const SlotBase* s = effective();
    return s != nullptr && s->present() ? &static_cast<const TypedSlot<T>*>(s)->value : nullptr;
  }
  // The value this cycle; throws PortAbsent when absent.
  const T& value() const {
    const T* v = get();
    if (v == nullptr) throw_absent();
    return *v;
  }
  std::unique_ptr<SlotBase> make_slot() const override { return std::make_unique<TypedSlot<T>>(); }
};

// Accepts a value of any type (recorders, bridges); read through the SlotBase interface.
class AnyInput final : public InputBase {
 public:
  AnyInput(std::string name, std::string doc, Presence presence)
      : InputBase(std::move(name), std::move(doc), kAnyType, presence) {}
  // The connected source's real type, or kAnyType when unconnected.
  TypeTag source_type() const { return effective() ? effective()->type() : kAnyType; }
  std::unique_ptr<SlotBase> make_slot() const override { return nullptr; }
};

class OutputBase {
 public:
  OutputBase(std::string name, std::string doc, TypeTag type, const Stamp* clock)
      : name_(std::move(name)), doc_(std::move(doc)), type_(type), clock_(clock) {}
  OutputBase(const OutputBase&) = delete;
  OutputBase& operator=(const OutputBase&) = delete;
  virtual ~OutputBase() = default;

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const TypeTag& type() const { return type_; }
  // The slot consumers read; null only for an unconnected dynamic output.
  virtual SlotBase* slot() = 0;
  const SlotBase* slot() const { return const_cast<OutputBase*>(this)->slot(); }
  // Marks the value absent for this cycle (the executor does this before every step).
  void clear() {
    if (auto* s = slot()) s->clear();
  }
  bool present() const { return slot() != nullptr && slot()->present(); }
  // True for outputs whose type is fixed at configure time (no dynamic_cast across libraries).
  virtual bool is_dynamic() const { return false; }

 protected:
  const Stamp& now() const { return *clock_; }

 private:
  std::string name_;
  std::string doc_;
  TypeTag type_;
  const Stamp* clock_;
};

template <PortType T>
class Output final : public OutputBase {
 public:
  Output(std::string name, std::string doc, const Stamp* clock)
      : OutputBase(std::move(name), std::move(doc), type_tag<T>(), clock) {}

  // Marks the value present, stamped with this cycle, and returns its reusable storage.
  T& write() {
    slot_.mark_present(now());
    return slot_.value;
  }
  // As write(), with a sensor's own acquisition time instead of the cycle's.
  T& write_at(double acquisition_time_s) {
    slot_.mark_present(Stamp{now().cycle, acquisition_time_s});
    return slot_.value;
  }
  void set(const T& v) { write() = v; }
  void set(T&& v) { write() = std::move(v); }
  // The last value written, present or not (lets a component reuse its own buffer).
  const T& last() const { return slot_.value; }
  SlotBase* slot() override { return &slot_; }

 private:
  TypedSlot<T> slot_;
};

// An output whose type is fixed at configure time (replay of a recording) and whose slot
// is made by the consuming input, so that its type code lives with the consumer.
class DynamicOutput final : public OutputBase {
 public:
  DynamicOutput(std::string name, std::string doc, const Stamp* clock)
      : OutputBase(std::move(name), std::move(doc), kAnyType, clock) {}
  SlotBase* slot() override { return slot_.get(); }
  bool is_dynamic() const override { return true; }
  // Component side, in configure(): the type this output will carry (e.g. from a file header).
  void declare_type(std::string name, std::uint32_t version, std::uint32_t size) {
    declared_name_ = std::move(name);
    declared_ = TypeTag{declared_name_, version, size};
  }
  // Component side, in the constructor: the output carries the type of whatever feeds input
  // `input` (a pass-through: fault injector, probe); the task declares it when wiring.
  void follow_type_of(std::string input) { follows_ = std::move(input); }
  const std::string& follows() const { return follows_; }
  // The declared type, or kAnyType before configure() declared one.
  const TypeTag& declared_type() const { return declared_; }
  // Executor side: installs the slot made by the first consumer.
  void adopt_slot(std::unique_ptr<SlotBase> s) { slot_ = std::move(s); }
  std::unique_ptr<SlotBase> release_slot() { return std::move(slot_); }
  // Decodes `bytes` into the slot and marks it present with `stamp`.
  // Returns false when unconnected (nothing to write into).
  bool write_encoded(ByteReader& bytes, const Stamp& stamp) {
    if (!slot_) return false;
    slot_->deserialize(bytes);
    slot_->mark_present(stamp);
    return true;
  }

 private:
  std::unique_ptr<SlotBase> slot_;
  std::string declared_name_;
  TypeTag declared_ = kAnyType;
  std::string follows_;
};

}  // namespace agarre
